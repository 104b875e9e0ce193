#pragma once
// Reading a project file (SPEC §2) into a ProjectDocument: typed access with one-line messages
// naming the JSON path, the elements (ProjectReaderElements.cpp) and the design-level fields from
// their table (ProjectReader.cpp). Internal to ProjectFile: callers use ProjectFile::read.
#include "JsonWriter.h"
#include "PointsCsv.h"
#include "ProjectFile.h"
#include "model/DesignFields.hpp"

#include <QJsonArray>
#include <QJsonObject>
#include <QJsonValue>
#include <QStringList>

#include <array>
#include <cmath>
#include <map>
#include <string>
#include <vector>

namespace isolab {

class ProjectReader {
public:
    ProjectReader(QString source, QString baseDir, ProjectDocument& doc)
        : m_source(std::move(source)), m_baseDir(std::move(baseDir)), m_doc(doc) {}

    [[noreturn]] void fail(const QString& path, const QString& reason) const {
        throw ProjectFileError(m_source, path, reason);
    }

    /// Reads the whole file into the document (the last check is Model::build).
    void read(QJsonObject root);
    /// "a list", "\"abc\"", "5": a JSON value in a message.
    static QString describe(const QJsonValue& v);
    /// A force table's points: inline pairs, or a string naming a CSV file.
    std::vector<std::array<double, 2>> points(const QJsonValue& v, const QString& path,
                                              std::string* file);

private:
    static QString q(const std::string& v) { return QString::fromStdString(v); }
    static std::string s(const QString& v) { return v.toStdString(); }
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
    /// Fails with "expected WHAT, got …" unless `ok`; the typed reads below are
    /// `expect(type matches), value`.
    void expect(bool ok, const QJsonValue& v, const QString& path, const char* what) const {
        if (!ok)
            fail(path, QStringLiteral("expected %1, got ").arg(QLatin1String(what)) + describe(v));
    }
    QString string(const QJsonValue& v, const QString& p) const {
        return expect(v.isString(), v, p, "a text string"), v.toString();
    }
    bool boolean(const QJsonValue& v, const QString& p) const {
        return expect(v.isBool(), v, p, "true or false"), v.toBool();
    }
    QJsonObject object(const QJsonValue& v, const QString& p) const {
        return expect(v.isObject(), v, p, "an object {...}"), v.toObject();
    }
    QJsonArray array(const QJsonValue& v, const QString& p) const {
        return expect(v.isArray(), v, p, "a list [...]"), v.toArray();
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

    /// Every key of `o` not in `known` is kept in `extra` (by its path from the top level when
    /// `byPath`, else by key) with a warning.
    void keepUnknown(const QJsonObject& o, const QString& section, const QStringList& known,
                     std::map<std::string, std::string>& extra, bool byPath = true) {
        for (auto it = o.begin(); it != o.end(); ++it) {
            if (known.contains(it.key()))
                continue;
            const QString path = join(section, it.key());
            extra[s(byPath ? path : it.key())] = json::rawText(it.value());
            unknown(path);
        }
    }

    ElementData element(const QJsonValue& v, const QString& path);
    std::vector<ElementData> elementList(const QJsonValue& v, const QString& path);
    std::vector<std::array<double, 2>> csv(const QString& name, const QString& path,
                                           const QString& columns = "q, F") const {
        return ProjectFile::readPairsCsv(name, m_baseDir, m_source, path, columns);
    }
    RandomExcitation randomExcitation(const QJsonValue& v, const QString& path);
    /// The design-level fields of object `section` ("" top level), from the table.
    void readFields(const QJsonObject& o, const std::string& section);
    void readField(const DesignField& f, const QJsonValue& v);
    void readTopLevel(const QJsonObject& root, const std::string& key);

    QString m_source;
    QString m_baseDir;
    ProjectDocument& m_doc;
};

} // namespace isolab
