#pragma once
/// @file Migrations.h
/// Step-by-step migration of older project files: one function per version step, applied to the
/// raw JSON before it is read. Adding version N+1 = one new step function in the table.

#include <QJsonObject>
#include <QStringList>

namespace isolab::Migrations {

/// The newest version this program reads and writes (it writes version 1 when a design has no
/// version-2 key, see ProjectFile::toJson).
inline constexpr int kCurrentVersion = 2;
/// The oldest version a migration exists from.
inline constexpr int kOldestVersion = 0;

/// Brings `root` from `fromVersion` to kCurrentVersion, one step at a time, appending one note
/// per step to `notes`. Sets root["version"]. Requires kOldestVersion <= fromVersion.
void migrate(QJsonObject& root, int fromVersion, QStringList& notes);

} // namespace isolab::Migrations
