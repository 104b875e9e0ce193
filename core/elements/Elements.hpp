#pragma once
/// @file Elements.hpp
/// Factories of every element type (one source file per type in core/elements/).
/// Each takes validated data (see validateElementData) and throws DesignError naming
/// `path.parameter` for what the table cannot check (geometry, coordinate kind).

#include "model/Catalogue.hpp"

namespace isolab::elements {

ElementPtr makeLinearSpring(const ElementData&, const ElementContext&, const std::string& path);
ElementPtr makeObliqueSprings(const ElementData&, const ElementContext&, const std::string& path);
ElementPtr makePendulum(const ElementData&, const ElementContext&, const std::string& path);
ElementPtr makeInvertedPendulum(const ElementData&, const ElementContext&, const std::string& path);
ElementPtr makeAirSpring(const ElementData&, const ElementContext&, const std::string& path);
ElementPtr makeEulerSpring(const ElementData&, const ElementContext&, const std::string& path);
ElementPtr makeMagnets(const ElementData&, const ElementContext&, const std::string& path);
ElementPtr makeZeroLengthSpring(const ElementData&, const ElementContext&, const std::string& path);
ElementPtr makePolynomial(const ElementData&, const ElementContext&, const std::string& path);
ElementPtr makeSeries(const ElementData&, const ElementContext&, const std::string& path);
ElementPtr makeExpression(const ElementData&, const ElementContext&, const std::string& path);
ElementPtr makeForceTable(const ElementData&, const ElementContext&, const std::string& path);

/// Magnetic constant µ0 (CODATA 2018), T·m/A.
inline constexpr double kMu0 = 1.25663706212e-6;

} // namespace isolab::elements
