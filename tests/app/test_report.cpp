// The design report (SPEC §6): a vector PDF with real text, written through the writer API for
// a bundled example and a QZS design of the test's own; checked with poppler-utils.
#include "ProjectFile.h"
#include "analysis/Statics.hpp"
#include "model/Catalogue.hpp"
#include "model/Model.hpp"
#include "report/ReportWriter.h"

#include <QFile>
#include <QProcess>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

#include <chrono>

using namespace isolab;

namespace {

/// Output of a poppler tool, or a null string when it is not installed.
QString tool(const QString& program, const QStringList& args) {
    if (QStandardPaths::findExecutable(program).isEmpty())
        return {};
    QProcess p;
    p.start(program, args);
    if (!p.waitForFinished(60000) || p.exitCode() != 0)
        return QStringLiteral("<%1 failed: %2>").arg(program, QString::fromLocal8Bit(p.readAllStandardError()));
    return QString::fromUtf8(p.readAllStandardOutput());
}

int pdfPages(const QString& pdf) {
    const QString info = tool("pdfinfo", {pdf});
    const auto m = QRegularExpression(R"(Pages:\s+(\d+))").match(info);
    return m.hasMatch() ? m.captured(1).toInt() : -1;
}

/// For each page, how far down its text reaches (0 top … 1 bottom), the running foot left out.
QList<double> pageFill(const QString& pdf) {
    const QString xml = tool("pdftotext", {"-bbox", pdf, "-"});
    QList<double> out;
    static const QRegularExpression page(R"re(<page width="[\d.]+" height="([\d.]+)">)re");
    static const QRegularExpression word(
        R"re(<word xMin="[\d.]+" yMin="[\d.]+" xMax="[\d.]+" yMax="([\d.]+)">)re");
    auto pages = page.globalMatch(xml);
    QList<qsizetype> starts;
    QList<double> heights;
    while (pages.hasNext()) {
        const auto m = pages.next();
        starts << m.capturedStart();
        heights << m.captured(1).toDouble();
    }
    for (int i = 0; i < starts.size(); ++i) {
        const qsizetype end = i + 1 < starts.size() ? starts[i + 1] : xml.size();
        double lowest = 0;
        auto words = word.globalMatch(xml.mid(starts[i], end - starts[i]));
        while (words.hasNext()) {
            const double y = words.next().captured(1).toDouble() / heights[i];
            if (y < 0.93) // the foot (file, date, page number) sits below the content area
                lowest = std::max(lowest, y);
        }
        out << lowest;
    }
    return out;
}

/// A Carrella three-spring quasi-zero-stiffness mount: 10 kg on 10 N/mm, two oblique springs
/// taking 90 % of it away at the operating point (hardening: the sweeps jump).
Design carrellaDesign() {
    Design d;
    d.title = "Carrella QZS test mount";
    d.description = "Three-spring quasi-zero-stiffness mount of the report test.";
    d.payload.mass = 10;
    d.viscousDamping = 12;
    ElementData spring = defaultElement("linear_spring");
    spring.name = "vertical spring";
    spring.numbers["stiffness"] = 10000;
    spring.balance.insert("preload");
    d.original.push_back(spring);
    ElementData ob = defaultElement("oblique_springs");
    ob.name = "horizontal springs";
    ob.numbers["count"] = 2;
    ob.numbers["stiffness"] = 5000;
    ob.numbers["free_length"] = 0.1;
    ob.numbers["span"] = 0.1 / 1.9;
    d.added.push_back(ob);
    d.range = {-0.04, 0.04};
    d.excitation = {0.001, 0.3, 10.0, 200};
    return d;
}

} // namespace

class TestReport : public QObject {
    Q_OBJECT
private:
    QTemporaryDir m_dir;

