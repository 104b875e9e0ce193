#include "ProjectReader.h"

#include "model/Catalogue.hpp"

namespace isolab {
namespace {

QStringList typeNames() {
    QStringList l;
    for (const auto& t : elementCatalogue())
        l << QString::fromStdString(t.type);
    return l;
}

} // namespace

ElementData ProjectReader::element(const QJsonValue& v, const QString& path) {
    const QJsonObject o = object(v, path);
    ElementData e;
    if (!o.contains("type"))
        fail(join(path, "type"), "missing element type (one of " + typeNames().join(", ") + ")");
    e.type = s(string(o.value("type"), join(path, "type")));
    const ElementType* t = findElementType(e.type);
    if (!t)
        fail(join(path, "type"), "unknown element type " + describe(o.value("type")) +
                                     " (known: " + typeNames().join(", ") + ")");
    QStringList known{"type", "name", "center", "enabled"};
    if (o.contains("name"))
        e.name = s(string(o.value("name"), join(path, "name")));
    if (o.contains("center"))
        e.center = number(o.value("center"), join(path, "center"));
    if (o.contains("enabled"))
        e.enabled = boolean(o.value("enabled"), join(path, "enabled"));
    for (const auto& p : t->params) {
        const QString key = q(p.key);
        known << key;
        if (!o.contains(key))
            continue; // a missing required parameter is reported by validateElementData
        const QJsonValue pv = o.value(key);
        const QString ppath = join(path, key);
        if (pv.isString() && pv.toString() == "balance") {
            if (!p.balanceAllowed)
                fail(ppath, "\"balance\" is not allowed for " + q(p.label).toLower() +
                                " (expected a number)");
            e.balance.insert(p.key);
            continue;
        }
        if (!pv.isDouble())
            fail(ppath, QString("expected a number") + (p.balanceAllowed ? " or \"balance\"" : "") +
                            ", got " + describe(pv));
        e.numbers[p.key] = number(pv, ppath);
    }
    for (const auto& c : t->choices) {
        const QString key = q(c.key);
        known << key;
        if (!o.contains(key))
            continue;
        QStringList values;
        for (const auto& x : c.values)
            values << q(x);
        e.choices[c.key] = s(choice(o.value(key), join(path, key), values));
    }
    if (t->extra == ElementExtra::Children) {
        known << "elements";
        if (!o.contains("elements"))
            fail(join(path, "elements"), "missing: a series chain lists its two elements");
        e.children = elementList(o.value("elements"), join(path, "elements"));
    }
    if (t->extra == ElementExtra::Expression) {
        known << "energy" << "constants";
        if (!o.contains("energy"))
            fail(join(path, "energy"), "missing: the energy U(q) as a formula in q");
        e.expression = s(string(o.value("energy"), join(path, "energy")));
        if (e.expression.empty())
            fail(join(path, "energy"), "the formula is empty");
        if (o.contains("constants")) {
            const QJsonObject c = object(o.value("constants"), join(path, "constants"));
            for (auto it = c.begin(); it != c.end(); ++it) {
                const QString cpath = join(join(path, "constants"), it.key());
                if (it.key() == "q")
                    fail(cpath, "\"q\" is the coordinate and cannot be a constant");
                e.constants[s(it.key())] = number(it.value(), cpath);
            }
        }
    }
    if (t->extra == ElementExtra::Table) {
        known << "points";
        if (!o.contains("points"))
            fail(join(path, "points"),
                 "missing: a list of [q, F] pairs or the name of a CSV file");
        e.points = points(o.value("points"), join(path, "points"), &e.pointsFile);
    }
    for (auto it = o.begin(); it != o.end(); ++it) {
        if (known.contains(it.key()))
            continue;
        e.extra[s(it.key())] = json::rawText(it.value());
        unknown(join(path, it.key()));
    }
    return e;
}

std::vector<ElementData> ProjectReader::elementList(const QJsonValue& v, const QString& path) {
    const QJsonArray a = array(v, path);
    std::vector<ElementData> out;
    for (qsizetype i = 0; i < a.size(); ++i)
        out.push_back(element(a[i], QStringLiteral("%1[%2]").arg(path).arg(i)));
    return out;
}

std::vector<std::array<double, 2>> ProjectReader::points(const QJsonValue& v, const QString& path,
                                                  std::string* file) {
    std::vector<std::array<double, 2>> pts;
    if (v.isString()) {
        *file = s(v.toString());
        pts = csv(v.toString(), path);
    } else {
        const QJsonArray a = array(v, path);
        for (qsizetype i = 0; i < a.size(); ++i) {
            const QString ipath = QStringLiteral("%1[%2]").arg(path).arg(i);
            const QJsonArray pair = array(a[i], ipath);
            if (pair.size() != 2)
                fail(ipath, QStringLiteral("expected a pair [q, F], got %1 values").arg(pair.size()));
            pts.push_back({number(pair[0], ipath + "[0]"), number(pair[1], ipath + "[1]")});
        }
    }
    ProjectFile::checkForceTable(pts, m_source, path);
    return pts;
}

} // namespace isolab
