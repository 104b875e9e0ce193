#pragma once
/// @file BalanceFix.hpp
/// A design solves at most one parameter as "balance". An element that is copied or added
/// beside one that is balanced takes fixed values instead — never 0, which a positive-only
/// parameter (an air spring's pressure, an Euler spring's precompression) refuses.

#include "model/Design.hpp"

namespace isolab {

/// Replaces every "balance" of `e` and of its series children by a fixed number: the value
/// the same parameter has in `solved` (the element as Model::build solved it, e.g. found in
/// `Model::design()`), else the catalogue's default for the parameter. `solved` may be null.
void fixBalance(ElementData& e, const ElementData* solved = nullptr);

} // namespace isolab
