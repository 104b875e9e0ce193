#pragma once
// A force table's points from a CSV file, read and checked exactly as a project file's
// `"points": "FILE.csv"` is (q, F in SI, one pair a line; a header line is skipped). The reader
// is the project file's own (ProjectFile.cpp), so both accept the same files.
#include <QString>

#include <array>
#include <vector>

namespace isolab::ProjectFile {

/// Throws ProjectFileError naming the file and line.
std::vector<std::array<double, 2>> readPointsCsv(const QString& csvPath);

} // namespace isolab::ProjectFile
