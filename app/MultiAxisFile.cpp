#include "MultiAxisFile.h"

#include "JsonWriter.h"
#include "Migrations.h"
#include "ProjectReader.h"
#include "model/DesignFields.hpp"
#include "model/Model.hpp"

#include <QJsonArray>

#include <cmath>

namespace isolab {
namespace {

QString q(std::string_view v) {
    return QString::fromUtf8(v.data(), qsizetype(v.size()));
}
QString axisPath(Axis a, const QString& rest = {}) {
    const QString base = "axes." + q(toString(a));
    return rest.isEmpty() ? base : base + "." + rest;
}

/// The shared payload key ("mass" of "payload.mass") and the other payload keys of an axis.
bool isPayloadAxisKey(const QString& key) {
    for (const DesignField& f : designFields())
        if (f.section() == "payload" && q(f.key()) == key)
            return !isSharedAxisKey(f.path);
    return false;
}

/// Top-level keys of a one-axis file that belong to each axis in a multi-axis file
/// (original, added, damping, range, …): every top key but the shared ones and the file's own.
bool isAxisTopKey(const QString& key) {
    if (key == "format" || key == "version" || key == "view" || key == "payload")
        return false;
    for (const char* k : fileTopLevelKeys())
        if (q(k) == key)
            return !isSharedAxisKey(k);
    return false;
}

class MultiAxisReader {
public:
    MultiAxisReader(const QString& source, const QString& baseDir, ProjectDocument& doc)
        : m_source(source), m_baseDir(baseDir), m_doc(doc) {}

    void read(const QJsonObject& root);

private:
    [[noreturn]] void fail(const QString& path, const QString& reason) const {
        throw ProjectFileError(m_source, path, reason);
    }
    void expect(bool ok, const QJsonValue& v, const QString& path, const char* what) const {
        if (!ok)
            fail(path, QStringLiteral("expected %1, got ").arg(QLatin1String(what)) +
                           ProjectReader::describe(v));
    }
    Axis axisName(const QJsonValue& v, const QString& path) const {
        expect(v.isString(), v, path, "an axis name (z, x or y)");
        const auto a = axisFromString(v.toString().toStdString());
        if (!a)
            fail(path, "unknown axis " + ProjectReader::describe(v) + " (expected z, x or y)");
        return *a;
    }
    void keep(const QString& path, const QJsonValue& v, MultiAxisDesign& p) {
        p.extra[path.toStdString()] = json::rawText(v);
        m_doc.warnings << QStringLiteral(
                              "%1: unknown key kept as is (this version does not use it)")
                              .arg(path);
    }
    AxisEntry sameAsAxis(Axis a, const QJsonObject& o);
    AxisEntry ownAxis(Axis a, const QJsonObject& o, const QJsonObject& root);

