#include "ProjectFile.h"

#include "Migrations.h"
#include "PointsCsv.h"
#include "model/Catalogue.hpp"
#include "model/Model.hpp"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonParseError>
#include <QJsonValue>
#include <QMap>
#include <QMutex>
#include <QSaveFile>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <optional>
#include <set>
#include <vector>

// Registers the compiled-in examples. (Global namespace on purpose: Q_INIT_RESOURCE declares
// the resource's init function where it is used, and the function is global.)
static void initExampleResources() { Q_INIT_RESOURCE(isolab_resources); }

namespace isolab {

namespace {
QString joinMessage(const QString& file, const QString& path, const QString& reason) {
    QString m = file;
    if (!path.isEmpty())
        m += (m.isEmpty() ? "" : ": ") + path;
    if (!reason.isEmpty())
        m += (m.isEmpty() ? "" : ": ") + reason;
    return m;
}
} // namespace

ProjectFileError::ProjectFileError(const QString& file, const QString& path, const QString& reason)
    : std::runtime_error(joinMessage(file, path, reason).toStdString()), m_file(file),
      m_path(path), m_reason(reason) {}

namespace {

constexpr qint64 kMaxFileSize = 16 * 1024 * 1024;
const QString kExamplePrefix = QStringLiteral("example:");

QString q(const std::string& s) { return QString::fromStdString(s); }
std::string s(const QString& v) { return v.toStdString(); }

// ---------------------------------------------------------------------------------------------
// Writing: a small JSON writer with a fixed layout and shortest round-trip numbers.

void appendNumber(QByteArray& out, double v) {
    if (!std::isfinite(v)) {
        out += "null";
        return;
    }
    if (v == 0) {
        out += std::signbit(v) ? "-0" : "0";
        return;
    }
    char buf[64];
    const double a = std::abs(v);
    const auto fmt = (a >= 1e-4 && a < 1e15) ? std::chars_format::fixed
                                             : std::chars_format::scientific;
    auto r = std::to_chars(buf, buf + sizeof buf, v, fmt);
    out.append(buf, r.ptr - buf);
}

void appendString(QByteArray& out, const QString& text) {
    out += '"';
    for (const char c : text.toUtf8()) {
        switch (c) {
        case '"': out += "\\\""; break;
        case '\\': out += "\\\\"; break;
        case '\n': out += "\\n"; break;
        case '\r': out += "\\r"; break;
        case '\t': out += "\\t"; break;
        case '\b': out += "\\b"; break;
        case '\f': out += "\\f"; break;
        default:
            if (static_cast<unsigned char>(c) < 0x20) {
                char buf[8];
                std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned char>(c));
                out += buf;
            } else {
                out += c;
            }
        }
    }
    out += '"';
}
void appendString(QByteArray& out, const std::string& text) { appendString(out, q(text)); }

/// Any JSON value, compact on one line (", " and ": " separators, object keys sorted).
void appendValue(QByteArray& out, const QJsonValue& v) {
    switch (v.type()) {
    case QJsonValue::Null:
    case QJsonValue::Undefined: out += "null"; break;
    case QJsonValue::Bool: out += v.toBool() ? "true" : "false"; break;
    case QJsonValue::Double: appendNumber(out, v.toDouble()); break;
    case QJsonValue::String: appendString(out, v.toString()); break;
    case QJsonValue::Array: {
        out += '[';
        const QJsonArray a = v.toArray();
        for (qsizetype i = 0; i < a.size(); ++i) {
            if (i)
                out += ", ";
            appendValue(out, a[i]);
        }
        out += ']';
        break;
    }
    case QJsonValue::Object: {
        out += '{';
        const QJsonObject o = v.toObject();
        bool first = true;
        for (auto it = o.begin(); it != o.end(); ++it) {
            if (!first)
                out += ", ";
            first = false;
            appendString(out, it.key());
            out += ": ";
            appendValue(out, it.value());
        }
        out += '}';
        break;
    }
    }
}

/// A raw JSON value kept from a file (stored as compact text in Design::extra).
std::string rawText(const QJsonValue& v) {
    QByteArray b;
    appendValue(b, v);
    return b.toStdString();
}

/// Accumulates `"key": value` members of one object on one line.
class ObjectWriter {
public:
    explicit ObjectWriter(QByteArray& out) : m_out(out) { m_out += '{'; }
    void key(const std::string& k) {
        if (!m_first)
            m_out += ", ";
        m_first = false;
        appendString(m_out, k);
        m_out += ": ";
    }
    void number(const std::string& k, double v) {
        key(k);
        appendNumber(m_out, v);
    }
    void string(const std::string& k, const std::string& v) {
        key(k);
        appendString(m_out, v);
    }
    void raw(const std::string& k, const std::string& json) {
        key(k);
        m_out += QByteArray::fromStdString(json);
    }
    void close() { m_out += '}'; }
    QByteArray& out() { return m_out; }

private:
    QByteArray& m_out;
    bool m_first = true;
};

/// Extras of a section ("payload.color" for section "payload"), in key order. A kept key may
/// itself hold a dot ("payload.color.rgb" is the key "color.rgb"): written here too, not lost.
void writeSectionExtras(ObjectWriter& w, const Design& d, const std::string& section) {
    const std::string prefix = section + ".";
    for (const auto& [k, v] : d.extra)
        if (k.size() > prefix.size() && k.compare(0, prefix.size(), prefix) == 0)
            w.raw(k.substr(prefix.size()), v);
}

void writeElementFull(QByteArray& out, const ElementData& e);

/// `"random": {"psd": [[f, S], …] | "csv": path, "duration": T, "seed": n}` (SPEC §1.5).
void writeRandomExcitation(ObjectWriter& parent, const RandomExcitation& r) {
    parent.key("random");
    ObjectWriter w(parent.out());
    if (!r.csvFile.empty()) {
        w.string("csv", r.csvFile);
    } else {
        w.key("psd");
        QByteArray& out = w.out();
        out += '[';
        for (std::size_t i = 0; i < r.psd.size(); ++i) {
            out += i ? ", [" : "[";
            appendNumber(out, r.psd[i][0]);
            out += ", ";
            appendNumber(out, r.psd[i][1]);
            out += ']';
        }
        out += ']';
    }
    w.number("duration", r.duration);
    w.number("seed", double(r.seed));
    for (const auto& [k, v] : r.extra)
        w.raw(k, v);
    w.close();
}

void writeElementList(QByteArray& out, const std::vector<ElementData>& list) {
    if (list.empty()) {
        out += "[]";
        return;
    }
    out += "[\n";
    for (std::size_t i = 0; i < list.size(); ++i) {
        out += "    ";
        writeElementFull(out, list[i]);
        out += i + 1 < list.size() ? ",\n" : "\n";
    }
    out += "  ]";
}

void writeElementFull(QByteArray& out, const ElementData& e) {
    ObjectWriter w(out);
    w.string("type", e.type);
    if (!e.name.empty())
        w.string("name", e.name);
    if (!e.enabled) {
        w.key("enabled");
        out += "false";
    }
    if (e.center != 0)
        w.number("center", e.center);
    const ElementType* t = findElementType(e.type);
    std::set<std::string> written;
    auto writeParam = [&](const std::string& key) {
        if (written.count(key))
            return;
        if (e.balance.count(key)) {
            w.string(key, "balance");
            written.insert(key);
        } else if (auto it = e.numbers.find(key); it != e.numbers.end()) {
            w.number(key, it->second);
            written.insert(key);
        }
    };
    if (t)
        for (const auto& p : t->params)
            writeParam(p.key);
    for (const auto& kv : e.numbers)
        writeParam(kv.first);
    for (const auto& k : e.balance)
        writeParam(k);
    std::set<std::string> choicesWritten;
    if (t)
        for (const auto& c : t->choices)
            if (auto it = e.choices.find(c.key); it != e.choices.end()) {
                w.string(c.key, it->second);
                choicesWritten.insert(c.key);
            }
    for (const auto& [k, v] : e.choices)
        if (!choicesWritten.count(k))
            w.string(k, v);
    if ((t && t->extra == ElementExtra::Children) || !e.children.empty()) {
        w.key("elements");
        out += '[';
        for (std::size_t i = 0; i < e.children.size(); ++i) {
            if (i)
                out += ", ";
            writeElementFull(out, e.children[i]);
        }
        out += ']';
    }
    if ((t && t->extra == ElementExtra::Expression) || !e.expression.empty()) {
        w.string("energy", e.expression);
        w.key("constants");
        ObjectWriter cw(out);
        for (const auto& [k, v] : e.constants)
            cw.number(k, v);
        cw.close();
    }
    if ((t && t->extra == ElementExtra::Table) || !e.points.empty() || !e.pointsFile.empty()) {
        w.key("points");
        if (!e.pointsFile.empty()) {
            appendString(out, e.pointsFile);
        } else {
            out += '[';
            for (std::size_t i = 0; i < e.points.size(); ++i) {
                if (i)
                    out += ", ";
                out += '[';
                appendNumber(out, e.points[i][0]);
                out += ", ";
                appendNumber(out, e.points[i][1]);
                out += ']';
            }
            out += ']';
        }
    }
    for (const auto& [k, v] : e.extra)
        w.raw(k, v);
    w.close();
}

const char* toString(Coordinate c) { return c == Coordinate::Rotation ? "rotation" : "translation"; }
const char* toString(Orientation o) { return o == Orientation::Horizontal ? "horizontal" : "vertical"; }
const char* toString(RecenterMode m) {
    switch (m) {
    case RecenterMode::Continuous: return "continuous";
    case RecenterMode::Ratchet: return "ratchet";
    case RecenterMode::None: break;
    }
    return "none";
}

// ---------------------------------------------------------------------------------------------
// Reading.

/// The JSON path at a byte offset of (possibly malformed) JSON text, for parse errors.
QString pathAtOffset(const QByteArray& text, qsizetype offset) {
    struct Frame {
        bool object = false;
        QString key;
        int index = 0;
        bool expectingKey = false;
    };
    std::vector<Frame> stack;
    for (qsizetype i = 0; i < offset && i < text.size(); ++i) {
        const char c = text[i];
        if (c == '"') {
            QByteArray str;
            for (++i; i < text.size() && text[i] != '"'; ++i) {
                if (text[i] == '\\')
                    ++i;
                if (i < text.size())
                    str += text[i];
            }
            if (!stack.empty() && stack.back().object && stack.back().expectingKey) {
                stack.back().key = QString::fromUtf8(str);
                stack.back().expectingKey = false;
            }
        } else if (c == '{') {
            stack.push_back({true, {}, 0, true});
        } else if (c == '[') {
            stack.push_back({false, {}, 0, false});
        } else if (c == '}' || c == ']') {
            if (!stack.empty())
                stack.pop_back();
        } else if (c == ',' && !stack.empty()) {
            if (stack.back().object) {
                stack.back().expectingKey = true;
                stack.back().key.clear();
            } else {
                ++stack.back().index;
            }
        }
    }
    QString path;
    for (const auto& f : stack) {
        if (f.object) {
            if (f.key.isEmpty())
                break;
            path += (path.isEmpty() ? "" : ".") + f.key;
        } else {
            path += QStringLiteral("[%1]").arg(f.index);
        }
    }
    // Deeply nested input (the parser stops at 1024 levels): keep the message one short line.
    if (path.size() > 120)
        path = path.left(60) + QStringLiteral("...") + path.right(40) +
               QStringLiteral(" (%1 levels deep)").arg(stack.size());
    return path;
}

QString describe(const QJsonValue& v) {
    switch (v.type()) {
    case QJsonValue::Null: return "null";
    case QJsonValue::Bool: return v.toBool() ? "true" : "false";
    case QJsonValue::Double: {
        QByteArray b;
        appendNumber(b, v.toDouble());
        return QString::fromUtf8(b);
    }
    case QJsonValue::String: {
        QString t = v.toString();
        if (t.size() > 40)
            t = t.left(37) + "...";
        return "\"" + t + "\"";
    }
    case QJsonValue::Array: return "a list";
    case QJsonValue::Object: return "an object";
    case QJsonValue::Undefined: break;
    }
    return "nothing";
}

QString fmtNumber(double v) {
    QByteArray b;
    appendNumber(b, v);
    return QString::fromUtf8(b);
}

class Reader {
public:
    Reader(QString source, QString baseDir, ProjectDocument& doc)
        : m_source(std::move(source)), m_baseDir(std::move(baseDir)), m_doc(doc) {}

