#pragma once
/// @file ParamChange.hpp
/// One parameter change asked for by a drag, a slider or a study: the parameter's path (see
/// ParamPath.hpp) and its new value in SI units. The document applies a list of them as one
/// undo step; it lives in core because the document and every widget that asks share it.

#include <string>

namespace isolab {

struct ParamChange {
    std::string path;  ///< e.g. "added[0].span"
    double value = 0;  ///< SI
    bool operator==(const ParamChange&) const = default;
};

} // namespace isolab
