// The report's tolerance section: present only when a study was run, with its set-up, the
// stable fraction and the statistics of the study (recomputed here from its samples), and the
// two histograms with their captions. Read back from the PDF with pdftotext.
#include "ProjectFile.h"
#include "analysis/Tolerance.hpp"
#include "report/ReportWriter.h"

#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

using namespace isolab;

namespace {

QString pdfText(const QString& pdf) {
    QProcess p;
    p.start("pdftotext", {"-enc", "UTF-8", pdf, "-"});
    if (!p.waitForFinished(60000) || p.exitCode() != 0)
        return {};
    return QString::fromUtf8(p.readAllStandardOutput()).simplified();
}

} // namespace

class TestReportTolerance : public QObject {
    Q_OBJECT
    QTemporaryDir m_dir;

private slots:
    void initTestCase() {
        QVERIFY2(!QStandardPaths::findExecutable("pdftotext").isEmpty(),
                 "poppler-utils missing: run installer/setup.sh");
    }

    void sectionOnlyAfterAStudy() {
        const ProjectDocument doc = ProjectFile::read("example:driver-seat");
        ToleranceOptions t;
        t.vary = {{"added[0].stiffness", parseDistribution("normal:3%")},
                  {"original[0].stiffness", parseDistribution("uniform:+-2%")}};
        t.samples = 30;
        t.seed = 4;
        ToleranceStudy study;
        study.options = t;
        study.samples = runTolerance(doc.design, t).samples;
        study.summary = summarizeTolerance(study.samples);
        double mean = 0;
        int stable = 0;
        for (const auto& s : study.samples)
            if (s.stable) {
                mean += *s.fnHz;
                ++stable;
            }
        QVERIFY(stable > 1);
        mean /= stable;

        ReportOptions o;
        o.frfPoints = 12;
        o.timeDomain = false;
        const QString plain = m_dir.filePath("plain.pdf");
        QString error;
        QVERIFY2(writeReport(doc, plain, o, &error), qPrintable(error));
        QVERIFY(!pdfText(plain).contains("Tolerance study"));

        o.tolerance = study;
        const QString pdf = m_dir.filePath("tolerance.pdf");
        QVERIFY2(writeReport(doc, pdf, o, &error), qPrintable(error));
        const QString text = pdfText(pdf);
        QVERIFY2(text.contains("Tolerance study"), qPrintable(text.left(400)));
        QVERIFY(text.contains("30 samples, seed 4"));
        QVERIFY(text.contains("normal:3%") && text.contains("uniform:±2%"));
        QVERIFY(text.contains(QString("Stable fraction %1 (%2 of 30 samples")
                                  .arg(QString::number(stable / 30.0, 'f', 3))
                                  .arg(stable)));
        QVERIFY2(text.contains(QString::number(mean, 'g', 4)),
                 qPrintable(QString::number(mean, 'g', 4)));
        QVERIFY(text.contains(
            QString("Tolerance study: fn of the %1 stable samples of 30").arg(stable)));
        QVERIFY(text.contains("Tolerance study: peak transmissibility"));
    }
};

QTEST_MAIN(TestReportTolerance)
#include "test_report_tolerance.moc"
