#pragma once
/// @file CatalogueRows.hpp
/// The rows of the element catalogue, in the order of SPEC §1.1, split by family so that each
/// file stays a readable table. Only elementCatalogue() calls these; everything else uses it.

#include "model/Catalogue.hpp"

#include <vector>

namespace isolab {

/// linear_spring … zero_length_spring: springs, pendulums, magnets (CataloguePhysical.cpp).
std::vector<ElementType> physicalElementTypes();
/// polynomial, series, expression, force_table (CatalogueCharacteristics.cpp).
std::vector<ElementType> characteristicElementTypes();

} // namespace isolab