    /// Writes the report of `design` and checks what every report must satisfy.
    void check(const Design& design, const QString& source, const QString& pdfName,
               int expectedPages) {
        if (QStandardPaths::findExecutable("pdftotext").isEmpty())
            QSKIP("poppler-utils (pdfinfo, pdftotext, pdfimages) not installed");
        const QString pdf = m_dir.filePath(pdfName);
        ReportOptions o;
        o.frfPoints = 40;
        o.fileName = source;
        o.date = QDateTime(QDate(2024, 5, 17), QTime(9, 30));
        QString error;
        int pages = 0;
        const auto t0 = std::chrono::steady_clock::now();
        QVERIFY2(writeReport(design, pdf, o, &error, {}, &pages), qPrintable(error));
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        qInfo("%s: %d pages in %.1f s", qPrintable(pdfName), pages, seconds);

        QFile f(pdf);
        QVERIFY(f.open(QIODevice::ReadOnly));
        QCOMPARE(f.read(5), QByteArray("%PDF-"));
        QCOMPARE(pdfPages(pdf), pages);
        QCOMPARE(pages, expectedPages);

        // Real text: the title, the labels and the numbers the core computes, printed the way
        // `isolab analyze` prints fn (three decimals).
        const QString text = tool("pdftotext", {"-enc", "UTF-8", pdf, "-"});
        QVERIFY2(text.contains(QString::fromStdString(design.title)), qPrintable(text.left(400)));
        QVERIFY(text.contains("Natural frequency"));
        QVERIFY(text.contains("Isolab " ISOLAB_VERSION));
        QVERIFY(text.contains(source));
        QVERIFY(text.contains("2024-05-17"));
        const Model model = Model::build(design);
        const StaticResult st = analyzeStatics(model);
        QVERIFY(st.operatingPoint);
        const QString fn = QString::number(st.operatingPoint->fnHz, 'f', 3) + " Hz";
        QVERIFY2(text.contains(fn), qPrintable(fn));
        const auto alone = originalAlone(design);
        QVERIFY(alone);
        QVERIFY(text.contains(QString::number(alone->fnHz, 'f', 3) + " Hz"));
        for (const char* s : {"Design", "Results", "Figures", "Stiffness", "balance →",
                              "Escape amplitude", "Jump down, up (time domain)",
                              "Jump down, up (harmonic balance)", "Figure 1.", "Figure 5."})
            QVERIFY2(text.simplified().contains(QString::fromUtf8(s)), s); // a cell may wrap
        QVERIFY2(!text.contains("nan", Qt::CaseInsensitive), "a NaN is printed");
        QVERIFY(!text.contains("inf ", Qt::CaseInsensitive));
        QVERIFY(text.contains(QStringLiteral("Page %1 of %1").arg(pages)));

        // No page but the last is left mostly empty (a page holding one short table alone).
        const QList<double> fill = pageFill(pdf);
        QCOMPARE(fill.size(), pages);
        for (int i = 0; i + 1 < pages; ++i)
            QVERIFY2(fill[i] > 0.6, qPrintable(QString("page %1 ends at %2 of its height")
                                                   .arg(i + 1)
                                                   .arg(fill[i], 0, 'f', 2)));

        // Vector plots: not one raster image anywhere in the file.
        const QString images = tool("pdfimages", {"-list", pdf});
        const QStringList lines = images.split('\n', Qt::SkipEmptyParts);
        QVERIFY2(lines.size() == 2, qPrintable(images)); // the header and its rule only
    }

private slots:
    void initTestCase() {
        QVERIFY(m_dir.isValid());
        // ISOLAB_KEEP_REPORTS=1 keeps the PDFs to look at.
        if (qEnvironmentVariableIsSet("ISOLAB_KEEP_REPORTS")) {
            m_dir.setAutoRemove(false);
            qInfo("reports in %s", qPrintable(m_dir.path()));
        }
    }

    void driverSeat() {
        const ProjectDocument doc = ProjectFile::read("example:driver-seat");
        check(doc.design, doc.sourceName, "driver-seat.pdf", 5); // + comfort section, 2 figures (figures follow tables)
    }

    void carrellaQzsExample() {
        const ProjectDocument doc = ProjectFile::read("example:carrella-qzs");
        check(doc.design, doc.sourceName, "carrella-qzs.pdf", 4); // 5 before: page 2 held one table
    }

    void ownQzsDesign() { check(carrellaDesign(), "qzs-mount.isolab", "qzs-mount.pdf", 4); }

    void projectDocumentNamesTheFile() {
        const ProjectDocument doc = ProjectFile::read("example:driver-seat");
        ReportOptions o;
        o.frfPoints = 12;
        o.timeDomain = false;
        const QString pdf = m_dir.filePath("doc.pdf");
        QString error;
        QVERIFY2(writeReport(doc, pdf, o, &error), qPrintable(error));
        if (QStandardPaths::findExecutable("pdftotext").isEmpty())
            QSKIP("poppler-utils not installed");
        const QString text = tool("pdftotext", {"-enc", "UTF-8", pdf, "-"});
        QVERIFY(text.contains("example:driver-seat"));
        QVERIFY(!text.simplified().contains("up (time domain)")); // no time domain asked for
        QVERIFY(text.simplified().contains("Jump down, up (harmonic balance)"));
    }

    void invalidDesignStillReports() {
        Design d = carrellaDesign();
        d.payload.mass = -1;
        ReportOptions o;
        o.frfPoints = 10;
        const QString pdf = m_dir.filePath("invalid.pdf");
        QString error;
        int pages = 0;
        QVERIFY2(writeReport(d, pdf, o, &error, {}, &pages), qPrintable(error));
        QVERIFY2(pages <= 2, qPrintable(QString::number(pages))); // design, dashes, the reason
        if (QStandardPaths::findExecutable("pdftotext").isEmpty())
            QSKIP("poppler-utils not installed");
        const QString text = tool("pdftotext", {"-enc", "UTF-8", pdf, "-"});
        QVERIFY(text.contains("The design is invalid"));
        QVERIFY(text.contains("payload.mass"));
    }

    void unwritablePathFails() {
        QString error;
        ReportOptions o;
        o.frfPoints = 10;
        o.timeDomain = false;
        QVERIFY(!writeReport(carrellaDesign(), "/nonexistent-dir/x.pdf", o, &error));
        QVERIFY(!error.isEmpty());
    }

    void cancelStops() {
        std::atomic<bool> cancel{true};
        Progress p;
        p.cancel = &cancel;
        ReportOptions o;
        o.frfPoints = 40;
        QString error;
        QVERIFY(!writeReport(carrellaDesign(), m_dir.filePath("cancel.pdf"), o, &error, p));
        QCOMPARE(error, QStringLiteral("cancelled"));
    }
};

QTEST_MAIN(TestReport)
#include "test_report.moc"