    [[noreturn]] void fail(const QString& path, const QString& reason) const {
        throw ProjectFileError(m_source, path, reason);
    }

    void read(QJsonObject root);
    /// A force table's points: inline pairs, or a string naming a CSV file.
    std::vector<std::array<double, 2>> points(const QJsonValue& v, const QString& path,
                                              std::string* file);

private:
    double number(const QJsonValue& v, const QString& path) const {
        if (!v.isDouble())
            fail(path, "expected a number, got " + describe(v));
        const double x = v.toDouble();
        if (!std::isfinite(x))
            fail(path, "expected a finite number, got " + describe(v));
        return x;
    }
    int integer(const QJsonValue& v, const QString& path) const {
        const double x = number(v, path);
        if (x != std::floor(x) || std::abs(x) > 1e9)
            fail(path, "expected a whole number, got " + describe(v));
        return static_cast<int>(x);
    }
    QString string(const QJsonValue& v, const QString& path) const {
        if (!v.isString())
            fail(path, "expected a text string, got " + describe(v));
        return v.toString();
    }
    bool boolean(const QJsonValue& v, const QString& path) const {
        if (!v.isBool())
            fail(path, "expected true or false, got " + describe(v));
        return v.toBool();
    }
    QJsonObject object(const QJsonValue& v, const QString& path) const {
        if (!v.isObject())
            fail(path, "expected an object {...}, got " + describe(v));
        return v.toObject();
    }
    QJsonArray array(const QJsonValue& v, const QString& path) const {
        if (!v.isArray())
            fail(path, "expected a list [...], got " + describe(v));
        return v.toArray();
    }
    QString choice(const QJsonValue& v, const QString& path, const QStringList& values) const {
        const QString t = string(v, path);
        if (!values.contains(t))
            fail(path, "expected one of " + values.join(", ") + ", got " + describe(v));
        return t;
    }
    void unknown(const QString& path) {
        m_doc.warnings << QStringLiteral("%1: unknown key kept as is (this version does not use it)")
                              .arg(path);
    }
    static QString join(const QString& parent, const QString& key) {
        return parent.isEmpty() ? key : parent + "." + key;
    }

