#pragma once
// Which drag handles the potential editor shows: one per enabled added element whose type
// declares handle axes in the catalogue (e.g. oblique springs: vertical = stiffness,
// horizontal = span).
#include "PotentialEditor.h"
#include "model/Design.hpp"

namespace isolab {

QVector<HandleSpec> handlesFor(const Design& design);

} // namespace isolab
