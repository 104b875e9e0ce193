#include "ParameterInfo.h"

#include <QCoreApplication>

namespace isolab {
namespace {

units::DisplayUnit unitOf(Quantity q, bool inQUnits, const std::string& unit, Coordinate c) {
    if (inQUnits)
        return units::forCoordinate(c);
    if (q != Quantity::Dimensionless && q != Quantity::Coefficient)
        return units::forQuantity(q, c);
    return {QString::fromStdString(unit), 1.0};
}

} // namespace

QString ParameterInfo::title() const {
    return unit.symbol.isEmpty() ? name : QStringLiteral("%1 (%2)").arg(name, unit.symbol);
}

units::DisplayUnit displayUnit(const ParameterDescription& p, Coordinate c) {
    return unitOf(p.quantity, p.inQUnits, p.unit, c);
}

units::DisplayUnit displayUnit(const DesignField& f, Coordinate c) {
    return unitOf(f.quantity, f.inQUnits, f.unitFor(c), c);
}

QString fieldText(const DesignField& f, const Design& d, int digits) {
    switch (f.kind) {
    case FieldKind::Number: return units::format(f.get(d), displayUnit(f, d.payload.coordinate), digits);
    case FieldKind::Integer: return QString::number(f.get(d), 'f', 0);
    case FieldKind::Choice: return QString::fromStdString(f.choiceText(d));
    case FieldKind::Text: return QString::fromStdString(*f.text(const_cast<Design&>(d)));
    }
    return {};
}

ParameterInfo parameterInfo(const Design& d, const std::string& path) {
    ParameterDescription p;
    try {
        p = describeParameter(d, path);
    } catch (const DesignError&) {
        return {QString::fromStdString(path), {QString(), 1.0}};
    }
    const QString label =
        QCoreApplication::translate("ParameterInfo", p.label.c_str());
    const QString name = p.element.empty()
                             ? label
                             : QString::fromStdString(p.element) + QStringLiteral(" · ") + label;
    return {name, displayUnit(p, d.payload.coordinate)};
}

} // namespace isolab