    /// Reads a section object; every key not in `known` is kept in Design::extra.
    void keepUnknown(const QJsonObject& o, const QString& section, const QStringList& known) {
        for (auto it = o.begin(); it != o.end(); ++it) {
            if (known.contains(it.key()))
                continue;
            const QString path = join(section, it.key());
            m_doc.design.extra[s(path)] = rawText(it.value());
            unknown(path);
        }
    }

    ElementData element(const QJsonValue& v, const QString& path);
    std::vector<ElementData> elementList(const QJsonValue& v, const QString& path);
    std::vector<std::array<double, 2>> csv(const QString& name, const QString& path,
                                           const QString& columns = "q, F");
    RandomExcitation randomExcitation(const QJsonValue& v, const QString& path);

    QString m_source;
    QString m_baseDir;
    ProjectDocument& m_doc;
};

QStringList typeNames() {
    QStringList l;
    for (const auto& t : elementCatalogue())
        l << q(t.type);
    return l;
}

ElementData Reader::element(const QJsonValue& v, const QString& path) {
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
        e.extra[s(it.key())] = rawText(it.value());
        unknown(join(path, it.key()));
    }
    return e;
}

std::vector<ElementData> Reader::elementList(const QJsonValue& v, const QString& path) {
    const QJsonArray a = array(v, path);
    std::vector<ElementData> out;
    for (qsizetype i = 0; i < a.size(); ++i)
        out.push_back(element(a[i], QStringLiteral("%1[%2]").arg(path).arg(i)));
    return out;
}

