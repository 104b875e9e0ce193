#pragma once
// Engineering display units (mm, N/mm, kg, kPa, L, deg …): values are stored SI and shown in
// the units an engineer reads. One table for the panel, the plots and the results.
#include "model/Catalogue.hpp"

#include <QString>

namespace isolab::units {

struct DisplayUnit {
    QString symbol;     ///< e.g. "mm"
    double factor = 1;  ///< display value = SI value × factor
};

/// Display unit of a parameter quantity (rotation coordinates change stiffness and force).
DisplayUnit forQuantity(Quantity q, Coordinate c);
/// Display unit of the coordinate q itself: mm for translation, degrees for rotation.
DisplayUnit forCoordinate(Coordinate c);
/// Stiffness of the total potential (N/mm or N·m/rad).
DisplayUnit forStiffness(Coordinate c);

/// "12.5 mm": value in SI, shown with `digits` significant digits; "—" for non-finite.
QString format(double si, const DisplayUnit& u, int digits = 4);

} // namespace isolab::units
