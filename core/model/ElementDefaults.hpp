#pragma once
/// @file ElementDefaults.hpp
/// Defaults of a new element scaled to the design it is added to. The catalogue's defaults
/// suit one design size (a payload of about 80 kg over ±50 mm); added unchanged to another
/// design they may be invalid there (a magnet gap inside the range, a force table shorter than
/// the range). Every parameter is scaled by its catalogue quantity: lengths with the design's
/// range, forces with the payload's weight, and the rest so that forces and stiffnesses keep
/// their proportions.

#include "model/Design.hpp"

#include <string>
#include <string_view>

namespace isolab {

/// The catalogue's reference design size the unscaled defaults were chosen for.
inline constexpr double kDefaultsReferenceRange = 0.05;   ///< m (q units): half-range
inline constexpr double kDefaultsReferenceWeight = 784.8; ///< N: 80 kg × 9.81 m/s²

/// The catalogue's default element of `type` scaled by a length factor `lengthScale` and a
/// force factor `forceScale` (each parameter by its Quantity; force-table points too).
ElementData scaleElementDefaults(const ElementData& e, double lengthScale, double forceScale);

/// A new element of `type` for `design`'s original (`added` false) or added system, valid when
/// pushed at the end of that list whenever the design itself is valid: its defaults scaled to
/// the design's range and payload weight (lengths growing further until Model::build accepts
/// the design with it), and without "balance" when the design has one already or it is added.
/// An unknown type gives an element with only its type set.
ElementData defaultElementFor(std::string_view type, const Design& design, bool added);

/// The design File ▸ New starts from: a 50 kg payload on a 5000 N/m linear spring whose
/// preload is balanced, over ±50 mm — valid, so every view has something to show.
Design starterDesign(const std::string& title);

} // namespace isolab