std::vector<std::array<double, 2>> Reader::points(const QJsonValue& v, const QString& path,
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
    if (pts.size() < 2)
        fail(path, QStringLiteral("a force table needs at least 2 points, got %1").arg(pts.size()));
    for (std::size_t i = 1; i < pts.size(); ++i)
        if (!(pts[i][0] > pts[i - 1][0]))
            fail(QStringLiteral("%1[%2][0]").arg(path).arg(i),
                 "q must increase from one point to the next, got " + fmtNumber(pts[i][0]) +
                     " after " + fmtNumber(pts[i - 1][0]));
    return pts;
}

std::vector<std::array<double, 2>> Reader::csv(const QString& name, const QString& path,
                                               const QString& columns) {
    const QString full = QFileInfo(name).isAbsolute() || m_baseDir.isEmpty()
                             ? name
                             : QDir(m_baseDir).filePath(name);
    QFile f(full);
    // A device or pipe (/dev/stdin, a FIFO) could block the reader forever.
    if (QFileInfo::exists(full) && !QFileInfo(full).isFile())
        fail(path, "the CSV file \"" + name + "\" is not a regular file");
    if (QFileInfo(full).size() > kMaxFileSize)
        fail(path, "the CSV file \"" + name + "\" is larger than 16 MiB");
    if (!f.open(QIODevice::ReadOnly | QIODevice::Text))
        fail(path, "cannot read the CSV file \"" + name + "\" (" + f.errorString() + ")");
    std::vector<std::array<double, 2>> pts;
    int lineNo = 0;
    bool seenData = false;
    while (!f.atEnd()) {
        ++lineNo;
        const QString line = QString::fromUtf8(f.readLine()).trimmed();
        if (line.isEmpty() || line.startsWith('#'))
            continue;
        QStringList cells = line.split(line.contains(';') ? ';' : line.contains(',') ? ',' : '\t');
        if (cells.size() < 2)
            cells = line.split(' ', Qt::SkipEmptyParts);
        bool ok1 = false, ok2 = false;
        double x = 0, y = 0;
        if (cells.size() >= 2) {
            x = cells[0].trimmed().toDouble(&ok1);
            y = cells[1].trimmed().toDouble(&ok2);
        }
        if (!ok1 || !ok2 || !std::isfinite(x) || !std::isfinite(y)) {
            if (!seenData)
                continue; // a header line
            fail(path, QStringLiteral("\"%1\" line %2: expected two numbers %3, got \"%4\"")
                           .arg(name)
                           .arg(lineNo)
                           .arg(columns)
                           .arg(line.left(40)));
        }
        seenData = true;
        pts.push_back({x, y});
    }
    return pts;
}

