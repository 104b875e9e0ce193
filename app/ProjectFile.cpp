// The project file's public face (ProjectFile.h) is implemented in one file per task:
// ProjectReader.cpp (parse, migrate, validate), ProjectWriter.cpp (byte-stable JSON, atomic
// save), PointsCsv.cpp (CSV pairs), Examples.cpp (the bundled examples), JsonWriter.cpp and
// JsonErrorPath.cpp (JSON layout and parse-error location). This file: the error type and limits.
#include "ProjectFile.h"

#include "Migrations.h"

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

namespace ProjectFile {

int currentVersion() { return Migrations::kCurrentVersion; }

qint64 maxFileSize() { return 16 * 1024 * 1024; }

} // namespace ProjectFile
} // namespace isolab
