#pragma once
// Pairs of numbers from a CSV file, read and checked exactly as a project file's
// `"points": "FILE.csv"` and `"random": {"csv": "FILE.csv"}` are (one pair a line, comma,
// semicolon, tab or space separated; a header line and # lines are skipped). The project file,
// the force-table dialog and the comfort dock share this reader, so all accept the same files.
#include <QString>

#include <array>
#include <vector>

namespace isolab::ProjectFile {

using Pairs = std::vector<std::array<double, 2>>;

/// The pairs of CSV file `name` (relative to `baseDir` unless absolute or `baseDir` is empty).
/// Throws ProjectFileError(source, path, "…line N…") naming the file and line; `columns` names
/// the two columns in the message ("q, F").
Pairs readPairsCsv(const QString& name, const QString& baseDir, const QString& source,
                   const QString& path, const QString& columns);
/// A force table's points: at least two, q increasing. Throws ProjectFileError(source, path…).
void checkForceTable(const Pairs& points, const QString& source, const QString& path);

/// A force table's points from a CSV file (q, F in SI). Throws ProjectFileError.
Pairs readPointsCsv(const QString& csvPath);
/// A base-acceleration spectrum from a CSV file (f_hz, S). Throws ProjectFileError.
Pairs readSpectrumCsv(const QString& csvPath);

} // namespace isolab::ProjectFile
