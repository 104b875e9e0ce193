#include "ProjectReader.h"

#include "Examples.h"
#include "JsonErrorPath.h"
#include "Migrations.h"
#include "MultiAxisFile.h"
#include "model/DesignFields.hpp"
#include "model/Model.hpp"

#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonParseError>

#include <optional>
#include <vector>

namespace isolab {
namespace {

const QString kExamplePrefix = QStringLiteral("example:");
const qint64 kMaxFileSize = ProjectFile::maxFileSize();

[[noreturn]] void tooLarge(const QString& source, qint64 size) {
    throw ProjectFileError(source, {},
                           QStringLiteral("the file is %1 MiB, larger than the 16 MiB limit of a "
                                          "project file")
                               .arg(double(size) / (1024.0 * 1024.0), 0, 'f', 1));
}

} // namespace

QString ProjectReader::describe(const QJsonValue& v) {
    switch (v.type()) {
    case QJsonValue::Null: return "null";
    case QJsonValue::Bool: return v.toBool() ? "true" : "false";
    case QJsonValue::Double: {
        return json::numberText(v.toDouble());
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

void ProjectReader::readField(const DesignField& f, const QJsonValue& v) {
    Design& d = m_doc.design;
    const QString path = q(f.path);
    switch (f.kind) {
    case FieldKind::Number:
        f.set(d, number(v, path));
        break;
    case FieldKind::Integer: {
        const double x = number(v, path);
        if (x != std::floor(x) || std::abs(x) > 9007199254740992.0)
            fail(path, "expected a whole number, got " + describe(v));
        if (const std::string b = boundProblem(f, x); !b.empty())
            fail(path, q(b));
        f.set(d, x);
        break;
    }
    case FieldKind::Choice: {
        QStringList values;
        for (const char* c : f.choices)
            values << c;
        f.set(d, *choiceIndex(f, s(choice(v, path, values))));
        break;
    }
    case FieldKind::Text:
        *f.text(d) = s(string(v, path));
        break;
    }
}

void ProjectReader::readFields(const QJsonObject& o, const std::string& section) {
    Design& d = m_doc.design;
    QStringList known;
    for (const DesignField& f : designFields()) {
        if (f.section() != section)
            continue;
        const QString key = q(f.key());
        known << key;
        if (o.contains(key))
            readField(f, o.value(key));
        else if (const char* why = f.required ? f.required(d) : nullptr)
            fail(q(f.path), why);
    }
    if (section.empty() || section == kRandomSection)
        return; // the caller keeps the unknown keys of these
    for (const DesignField& f : designFields()) { // subsections (excitation.random)
        const std::string sub = f.section();
        if (sub.size() <= section.size() || sub.compare(0, section.size() + 1, section + ".") != 0)
            continue;
        const QString key = q(sub.substr(section.size() + 1));
        if (known.contains(key))
            continue;
        known << key;
        if (o.contains(key) && sub == kRandomSection)
            d.excitation.random = randomExcitation(o.value(key), q(sub));
    }
    keepUnknown(o, q(section), known, d.extra);
}

void ProjectReader::readTopLevel(const QJsonObject& root, const std::string& key) {
    std::vector<const DesignField*> fields;
    for (const DesignField& f : designFields())
        if (topKey(f.path) == key)
            fields.push_back(&f);
    const QString k = q(key);
    if (fields.empty())
        return;
    if (fields.size() == 1 && fields[0]->path == key) { // a plain value (gravity)
        if (root.contains(k))
            readField(*fields[0], root.value(k));
    } else if (fields[0]->index() >= 0) { // a list (range)
        if (!root.contains(k))
            return;
        const QJsonArray a = array(root.value(k), k);
        if (a.size() != qsizetype(fields.size()))
            fail(k, QStringLiteral("expected [min, max], got %1 values").arg(a.size()));
        for (const DesignField* f : fields)
            readField(*f, a[f->index()]);
    } else if (root.contains(k)) { // an object (payload)
        readFields(object(root.value(k), k), key);
    } else {
        for (const DesignField* f : fields)
            if (f->required && f->required(m_doc.design))
                fail(k, "missing: the " + k + " {\"" + q(f->key()) + "\": …}");
    }
}

/// `excitation.random` (SPEC §1.5): PSD points or a CSV file, duration, seed.
RandomExcitation ProjectReader::randomExcitation(const QJsonValue& v, const QString& path) {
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
    // Duration and seed are fields of the table; the Design holds the section meanwhile.
    std::optional<RandomExcitation>& slot = m_doc.design.excitation.random;
    slot = r;
    readFields(o, kRandomSection);
    r = *slot;
    QStringList known{"psd", "csv"};
    for (const DesignField& f : designFields())
        if (f.section() == kRandomSection)
            known << q(f.key());
    keepUnknown(o, path, known, r.extra, false);
    try {
        validateRandomExcitation(r, s(path));
    } catch (const DesignError& e) {
        fail(q(e.path()), q(e.message()));
    }
    return r;
}

void ProjectReader::read(QJsonObject root) {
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
    if (root.contains("axes") || root.contains("stack")) { // the multi-axis form (SPEC §2)
        if (!root.contains("axes"))
            fail("axes", "missing: a stack needs the axes it lists ({\"z\": {…}, \"x\": {…}})");
        if (version < 2)
            fail("version", QStringLiteral("a multi-axis project (axes) is a version-2 file, "
                                           "got version %1")
                                .arg(version));
        readMultiAxis(root, m_source, m_baseDir, m_doc);
        return;
    }

    for (const char* key : fileTopLevelKeys()) {
        const std::string k = key;
        if (k == "original") {
            if (!root.contains("original"))
                fail("original", "missing: the original isolation system (a list of elements)");
            d.original = elementList(root.value("original"), "original");
        } else if (k == "added") {
            if (root.contains("added"))
                d.added = elementList(root.value("added"), "added");
        } else if (holdsDesignFields(k)) {
            readTopLevel(root, k);
        }
    }

    if (root.contains("view"))
        m_doc.view = object(root.value("view"), "view");

    QStringList known;
    for (const char* key : fileTopLevelKeys())
        known << key;
    keepUnknown(root, {}, known, d.extra);

    // The final check: everything the model knows (bounds, geometry, balance, range).
    try {
        (void)Model::build(d);
    } catch (const DesignError& e) {
        fail(q(e.path()), q(e.message()));
    } catch (const std::exception& e) {
        fail({}, QString::fromUtf8(e.what()));
    }
}

namespace ProjectFile {

ProjectDocument fromJson(const QByteArray& json, const QString& sourceName,
                         const QString& baseDir) {
    if (json.size() > kMaxFileSize)
        tooLarge(sourceName, json.size());
    QJsonParseError err;
    const QJsonDocument parsed = QJsonDocument::fromJson(json, &err);
    if (err.error != QJsonParseError::NoError) {
        const QByteArray head = json.left(err.offset);
        const int line = int(head.count('\n')) + 1;
        const int column = int(err.offset - (head.lastIndexOf('\n') + 1)) + 1;
        throw ProjectFileError(sourceName, json::pathAtOffset(json, err.offset),
                               QStringLiteral("invalid JSON at line %1, column %2: %3")
                                   .arg(line)
                                   .arg(column)
                                   .arg(err.errorString()));
    }
    if (!parsed.isObject())
        throw ProjectFileError(sourceName, {}, "not an Isolab project: expected a JSON object");
    ProjectDocument doc;
    doc.sourceName = sourceName;
    ProjectReader(sourceName, baseDir, doc).read(parsed.object());
    return doc;
}

ProjectDocument read(const QString& pathOrExample) {
    if (pathOrExample.startsWith(kExamplePrefix)) {
        const QString name = pathOrExample.mid(kExamplePrefix.size());
        const QByteArray data = Examples::data(name);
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
        tooLarge(pathOrExample, info.size());
    QFile f(pathOrExample);
    if (!f.open(QIODevice::ReadOnly))
        throw ProjectFileError(pathOrExample, {}, "cannot read: " + f.errorString());
    const QByteArray data = f.read(kMaxFileSize + 1);
    return fromJson(data, pathOrExample, info.absolutePath());
}

} // namespace ProjectFile
} // namespace isolab