/// `excitation.random` (SPEC §1.5): PSD points or a CSV file, duration, seed.
RandomExcitation Reader::randomExcitation(const QJsonValue& v, const QString& path) {
    const QJsonObject o = object(v, path);
    RandomExcitation r;
    const bool hasPsd = o.contains("psd"), hasCsv = o.contains("csv");
    if (hasPsd && hasCsv)
        fail(path, "give either \"psd\" points or a \"csv\" file, not both");
    if (!hasPsd && !hasCsv)
        fail(join(path, "psd"), "missing: the base-acceleration spectrum [[f_hz, S], ...] "
                                "(or \"csv\": a file of f_hz, S lines)");
    if (hasPsd) {
        const QJsonArray a = array(o.value("psd"), join(path, "psd"));
        for (qsizetype i = 0; i < a.size(); ++i) {
            const QString ipath = QStringLiteral("%1.psd[%2]").arg(path).arg(i);
            const QJsonArray pair = array(a[i], ipath);
            if (pair.size() != 2)
                fail(ipath, QStringLiteral("expected a pair [f_hz, S], got %1 values").arg(pair.size()));
            r.psd.push_back({number(pair[0], ipath + "[0]"), number(pair[1], ipath + "[1]")});
        }
    } else {
        const QString name = string(o.value("csv"), join(path, "csv"));
        r.csvFile = s(name);
        r.psd = csv(name, join(path, "csv"), "f_hz, S");
    }
    if (o.contains("duration"))
        r.duration = number(o.value("duration"), join(path, "duration"));
    if (o.contains("seed")) {
        const double seed = number(o.value("seed"), join(path, "seed"));
        if (seed < 0 || seed != std::floor(seed) || seed > 9007199254740992.0)
            fail(join(path, "seed"), "expected a whole number from 0 to 2^53, got " +
                                         describe(o.value("seed")));
        r.seed = static_cast<std::uint64_t>(seed);
    }
    for (auto it = o.begin(); it != o.end(); ++it) {
        if (QStringList{"psd", "csv", "duration", "seed"}.contains(it.key()))
            continue;
        r.extra[s(it.key())] = rawText(it.value());
        unknown(join(path, it.key()));
    }
    try {
        validateRandomExcitation(r, s(path));
    } catch (const DesignError& e) {
        fail(q(e.path()), q(e.message()));
    }
    return r;
}

