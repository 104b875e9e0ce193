#pragma once
/// @file ElementPath.hpp
/// The one way to address an element of a design: its JSON path, "original[1]", "added[0]", or
/// "added[0].elements[1]" for an element inside a `series`. Parameter paths
/// ("added[0].elements[1].stiffness") start with an element path; ParamPath, the docks, the
/// commands and the dialogs all find an element through these functions.

#include "model/Design.hpp"

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace isolab {

/// Where an element sits: its system, its index there, and the indices of nested series
/// children (`elements[k]`) from the outside in.
struct ElementAddress {
    bool added = false;
    std::size_t index = 0;
    std::vector<std::size_t> children;

    /// The element's JSON path, e.g. "added[0].elements[1]".
    std::string path() const;
    /// The address of this element's k-th series child.
    ElementAddress child(std::size_t k) const;
    /// Whether this is an element of the design's list itself (not inside a series).
    bool isTopLevel() const { return children.empty(); }
    bool operator==(const ElementAddress&) const = default;
};

/// A parameter path split after its element: "added[0].elements[1].stiffness" gives the
/// address of added[0].elements[1] and the rest "stiffness" (empty for a bare element path).
struct ElementPathParts {
    ElementAddress element;
    std::string rest;
};

/// Parses a path that starts with an element. nullopt when it does not start with "original["
/// or "added[" (a design-level path such as "payload.mass"); throws DesignError(path, …) when
/// it starts like one but is malformed ("added[x]", "added[0].elements[").
std::optional<ElementPathParts> splitElementPath(std::string_view path);

/// The element at an address, or nullptr when the design has nothing there.
ElementData* findElement(Design& d, const ElementAddress& a);
const ElementData* findElement(const Design& d, const ElementAddress& a);

/// The element at an element path; throws DesignError(path, …) naming what is missing
/// ("no element added[3]", "no series element 2 in added[0]") or when the path has more than
/// an element in it.
ElementData& elementAt(Design& d, std::string_view path);
const ElementData& elementAt(const Design& d, std::string_view path);

} // namespace isolab
