#include "PointsCsv.h"

#include "JsonWriter.h"
#include "ProjectFile.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QStringList>

#include <cmath>

namespace isolab::ProjectFile {

Pairs readPairsCsv(const QString& name, const QString& baseDir, const QString& source,
                   const QString& path, const QString& columns) {
    auto fail = [&](const QString& reason) { throw ProjectFileError(source, path, reason); };
    const QString full = QFileInfo(name).isAbsolute() || baseDir.isEmpty()
                             ? name
                             : QDir(baseDir).filePath(name);
    QFile f(full);
    // A device or pipe (/dev/stdin, a FIFO) could block the reader forever.
    if (QFileInfo::exists(full) && !QFileInfo(full).isFile())
        fail("the CSV file \"" + name + "\" is not a regular file");
    if (QFileInfo(full).size() > maxFileSize())
        fail("the CSV file \"" + name + "\" is larger than 16 MiB");
    if (!f.open(QIODevice::ReadOnly | QIODevice::Text))
        fail("cannot read the CSV file \"" + name + "\" (" + f.errorString() + ")");
    Pairs pts;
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
            fail(QStringLiteral("\"%1\" line %2: expected two numbers %3, got \"%4\"")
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

void checkForceTable(const Pairs& pts, const QString& source, const QString& path) {
    if (pts.size() < 2)
        throw ProjectFileError(
            source, path, QStringLiteral("a force table needs at least 2 points, got %1").arg(pts.size()));
    for (std::size_t i = 1; i < pts.size(); ++i)
        if (!(pts[i][0] > pts[i - 1][0]))
            throw ProjectFileError(source, QStringLiteral("%1[%2][0]").arg(path).arg(i),
                                   "q must increase from one point to the next, got " +
                                       json::numberText(pts[i][0]) + " after " +
                                       json::numberText(pts[i - 1][0]));
}

Pairs readPointsCsv(const QString& csvPath) {
    const QString path = QStringLiteral("points");
    Pairs pts = readPairsCsv(csvPath, {}, csvPath, path, QStringLiteral("q, F"));
    checkForceTable(pts, csvPath, path);
    return pts;
}

Pairs readSpectrumCsv(const QString& csvPath) {
    return readPairsCsv(csvPath, {}, csvPath, QStringLiteral("psd"), QStringLiteral("f_hz, S"));
}

} // namespace isolab::ProjectFile
