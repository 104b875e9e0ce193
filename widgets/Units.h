#pragma once
// Engineering display units (mm, N/mm, kg, kPa, L, deg …): values are stored SI and shown in
// the units an engineer reads. One table for the panel, the plots and the results.
#include "model/Catalogue.hpp"
#include "model/Design.hpp"

#include <QString>

namespace isolab::units {

struct DisplayUnit {
    QString symbol;     ///< e.g. "mm"
    double factor = 1;  ///< display value = SI value × factor
};

/// Display unit of a parameter quantity (a rotation coordinate changes the generalized force and
/// stiffness; a SpringRate stays N/mm).
DisplayUnit forQuantity(Quantity q, Coordinate c);
/// Display unit of the coordinate q itself: mm for translation, degrees for rotation.
DisplayUnit forCoordinate(Coordinate c);
/// Stiffness of the total potential (N/mm or N·m/rad).
DisplayUnit forStiffness(Coordinate c);

/// "12.5 mm": value in SI, shown with `digits` significant digits; "—" for non-finite.
/// A value smaller in magnitude than `zeroBelow` (SI) is numerical noise and prints as "0"
/// (e.g. an operating point of 1e-13° on a symmetric design).
QString format(double si, const DisplayUnit& u, int digits = 4, double zeroBelow = 0);

/// The smallest q (SI) that means something in this design: 1e-6 of its range (0.12 µm on a
/// ±60 mm design, below any digit shown). Below it a coordinate (operating point, QZS band
/// edge, amplitude) is round-off of the root finding, e.g. on a nearly neutral LaCoste.
double resolution(const Design& d);

/// `v` rounded to `digits` significant digits (0 stays 0): what a drag commits, so a dragged
/// span reads 54.6 mm, not 54.55625 mm.
double roundSignificant(double v, int digits);

} // namespace isolab::units