void Reader::read(QJsonObject root) {
    Design& d = m_doc.design;
    // Format and version first: nothing else is meaningful without them.
    if (!root.contains("format"))
        fail("format", "missing: not an Isolab project (expected \"format\": \"isolab\")");
    if (root.value("format") != QJsonValue("isolab"))
        fail("format", "not an Isolab project: expected \"isolab\", got " +
                           describe(root.value("format")));
    if (!root.contains("version"))
        fail("version", QStringLiteral("missing (this program writes version %1)")
                            .arg(Migrations::kCurrentVersion));
    const int version = integer(root.value("version"), "version");
    if (version > Migrations::kCurrentVersion)
        fail("version", QStringLiteral("the file is version %1, newer than this program "
                                       "understands (up to %2); update Isolab to open it")
                            .arg(version)
                            .arg(Migrations::kCurrentVersion));
    if (version < Migrations::kOldestVersion)
        fail("version", QStringLiteral("unknown version %1").arg(version));
    Migrations::migrate(root, version, m_doc.warnings);

    if (root.contains("title"))
        d.title = s(string(root.value("title"), "title"));
    if (root.contains("description"))
        d.description = s(string(root.value("description"), "description"));

    if (!root.contains("payload"))
        fail("payload", "missing: the payload {\"mass\": …}");
    const QJsonObject payload = object(root.value("payload"), "payload");
    if (!payload.contains("mass"))
        fail("payload.mass", "missing parameter (Mass, kg)");
    d.payload.mass = number(payload.value("mass"), "payload.mass");
    if (payload.contains("coordinate"))
        d.payload.coordinate =
            choice(payload.value("coordinate"), "payload.coordinate", {"translation", "rotation"}) ==
                    "rotation"
                ? Coordinate::Rotation
                : Coordinate::Translation;
    if (payload.contains("orientation"))
        d.payload.orientation = choice(payload.value("orientation"), "payload.orientation",
                                       {"vertical", "horizontal"}) == "horizontal"
                                    ? Orientation::Horizontal
                                    : Orientation::Vertical;
    if (payload.contains("arm"))
        d.payload.arm = number(payload.value("arm"), "payload.arm");
    else if (d.payload.coordinate == Coordinate::Rotation)
        fail("payload.arm", "missing: a rotation coordinate needs the payload arm (m)");
    keepUnknown(payload, "payload", {"mass", "coordinate", "orientation", "arm"});

    if (root.contains("gravity"))
        d.gravity = number(root.value("gravity"), "gravity");

    if (root.contains("damping")) {
        const QJsonObject damping = object(root.value("damping"), "damping");
        if (damping.contains("viscous"))
            d.viscousDamping = number(damping.value("viscous"), "damping.viscous");
        keepUnknown(damping, "damping", {"viscous"});
    }

    if (!root.contains("original"))
        fail("original", "missing: the original isolation system (a list of elements)");
    d.original = elementList(root.value("original"), "original");
    if (root.contains("added"))
        d.added = elementList(root.value("added"), "added");

    if (root.contains("added_recenter")) {
        const QJsonObject r = object(root.value("added_recenter"), "added_recenter");
        if (r.contains("mode")) {
            const QString m =
                choice(r.value("mode"), "added_recenter.mode", {"none", "continuous", "ratchet"});
            d.recenter.mode = m == "continuous" ? RecenterMode::Continuous
                              : m == "ratchet"  ? RecenterMode::Ratchet
                                                : RecenterMode::None;
        }
        if (r.contains("step"))
            d.recenter.step = number(r.value("step"), "added_recenter.step");
        keepUnknown(r, "added_recenter", {"mode", "step"});
    }

    if (root.contains("operating_point"))
        d.operatingPoint = number(root.value("operating_point"), "operating_point");
    if (root.contains("range")) {
        const QJsonArray r = array(root.value("range"), "range");
        if (r.size() != 2)
            fail("range", QStringLiteral("expected [min, max], got %1 values").arg(r.size()));
        d.range = {number(r[0], "range[0]"), number(r[1], "range[1]")};
    }

    if (root.contains("excitation")) {
        const QJsonObject x = object(root.value("excitation"), "excitation");
        if (x.contains("kind"))
            d.excitation.kind = choice(x.value("kind"), "excitation.kind", {"base", "force"}) ==
                                        "force"
                                    ? ExcitationKind::Force
                                    : ExcitationKind::Base;
        if (x.contains("force"))
            d.excitation.force = number(x.value("force"), "excitation.force");
        if (x.contains("amplitude"))
            d.excitation.amplitude = number(x.value("amplitude"), "excitation.amplitude");
        if (x.contains("f_min"))
            d.excitation.fMin = number(x.value("f_min"), "excitation.f_min");
        if (x.contains("f_max"))
            d.excitation.fMax = number(x.value("f_max"), "excitation.f_max");
        if (x.contains("points"))
            d.excitation.points = integer(x.value("points"), "excitation.points");
        if (x.contains("random"))
            d.excitation.random = randomExcitation(x.value("random"), "excitation.random");
        keepUnknown(x, "excitation", {"kind", "force", "amplitude", "f_min", "f_max", "points", "random"});
    }

    if (root.contains("view"))
        m_doc.view = object(root.value("view"), "view");

    keepUnknown(root, {},
                {"format", "version", "title", "description", "payload", "gravity", "damping",
                 "original", "added", "added_recenter", "operating_point", "range", "excitation",
                 "view"});

    // The final check: everything the model knows (bounds, geometry, balance, range).
    try {
        (void)Model::build(d);
    } catch (const DesignError& e) {
        fail(q(e.path()), q(e.message()));
    } catch (const std::exception& e) {
        fail({}, QString::fromUtf8(e.what()));
    }
}

