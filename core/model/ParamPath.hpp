#pragma once
/// @file ParamPath.hpp
/// Numeric parameters named by their JSON path, e.g. "added[0].stiffness", "payload.mass",
/// "original[1].elements[0].stiffness", "added[0].center", "added[0].constants.k".
/// Used by sweep, solve, the parameter panel and the drag handles.

#include "model/Catalogue.hpp"
#include "model/Design.hpp"

#include <string>
#include <vector>

namespace isolab {

/// Value at path; throws DesignError(path, …) when the path names nothing numeric.
double getParameter(const Design& d, const std::string& path);
/// Sets the value at path (the parameter stops being "balance"); throws DesignError.
void setParameter(Design& d, const std::string& path, double value);
/// Makes the element parameter at path "balance" (its number is dropped: the value is solved on
/// build). Throws DesignError when the path names no element parameter or it cannot be balanced.
void setBalance(Design& d, const std::string& path);
/// Whether the parameter at path is currently "balance".
bool isBalanced(const Design& d, const std::string& path);
/// Every numeric parameter path of the design (for pickers).
std::vector<std::string> parameterPaths(const Design& d);
/// The parameterPaths a study can vary continuously (optimisation, tolerance): all but the
/// whole-number ones (a count).
std::vector<std::string> continuousParameterPaths(const Design& d);

/// What a person calls the parameter at a path, for undo texts and messages.
struct ParameterDescription {
    /// The element's name, else its type's label ("series › linear spring" for a series
    /// child); empty for design-level fields.
    std::string element;
    std::string label;    ///< "Span", "Payload mass", "Centre", "Constant k"
    Quantity quantity = Quantity::Dimensionless; ///< for display units (Length = q units)
    bool inQUnits = false; ///< a position along q (range, operating point, centre, amplitude)
    /// SI unit text when `quantity` gives none ("Hz", "N·s/m", a coefficient's unit)
    std::string unit;
    /// Only whole values are valid (a count, harmonics, points): a study cannot vary it.
    bool wholeNumber = false;
};
/// Describes the parameter at path; throws DesignError when the path names nothing numeric.
ParameterDescription describeParameter(const Design& d, const std::string& path);

} // namespace isolab
