#include "cli/CliTable.h"

#include "model/ParamPath.hpp"

#include <algorithm>
#include <cmath>

namespace isolab::cli {

Cell Cell::number(std::optional<double> v, QString whenAbsent) {
    Cell c(v);
    c.m_text = std::move(whenAbsent);
    return c;
}

Cell Cell::flag(bool on, QString yes, QString no) {
    Cell c(on);
    c.m_text = std::move(yes);
    c.m_no = std::move(no);
    return c;
}

QJsonValue Cell::json() const {
    switch (m_kind) {
    case Kind::Flag:
        return m_flag;
    case Kind::Text:
        return m_text;
    case Kind::Number:
        break;
    }
    return num(m_number);
}

std::optional<QString> Cell::csv() const {
    switch (m_kind) {
    case Kind::Flag:
        return m_flag ? QStringLiteral("1") : QStringLiteral("0");
    case Kind::Text:
        return std::nullopt;
    case Kind::Number:
        break;
    }
    return m_number ? csvNumber(*m_number) : QString();
}

QString Cell::table() const {
    switch (m_kind) {
    case Kind::Flag:
        if (!m_text.isEmpty())
            return m_flag ? m_text : m_no;
        return m_flag ? QStringLiteral("yes") : QStringLiteral("no");
    case Kind::Text:
        return m_text;
    case Kind::Number:
        break;
    }
    if (!m_text.isEmpty() && !(m_number && std::isfinite(*m_number)))
        return m_text;
    return cell(m_number);
}

CoordinateUnits::CoordinateUnits(Coordinate c) {
    const bool rotation = c == Coordinate::Rotation;
    q = rotation ? QStringLiteral("rad") : QStringLiteral("m");
    force = rotation ? QStringLiteral("N·m") : QStringLiteral("N");
    stiffness = rotation ? QStringLiteral("N·m/rad") : QStringLiteral("N/m");
    inertia = rotation ? QStringLiteral("kg·m²") : QStringLiteral("kg");
}

QString parameterUnit(const Design& d, const QString& path) {
    ParameterDescription p;
    try {
        p = describeParameter(d, path.toStdString());
    } catch (const DesignError&) {
        return {};
    }
    const CoordinateUnits u(d.payload.coordinate);
    if (p.inQUnits)
        return u.q;
    if (!p.unit.empty())
        return QString::fromStdString(p.unit);
    switch (p.quantity) {
    case Quantity::Dimensionless:
    case Quantity::Count:
    case Quantity::Coefficient: // its unit depends on the power: given in p.unit when known
        return {};
    case Quantity::Length: return QStringLiteral("m");
    case Quantity::Angle: return QStringLiteral("rad");
    case Quantity::Mass: return QStringLiteral("kg");
    case Quantity::Force: return u.force;
    case Quantity::Stiffness: return u.stiffness;
    case Quantity::SpringRate: return QStringLiteral("N/m");
    case Quantity::Pressure: return QStringLiteral("Pa");
    case Quantity::Area: return QStringLiteral("m²");
    case Quantity::Volume: return QStringLiteral("m³");
    case Quantity::FlexuralRigidity: return QStringLiteral("N·m²");
    case Quantity::MagneticMoment: return QStringLiteral("A·m²");
    }
    return {};
}

std::vector<std::size_t> indices(std::size_t n, std::size_t stride) {
    std::vector<std::size_t> v;
    for (std::size_t i = 0; i < n; i += std::max<std::size_t>(1, stride))
        v.push_back(i);
    return v;
}

} // namespace isolab::cli
