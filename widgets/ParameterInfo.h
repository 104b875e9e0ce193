#pragma once
// What a parameter path is called on screen and in which unit it is shown: "oblique springs ·
// Stiffness" in N/mm for "added[0].stiffness". The facts come from core (describeParameter,
// the element catalogue and the table of design-level fields); this file only turns them into
// display text and units, so pickers never show raw JSON paths in SI.
#include "Units.h"
#include "model/Design.hpp"
#include "model/DesignFields.hpp"
#include "model/ParamPath.hpp"

#include <QString>

#include <string>

namespace isolab {

struct ParameterInfo {
    QString name;          ///< "oblique springs · Stiffness"
    units::DisplayUnit unit;
    /// "oblique springs · Stiffness (N/mm)"
    QString title() const;
};

/// Name and display unit of the numeric parameter at `path` (see ParamPath.hpp). A path the
/// design does not know is named by itself, in SI.
ParameterInfo parameterInfo(const Design& design, const std::string& path);

/// Display unit of a described parameter in a design of coordinate `c`.
units::DisplayUnit displayUnit(const ParameterDescription& p, Coordinate c);
/// Display unit of a design-level field.
units::DisplayUnit displayUnit(const DesignField& f, Coordinate c);
/// A design-level field's value as shown (80 kg, rotation, 200, the text itself).
QString fieldText(const DesignField& f, const Design& d, int digits = 4);

} // namespace isolab
