// The report of a multi-axis project (SPEC §6): the 3-D summary table on the first page, then a
// part per axis with its own design and results tables and figures; checked with poppler-utils.
#include "ProjectFile.h"
#include "analysis/AxisSummary.hpp"
#include "report/ReportWriter.h"

#include <QProcess>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

using namespace isolab;

namespace {

/// The text of `pages` (e.g. "1") of a PDF, or a null string without pdftotext.
QString pdfText(const QString& pdf, int first = 0, int last = 0) {
    if (QStandardPaths::findExecutable("pdftotext").isEmpty())
        return {};
    QStringList args = {"-layout"};
    if (first > 0)
        args << "-f" << QString::number(first) << "-l" << QString::number(last);
    QProcess p;
    p.start("pdftotext", args << pdf << "-");
    p.waitForFinished(60000);
    return QString::fromUtf8(p.readAllStandardOutput());
}

} // namespace

class TestReportAxes : public QObject {
    Q_OBJECT
private slots:
    void everyAxisAfterTheSummary() {
        if (QStandardPaths::findExecutable("pdftotext").isEmpty())
            QFAIL("pdftotext (poppler-utils, installed by installer/setup.sh) is needed");
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const QString pdf = dir.filePath("t.pdf");
        const ProjectDocument doc = ProjectFile::read("example:3d-table");
        ReportOptions o;
        o.frfPoints = 30;
        o.timeDomain = false;
        QString error;
        int pages = 0;
        QVERIFY2(writeReport(doc, pdf, o, &error, {}, &pages), qPrintable(error));
        QVERIFY2(pages >= 4, qPrintable(QString::number(pages))); // summary + one part per axis

        // Page 1: the summary, with each axis's fn as the summary computes it.
        const QString first = pdfText(pdf, 1, 1);
        QVERIFY2(first.contains("3-D summary"), qPrintable(first));
        for (const AxisSummary& s : summarizeProject(*doc.multiAxis)) {
            const QString axis = QString::fromUtf8(toString(s.axis).data());
            const QString fn = QString::number(*s.fnHz, 'f', 3) + " Hz";
            const QRegularExpression row("\\n\\s*" + axis + "\\s+(vertical|horizontal)\\s+" +
                                         QString::number(s.supportedMassKg) + " kg\\s+" +
                                         QRegularExpression::escape(fn));
            QVERIFY2(row.match(first).hasMatch(), qPrintable(axis + " row missing:\n" + first));
        }
        QVERIFY(!first.contains("Axis z\n"));

        // Then the axes in z, x, y order, each with its tables and figures.
        const QString all = pdfText(pdf);
        const qsizetype z = all.indexOf("Axis z"), x = all.indexOf("Axis x"),
                        y = all.indexOf("Axis y");
        QVERIFY2(z > 0 && z < x && x < y, qPrintable(all.left(2000)));
        QCOMPARE(all.count(QRegularExpression("\\d+\\s+Design\\n")), 3);
        QCOMPARE(all.count(QRegularExpression("\\d+\\s+Results\\n")), 3);
        for (const char* axis : {"z", "x", "y"})
            QVERIFY2(all.contains(QStringLiteral("Axis %1: Potential energy").arg(axis)), axis);
        QVERIFY(all.contains("carries 57 kg")); // x, at the bottom of the stack
    }

    void oneAxisReportIsUnchanged() {
        QTemporaryDir dir;
        const ProjectDocument doc = ProjectFile::read("example:horizontal-pendulum");
        ReportOptions o;
        o.frfPoints = 30;
        o.timeDomain = false;
        QVERIFY(writeReport(doc, dir.filePath("one.pdf"), o));
        const QString text = pdfText(dir.filePath("one.pdf"));
        QVERIFY(!text.isEmpty());
        QVERIFY(!text.contains("3-D summary") && !text.contains("Axis x:"));
        QVERIFY(text.contains("Figure 1. Potential energy"));
    }
};

QTEST_MAIN(TestReportAxes)
#include "test_report_axes.moc"
