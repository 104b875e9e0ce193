#include "Units.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace isolab::units {

DisplayUnit forCoordinate(Coordinate c) {
    if (c == Coordinate::Rotation)
        return {QStringLiteral("°"), 180.0 / std::numbers::pi};
    return {QStringLiteral("mm"), 1e3};
}

DisplayUnit forStiffness(Coordinate c) {
    if (c == Coordinate::Rotation)
        return {QStringLiteral("N·m/rad"), 1.0};
    return {QStringLiteral("N/mm"), 1e-3};
}

DisplayUnit forQuantity(Quantity q, Coordinate c) {
    switch (q) {
    case Quantity::Dimensionless:
    case Quantity::Count:
        return {QString(), 1.0};
    case Quantity::Length:
        return {QStringLiteral("mm"), 1e3};
    case Quantity::Angle:
        return {QStringLiteral("°"), 180.0 / std::numbers::pi};
    case Quantity::Mass:
        return {QStringLiteral("kg"), 1.0};
    case Quantity::Force:
        return c == Coordinate::Rotation ? DisplayUnit{QStringLiteral("N·m"), 1.0}
                                         : DisplayUnit{QStringLiteral("N"), 1.0};
    case Quantity::Stiffness:
        return forStiffness(c);
    case Quantity::SpringRate:
        return forStiffness(Coordinate::Translation);
    case Quantity::Pressure:
        return {QStringLiteral("kPa"), 1e-3};
    case Quantity::Area:
        return {QStringLiteral("cm²"), 1e4};
    case Quantity::Volume:
        return {QStringLiteral("L"), 1e3};
    case Quantity::FlexuralRigidity:
        return {QStringLiteral("N·m²"), 1.0};
    case Quantity::MagneticMoment:
        return {QStringLiteral("A·m²"), 1.0};
    case Quantity::Coefficient:
        return {QString(), 1.0};
    }
    return {QString(), 1.0};
}

double resolution(const Design& d) { return 1e-6 * std::abs(d.range[1] - d.range[0]); }

double roundSignificant(double v, int digits) {
    if (v == 0.0 || !std::isfinite(v))
        return v;
    const int e = static_cast<int>(std::floor(std::log10(std::abs(v))));
    const double scale = std::pow(10.0, digits - 1 - e);
    const double r = std::round(v * scale) / scale;
    return std::isfinite(r) ? r : v;
}

QString format(double si, const DisplayUnit& u, int digits, double zeroBelow) {
    if (!std::isfinite(si))
        return QStringLiteral("—");
    if (std::abs(si) < zeroBelow)
        si = 0.0;
    const double v = si * u.factor;
    // Significant digits with trailing zeros kept ("1.000 Hz", not "1 Hz"): the digits shown
    // say how many are meant.
    QString s;
    const double a = std::abs(v);
    if (a == 0.0) {
        s = QStringLiteral("0");
    } else if (a >= 1e-4 && a < 1e7) {
        const int decimals = std::clamp(digits - 1 - int(std::floor(std::log10(a))), 0, 12);
        s = QString::number(v, 'f', decimals);
    } else {
        s = QString::number(v, 'e', digits - 1);
    }
    if (u.symbol.isEmpty())
        return s;
    return u.symbol == QStringLiteral("°") ? s + u.symbol : s + QChar(0x202F) + u.symbol;
}

} // namespace isolab::units
