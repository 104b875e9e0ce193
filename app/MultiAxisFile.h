#pragma once
// The multi-axis form of a version-2 project file (SPEC §2: `payload`, `stack`, `axes`):
// reading into a MultiAxisDesign (each axis read as a one-axis design by ProjectReader, its
// messages prefixed with `axes.AXIS.`), and writing it back in a fixed layout. Internal to
// ProjectFile: callers use ProjectFile::read / toJson.
#include "ProjectFile.h"

#include <QJsonObject>

#include <string>
#include <utility>
#include <vector>

namespace isolab {

/// Keys that belong to the project, not to an axis: "title", "description", "gravity",
/// "payload.mass".
bool isSharedAxisKey(const std::string& path);

/// Whether the project is saved in the one-axis (version 1) form: one axis, no stage mass, no
/// `same_as`, nothing kept at the project level.
bool writesAsOneAxis(const MultiAxisDesign& p);

/// Reads the multi-axis form of `root` (already migrated to the current version) into `doc`.
/// Throws ProjectFileError naming the JSON path.
void readMultiAxis(const QJsonObject& root, const QString& source, const QString& baseDir,
                   ProjectDocument& doc);

/// The multi-axis form of `doc.multiAxis` (with `doc.view`), byte-stable.
QByteArray multiAxisJson(const ProjectDocument& doc);

namespace ProjectFile {
/// A one-axis document in the project file layout (ProjectWriter.cpp). `axisObject`: the
/// members of one axis of a multi-axis file (no format, version, view or shared key);
/// `leading`: raw members written first.
QByteArray designJson(const ProjectDocument& doc, bool axisObject,
                      const std::vector<std::pair<std::string, QByteArray>>& leading);
} // namespace ProjectFile

} // namespace isolab
