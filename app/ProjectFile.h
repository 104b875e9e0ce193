#pragma once
/// @file ProjectFile.h
/// The `.isolab` project file of SPEC §2: reading (with migration of older versions and one-line
/// validation messages naming the JSON path), byte-stable writing in a fixed key order, atomic
/// save, and the bundled examples (":/examples/NAME.isolab").

#include "model/Design.hpp"
#include "model/MultiAxis.hpp"

#include <QByteArray>
#include <QJsonObject>
#include <QString>
#include <QStringList>

#include <optional>
#include <stdexcept>

namespace isolab {

/// A design as held in a project file, plus what the core does not know about.
struct ProjectDocument {
    /// The design; in a multi-axis project the effective design of its first axis (z, x, y
    /// order), which `multiAxis` holds with the others.
    Design design;
    QJsonObject view;     ///< GUI view state ("view" key), kept verbatim
    QStringList warnings; ///< unknown keys kept, migrations applied, …
    QString sourceName;   ///< the path or "example:NAME" it was read from
    /// Set for a version-2 multi-axis file (`axes`, `stack`); empty for a one-axis file. When
    /// set, the writer writes it (and not `design`).
    std::optional<MultiAxisDesign> multiAxis = std::nullopt;
};

/// A file that cannot be read or written. what() is one line: "FILE: PATH: reason".
class ProjectFileError : public std::runtime_error {
public:
    ProjectFileError(const QString& file, const QString& path, const QString& reason);
    const QString& file() const { return m_file; }
    const QString& path() const { return m_path; }     ///< JSON path, may be empty
    const QString& reason() const { return m_reason; }
    QString message() const { return QString::fromUtf8(what()); }

private:
    QString m_file;
    QString m_path;
    QString m_reason;
};

namespace ProjectFile {

/// The newest format version this program reads and writes.
int currentVersion();
/// Largest project file accepted (bytes).
qint64 maxFileSize();

/// Reads "example:NAME" (a bundled example) or a path. Throws ProjectFileError.
ProjectDocument read(const QString& pathOrExample);
/// Parses, migrates and validates (Model::build is the last check). `baseDir` resolves
/// relative paths inside the file (force_table CSV). Throws ProjectFileError.
ProjectDocument fromJson(const QByteArray& json, const QString& sourceName,
                         const QString& baseDir = {});
/// UTF-8 JSON in the fixed key order of SPEC §2; the same document gives the same bytes.
QByteArray toJson(const ProjectDocument& doc);
/// Atomic save (QSaveFile: a temporary file renamed over the target). Throws ProjectFileError.
void write(const QString& path, const ProjectDocument& doc);

/// Bundled example names, in the order of SPEC §4.
QStringList exampleNames();
/// The example's "title" (empty when there is no such example).
QString exampleTitle(const QString& name);
/// The example the GUI opens with no file: "driver-seat".
QString defaultExample();

} // namespace ProjectFile
} // namespace isolab