    QString m_source;
    QString m_baseDir;
    ProjectDocument& m_doc;
};

AxisEntry MultiAxisReader::sameAsAxis(Axis a, const QJsonObject& o) {
    AxisEntry e;
    e.sameAs = axisName(o.value("same_as"), axisPath(a, "same_as"));
    for (auto it = o.begin(); it != o.end(); ++it) {
        if (it.key() == "same_as")
            continue;
        if (it.key() != "stage_mass")
            fail(axisPath(a, it.key()), QStringLiteral("axis %1 is a copy of axis %2 (same_as): "
                                                       "only stage_mass may be given beside it")
                                            .arg(q(toString(a)), q(toString(*e.sameAs))));
        expect(it.value().isDouble(), it.value(), axisPath(a, "stage_mass"), "a number (kg)");
        e.stageMass = it.value().toDouble();
    }
    return e;
}

AxisEntry MultiAxisReader::ownAxis(Axis a, const QJsonObject& o, const QJsonObject& root) {
    AxisEntry e;
    // One axis is read as a one-axis file: the axis's keys and the project's shared ones.
    QJsonObject single = o;
    for (auto it = o.begin(); it != o.end(); ++it)
        if (it.key() == "format" || it.key() == "version" ||
            isSharedAxisKey(it.key().toStdString()))
            fail(axisPath(a, it.key()), "belongs to the whole project: give it at the top level");
    if (o.contains("stage_mass")) {
        const QJsonValue v = o.value("stage_mass");
        expect(v.isDouble(), v, axisPath(a, "stage_mass"), "a number (kg)");
        e.stageMass = v.toDouble();
        single.remove("stage_mass");
    }
    QJsonObject payload;
    if (o.contains("payload")) {
        expect(o.value("payload").isObject(), o.value("payload"), axisPath(a, "payload"),
               "an object {...}");
        payload = o.value("payload").toObject();
        if (payload.contains("mass"))
            fail(axisPath(a, "payload.mass"),
                 "the payload mass is shared by every axis: give it as payload.mass at the top "
                 "level (and each stage's own moving mass as stage_mass)");
    }
    payload.insert("mass", root.value("payload").toObject().value("mass"));
    single.insert("payload", payload);
    for (const char* k : {"title", "description", "gravity"})
        if (root.contains(k))
            single.insert(k, root.value(k));
    single.insert("format", "isolab");
    single.insert("version", Migrations::kCurrentVersion);
    if (single.contains("view")) { // an axis has no view state of its own: kept as unknown
        single.remove("view");
        e.design.extra["view"] = json::rawText(o.value("view"));
    }

    ProjectDocument sub;
    try {
        ProjectReader(m_source, m_baseDir, sub).read(single);
    } catch (const ProjectFileError& err) {
        const std::string path = err.path().toStdString();
        if (path.empty() || isSharedAxisKey(path))
            throw;
        fail(axisPath(a, err.path()), err.reason());
    }
    for (const QString& w : sub.warnings)
        m_doc.warnings << axisPath(a) + "." + w;
    if (e.design.extra.count("view"))
        m_doc.warnings << axisPath(a, "view") +
                              ": unknown key kept as is (the view state is the project's)";
    sub.design.extra.insert(e.design.extra.begin(), e.design.extra.end());
    e.design = sub.design;
    return e;
}

void MultiAxisReader::read(const QJsonObject& root) {
    MultiAxisDesign p;
    // The payload: its mass is shared; coordinate, orientation and arm are each axis's.
    if (!root.contains("payload"))
        fail("payload", "missing: the payload {\"mass\": …} shared by every axis");
    expect(root.value("payload").isObject(), root.value("payload"), "payload", "an object {...}");
    const QJsonObject payload = root.value("payload").toObject();
    if (!payload.contains("mass"))
        fail("payload.mass", "missing parameter (Mass, kg)");
    for (auto it = payload.begin(); it != payload.end(); ++it) {
        if (it.key() == "mass")
            continue;
        if (isPayloadAxisKey(it.key()))
            fail("payload." + it.key(),
                 "each axis has its own: give it in axes.AXIS.payload." + it.key());
        keep("payload." + it.key(), it.value(), p);
    }

    for (auto it = root.begin(); it != root.end(); ++it) {
        const QString k = it.key();
        if (isAxisTopKey(k))
            fail(k, "in a multi-axis project this belongs to each axis: give it as axes.AXIS." + k);
        static const QStringList known = {"format",  "version", "title", "description", "gravity",
                                          "payload", "stack",   "axes",  "view"};
        if (!known.contains(k))
            keep(k, it.value(), p);
    }

    expect(root.value("axes").isObject(), root.value("axes"), "axes", "an object {...}");
    const QJsonObject axes = root.value("axes").toObject();
    if (axes.isEmpty())
        fail("axes", "expected at least one axis (z, x or y)");
    for (auto it = axes.begin(); it != axes.end(); ++it) {
        const auto a = axisFromString(it.key().toStdString());
        if (!a)
            fail("axes." + it.key(), "unknown axis \"" + it.key() + "\" (expected z, x or y)");
        expect(it.value().isObject(), it.value(), axisPath(*a), "an object {...}");
    }
    bool sharedRead = false;
    for (Axis a : allAxes()) {
        const QString name = q(toString(a));
        if (!axes.contains(name))
            continue;
        const QJsonObject o = axes.value(name).toObject();
        if (o.contains("same_as")) {
            p.axes[a] = sameAsAxis(a, o);
            continue;
        }
        p.axes[a] = ownAxis(a, o, root);
        if (!sharedRead) { // the shared values, as the first axis read and checked them
            const Design& d = p.axes[a].design;
            p.title = d.title;
            p.description = d.description;
            p.gravity = d.gravity;
            p.payloadMass = d.payload.mass;
            sharedRead = true;
        }
    }

    if (root.contains("stack")) {
        expect(root.value("stack").isArray(), root.value("stack"), "stack",
               "a list of axes from the ground up, e.g. [\"x\", \"y\", \"z\"]");
        const QJsonArray s = root.value("stack").toArray();
        for (qsizetype i = 0; i < s.size(); ++i)
            p.stack.push_back(axisName(s[i], QStringLiteral("stack[%1]").arg(i)));
    } else if (p.axes.size() == 1) {
        p.stack = {p.axes.begin()->first};
    } else {
        fail("stack", "missing: the axes from the ground up, e.g. [\"x\", \"y\", \"z\"]");
    }

    shareValues(p);
    try {
        validateMultiAxis(p);
    } catch (const DesignError& e) {
        fail(q(e.path()), q(e.message()));
    }
    // Each axis with the mass it supports: a pendulum's range, a balanced preload, …
    for (Axis a : axesOf(p)) {
        try {
            (void)Model::build(axisDesign(p, a));
        } catch (const DesignError& e) {
            Axis own = a;
            while (p.axes.at(own).sameAs)
                own = *p.axes.at(own).sameAs;
            const QString note =
                own == a
                    ? QString()
                    : QStringLiteral(" (as axis %1, with its supported mass)").arg(q(toString(a)));
            fail(axisPath(own, q(e.path())), q(e.message()) + note);
        } catch (const std::exception& e) {
            fail(axisPath(a), QString::fromUtf8(e.what()));
        }
    }
    if (root.contains("view")) {
        expect(root.value("view").isObject(), root.value("view"), "view", "an object {...}");
        m_doc.view = root.value("view").toObject();
    }
    m_doc.design = axisDesign(p, axesOf(p).front());
    m_doc.multiAxis = std::move(p);
}

} // namespace

bool isSharedAxisKey(const std::string& path) {
    return path == "title" || path == "description" || path == "gravity" ||
           path == fieldpath::kPayloadMass;
}

bool writesAsOneAxis(const MultiAxisDesign& p) {
    if (p.axes.size() != 1 || !p.extra.empty())
        return false;
    const AxisEntry& e = p.axes.begin()->second;
    return !e.stageMass && !e.sameAs && !e.design.extra.count("view");
}

void readMultiAxis(const QJsonObject& root, const QString& source, const QString& baseDir,
                   ProjectDocument& doc) {
    MultiAxisReader(source, baseDir, doc).read(root);
}

QByteArray multiAxisJson(const ProjectDocument& doc) {
    const MultiAxisDesign& p = *doc.multiAxis;
    QByteArray out = "{\n";
    bool first = true;
    auto member = [&](const std::string& key) {
        out += first ? "  " : ",\n  ";
        first = false;
        json::appendString(out, key);
        out += ": ";
    };
    member("format");
    out += "\"isolab\"";
    member("version");
    json::appendNumber(out, Migrations::kCurrentVersion);
    member("title");
    json::appendString(out, p.title);
    if (!p.description.empty()) {
        member("description");
        json::appendString(out, p.description);
    }
    member("gravity");
    json::appendNumber(out, p.gravity);
    member("payload");
    {
        json::ObjectWriter w(out);
        w.number("mass", p.payloadMass);
        for (const auto& [k, v] : p.extra)
            if (k.rfind("payload.", 0) == 0)
                w.raw(k.substr(8), v);
        w.close();
    }
    member("stack");
    out += '[';
    for (std::size_t i = 0; i < p.stack.size(); ++i) {
        out += i ? ", " : "";
        json::appendString(out, std::string(toString(p.stack[i])));
    }
    out += ']';
    member("axes");
    out += "{\n";
    const std::vector<Axis> axes = axesOf(p);
    for (std::size_t i = 0; i < axes.size(); ++i) {
        const AxisEntry& e = p.axes.at(axes[i]);
        out += "    ";
        json::appendString(out, std::string(toString(axes[i])));
        out += ": ";
        if (e.sameAs) {
            json::ObjectWriter w(out);
            w.string("same_as", std::string(toString(*e.sameAs)));
            if (e.stageMass)
                w.number("stage_mass", *e.stageMass);
            w.close();
        } else {
            std::vector<std::pair<std::string, QByteArray>> leading;
            if (e.stageMass) {
                QByteArray m;
                json::appendNumber(m, *e.stageMass);
                leading.emplace_back("stage_mass", m);
            }
            ProjectDocument one;
            one.design = e.design;
            QByteArray text = ProjectFile::designJson(one, true, leading);
            text.chop(1); // its final newline
            out += text.replace("\n", "\n    ");
        }
        out += i + 1 < axes.size() ? ",\n" : "\n";
    }
    out += "  }";
    member("view");
    json::appendValue(out, doc.view);
    for (const auto& [k, v] : p.extra) {
        if (k.rfind("payload.", 0) == 0)
            continue;
        member(k);
        out += QByteArray::fromStdString(v);
    }
    out += "\n}\n";
    return out;
}

} // namespace isolab
