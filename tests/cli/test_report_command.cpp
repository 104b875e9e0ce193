// isolab report FILE -o REPORT.pdf through runReportCommand (the command-table entry), in a
// QApplication as main.cpp provides it for `report`.
#include "cli/CliSupport.h"
#include "cli/ReportCommand.h"

#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

using namespace isolab::cli;

class TestReportCommand : public QObject {
    Q_OBJECT
private:
    QTemporaryDir m_dir;

    int run(const QStringList& args, QString* out = nullptr, QString* err = nullptr) {
        QString o, e;
        QTextStream os(&o), es(&e);
        Io io{os, es};
        int code = 0;
        try {
            code = runReportCommand(args, io);
        } catch (const CliError& x) {
            es << x.what();
            code = x.code();
        } catch (const HelpRequested& h) {
            os << h.text;
            code = Ok;
        }
        os.flush();
        es.flush();
        if (out)
            *out = o;
        if (err)
            *err = e;
        return code;
    }

private slots:
    void writesThePdf() {
        const QString pdf = m_dir.filePath("seat.pdf");
        QString out, err;
        QCOMPARE(run({"example:driver-seat", "-o", pdf, "--points", "20", "--quiet"}, &out, &err),
                 int(Ok));
        QVERIFY2(out.startsWith("wrote " + pdf), qPrintable(out + err));
        QVERIFY(out.contains(" pages)"));
        QFile f(pdf);
        QVERIFY(f.open(QIODevice::ReadOnly));
        QCOMPARE(f.read(5), QByteArray("%PDF-"));
    }

    void needsTheOutput() {
        QString err;
        QCOMPARE(run({"example:driver-seat"}, nullptr, &err), int(BadInput));
        QVERIFY(err.contains("-o"));
    }

    void badInput() {
        QCOMPARE(run({"example:no-such-example", "-o", m_dir.filePath("x.pdf")}), int(BadInput));
        QCOMPARE(run({"example:driver-seat", "-o", m_dir.filePath("x.pdf"), "--points", "1"}),
                 int(BadInput));
        QCOMPARE(run({"example:driver-seat", "-o", m_dir.filePath("x.pdf"), "--bogus"}),
                 int(BadInput));
    }

    void unwritableOutput() {
        QString err;
        QCOMPARE(run({"example:driver-seat", "-o", "/nonexistent-dir/r.pdf", "--points", "10",
                      "--no-time"},
                     nullptr, &err),
                 int(AnalysisFailed));
        QVERIFY(err.contains("/nonexistent-dir/r.pdf"));
    }

    void help() {
        QString out;
        QCOMPARE(run({"--help"}, &out), int(Ok));
        QVERIFY(out.contains("--points"));
    }

    void mainNeedsAGuiApplicationForReportOnly() {
        QVERIFY(needsGuiApplication({"isolab", "report", "x", "-o", "y.pdf"}));
        QVERIFY(!needsGuiApplication({"isolab", "analyze", "x"}));
    }
};

QTEST_MAIN(TestReportCommand)
#include "test_report_command.moc"
