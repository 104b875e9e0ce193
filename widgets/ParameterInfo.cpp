#include "ParameterInfo.h"

#include "model/Catalogue.hpp"

#include <QCoreApplication>
#include <QRegularExpression>

namespace isolab {
namespace {

QString tr(const char* s) { return QCoreApplication::translate("ParameterInfo", s); }

QString elementName(const ElementData& e) {
    if (!e.name.empty())
        return QString::fromStdString(e.name);
    const ElementType* t = findElementType(e.type);
    return t ? QString::fromStdString(t->label) : QString::fromStdString(e.type);
}

} // namespace

QString ParameterInfo::title() const {
    return unit.symbol.isEmpty() ? name : QStringLiteral("%1 (%2)").arg(name, unit.symbol);
}

ParameterInfo parameterInfo(const Design& d, const std::string& pathStd) {
    const QString path = QString::fromStdString(pathStd);
    const Coordinate c = d.payload.coordinate;
    const units::DisplayUnit q = units::forCoordinate(c);
    if (path == QLatin1String("payload.mass"))
        return {tr("Payload mass"), units::forQuantity(Quantity::Mass, c)};
    if (path == QLatin1String("payload.arm"))
        return {tr("Payload arm"), units::forQuantity(Quantity::Length, c)};
    if (path == QLatin1String("gravity"))
        return {tr("Gravity"), {QStringLiteral("m/s²"), 1.0}};
    if (path == QLatin1String("damping.viscous"))
        return {tr("Viscous damping"),
                {c == Coordinate::Rotation ? QStringLiteral("N·m·s/rad") : QStringLiteral("N·s/m"),
                 1.0}};
    if (path == QLatin1String("operating_point"))
        return {tr("Operating point"), q};

    // original[i] / added[i], then any number of series children, then the key.
    static const QRegularExpression head(QStringLiteral(R"(^(original|added)\[(\d+)\])"));
    static const QRegularExpression child(QStringLiteral(R"(^\.elements\[(\d+)\])"));
    const auto m = head.match(path);
    if (!m.hasMatch())
        return {path, {QString(), 1.0}};
    const auto& list = m.captured(1) == QLatin1String("original") ? d.original : d.added;
    const auto i = m.captured(2).toULongLong();
    if (i >= list.size())
        return {path, {QString(), 1.0}};
    const ElementData* e = &list[i];
    QString name = elementName(*e);
    QString rest = path.mid(m.capturedLength());
    for (auto cm = child.match(rest); cm.hasMatch(); cm = child.match(rest)) {
        const auto k = cm.captured(1).toULongLong();
        if (k >= e->children.size())
            return {path, {QString(), 1.0}};
        e = &e->children[k];
        name += QStringLiteral(" › ") + elementName(*e);
        rest = rest.mid(cm.capturedLength());
    }
    if (rest == QLatin1String(".center"))
        return {name + QStringLiteral(" · ") + tr("Centre"), q};
    if (rest.startsWith(QLatin1String(".constants.")))
        return {name + QStringLiteral(" · ") + rest.mid(11), {QString(), 1.0}};
    const ElementType* t = findElementType(e->type);
    const ParamSpec* spec = t && rest.startsWith(QLatin1Char('.'))
                                ? t->param(rest.mid(1).toStdString())
                                : nullptr;
    if (!spec)
        return {path, {QString(), 1.0}};
    return {name + QStringLiteral(" · ") + QString::fromStdString(spec->label),
            units::forQuantity(spec->quantity, c)};
}

} // namespace isolab