QByteArray readExample(const QString& name) {
    static QMutex mutex;
    {
        QMutexLocker lock(&mutex);
        static bool initialized = false;
        if (!initialized) {
            initExampleResources();
            initialized = true;
        }
    }
    QFile f(":/examples/" + name + ".isolab");
    if (!f.open(QIODevice::ReadOnly))
        return {};
    return f.readAll();
}

/// SPEC §4 order; any other bundled example follows alphabetically.
const QStringList kSpecOrder = {"driver-seat",        "negative-stiffness-vertical",
                                "anti-vibration-table", "series-negative-stiffness",
                                "horizontal-pendulum", "horizontal-zero-length",
                                "lacoste",            "air-spring",
                                "euler-spring",       "carrella-qzs",
                                "machine-mount"};

} // namespace

namespace ProjectFile {

int currentVersion() { return Migrations::kCurrentVersion; }

std::vector<std::array<double, 2>> readPointsCsv(const QString& csvPath) {
    ProjectDocument doc;
    std::string file;
    return Reader(csvPath, {}, doc).points(QJsonValue(csvPath), QStringLiteral("points"), &file);
}
qint64 maxFileSize() { return kMaxFileSize; }

ProjectDocument fromJson(const QByteArray& json, const QString& sourceName,
                         const QString& baseDir) {
    if (json.size() > kMaxFileSize)
        throw ProjectFileError(sourceName, {},
                               QStringLiteral("the file is %1 MiB, larger than the 16 MiB limit "
                                              "of a project file")
                                   .arg(double(json.size()) / (1024.0 * 1024.0), 0, 'f', 1));
    QJsonParseError err;
    const QJsonDocument parsed = QJsonDocument::fromJson(json, &err);
    if (err.error != QJsonParseError::NoError) {
        const QByteArray head = json.left(err.offset);
        const int line = int(head.count('\n')) + 1;
        const int column = int(err.offset - (head.lastIndexOf('\n') + 1)) + 1;
        throw ProjectFileError(sourceName, pathAtOffset(json, err.offset),
                               QStringLiteral("invalid JSON at line %1, column %2: %3")
                                   .arg(line)
                                   .arg(column)
                                   .arg(err.errorString()));
    }
    if (!parsed.isObject())
        throw ProjectFileError(sourceName, {}, "not an Isolab project: expected a JSON object");
    ProjectDocument doc;
    doc.sourceName = sourceName;
    Reader(sourceName, baseDir, doc).read(parsed.object());
    return doc;
}

ProjectDocument read(const QString& pathOrExample) {
    if (pathOrExample.startsWith(kExamplePrefix)) {
        const QString name = pathOrExample.mid(kExamplePrefix.size());
        const QByteArray data = readExample(name);
        if (data.isEmpty())
            throw ProjectFileError(pathOrExample, {},
                                   "no bundled example \"" + name + "\" (known: " +
                                       exampleNames().join(", ") + ")");
        return fromJson(data, pathOrExample);
    }
    const QFileInfo info(pathOrExample);
    if (!info.exists())
        throw ProjectFileError(pathOrExample, {}, "no such file");
    if (info.isDir())
        throw ProjectFileError(pathOrExample, {}, "is a directory, not a project file");
    if (info.size() > kMaxFileSize)
        throw ProjectFileError(pathOrExample, {},
                               QStringLiteral("the file is %1 MiB, larger than the 16 MiB limit "
                                              "of a project file")
                                   .arg(double(info.size()) / (1024.0 * 1024.0), 0, 'f', 1));
    QFile f(pathOrExample);
    if (!f.open(QIODevice::ReadOnly))
        throw ProjectFileError(pathOrExample, {}, "cannot read: " + f.errorString());
    const QByteArray data = f.read(kMaxFileSize + 1);
    return fromJson(data, pathOrExample, info.absolutePath());
}

QByteArray toJson(const ProjectDocument& doc) {
    const Design& d = doc.design;
    QByteArray out;
    out += "{\n";
    auto member = [&](const std::string& key) { // std::string: a kept key may hold a NUL
        out += "  ";
        appendString(out, key);
        out += ": ";
    };
    auto next = [&] { out += ",\n"; };

    member("format");
    out += "\"isolab\"";
    next();
    // Version 1 unless a version-2 key is used: older programs keep reading such files.
    const bool forceKeys = d.excitation.kind != ExcitationKind::Base || d.excitation.force != 0;
    member("version");
    appendNumber(out, forceKeys || d.excitation.random ? 2 : 1);
    next();
    member("title");
    appendString(out, d.title);
    next();
    if (!d.description.empty()) {
        member("description");
        appendString(out, d.description);
        next();
    }
    member("payload");
    {
        ObjectWriter w(out);
        w.number("mass", d.payload.mass);
        w.string("coordinate", toString(d.payload.coordinate));
        w.string("orientation", toString(d.payload.orientation));
        if (d.payload.coordinate == Coordinate::Rotation || d.payload.arm != Payload{}.arm)
            w.number("arm", d.payload.arm);
        writeSectionExtras(w, d, "payload");
        w.close();
    }
    next();
    member("gravity");
    appendNumber(out, d.gravity);
    next();
    member("damping");
    {
        ObjectWriter w(out);
        w.number("viscous", d.viscousDamping);
        writeSectionExtras(w, d, "damping");
        w.close();
    }
    next();
    member("original");
    writeElementList(out, d.original);
    next();
    member("added");
    writeElementList(out, d.added);
    next();
    member("added_recenter");
    {
        ObjectWriter w(out);
        w.string("mode", toString(d.recenter.mode));
        if (d.recenter.mode == RecenterMode::Ratchet || d.recenter.step != Recenter{}.step)
            w.number("step", d.recenter.step);
        writeSectionExtras(w, d, "added_recenter");
        w.close();
    }
    next();
    member("operating_point");
    appendNumber(out, d.operatingPoint);
    next();
    member("range");
    out += '[';
    appendNumber(out, d.range[0]);
    out += ", ";
    appendNumber(out, d.range[1]);
    out += ']';
    next();
    member("excitation");
    {
        ObjectWriter w(out);
        if (forceKeys) {
            w.string("kind", d.excitation.kind == ExcitationKind::Force ? "force" : "base");
            w.number("force", d.excitation.force);
        }
        w.number("amplitude", d.excitation.amplitude);
        w.number("f_min", d.excitation.fMin);
        w.number("f_max", d.excitation.fMax);
        w.number("points", d.excitation.points);
        if (d.excitation.random)
            writeRandomExcitation(w, *d.excitation.random);
        writeSectionExtras(w, d, "excitation");
        w.close();
    }
    next();
    member("view");
    appendValue(out, doc.view);
    static const std::set<std::string> sections{"payload", "damping", "added_recenter",
                                                "excitation"};
    for (const auto& [k, v] : d.extra) {
        const auto dot = k.find('.');
        if (dot != std::string::npos && sections.count(k.substr(0, dot)))
            continue; // written inside its section
        next();
        member(k);
        out += QByteArray::fromStdString(v);
    }
    out += "\n}\n";
    return out;
}

void write(const QString& path, const ProjectDocument& doc) {
    const QByteArray data = toJson(doc);
    QSaveFile f(path);
    if (!f.open(QIODevice::WriteOnly))
        throw ProjectFileError(path, {}, "cannot save: " + f.errorString());
    // flush() before commit(): Qt 6.4's commit() returns true after a short write (disk full,
    // RLIMIT_FSIZE) that only the flush reports, and would rename a truncated file over the old.
    errno = 0;
    if (f.write(data) != data.size() || !f.flush()) {
        // After a short write Qt says "Unknown error"; errno still holds the cause (ENOSPC, EFBIG).
        const QString why = errno != 0 ? qt_error_string(errno) : f.errorString();
        f.cancelWriting();
        throw ProjectFileError(path, {}, "cannot save: " + why);
    }
    if (!f.commit())
        throw ProjectFileError(path, {}, "cannot save: " + f.errorString());
}

QStringList exampleNames() {
    readExample(defaultExample()); // registers the resources
    QStringList found = QDir(":/examples").entryList({"*.isolab"}, QDir::Files, QDir::Name);
    for (auto& n : found)
        n.chop(int(QStringLiteral(".isolab").size()));
    QStringList out;
    for (const auto& n : kSpecOrder)
        if (found.contains(n))
            out << n;
    for (const auto& n : found)
        if (!out.contains(n))
            out << n;
    return out;
}

QString exampleTitle(const QString& name) {
    const QByteArray data = readExample(name);
    if (data.isEmpty())
        return {};
    const QJsonDocument d = QJsonDocument::fromJson(data);
    return d.object().value("title").toString();
}

QString defaultExample() { return QStringLiteral("driver-seat"); }

} // namespace ProjectFile
} // namespace isolab
