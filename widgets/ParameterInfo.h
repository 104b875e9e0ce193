#pragma once
// What a parameter path is called on screen and in which unit it is shown: "oblique springs ·
// Stiffness" in N/mm for "added[0].stiffness". Built from the element catalogue and the design
// (element names), so pickers never show raw JSON paths in SI.
#include "Units.h"
#include "model/Design.hpp"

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
/// catalogue does not know is named by itself, in SI.
ParameterInfo parameterInfo(const Design& design, const std::string& path);

} // namespace isolab
