// Runs the built executable as a user would.
#include <QProcess>
#include <QtTest>

class TestCliBasic : public QObject {
    Q_OBJECT
    static QProcess* run(const QStringList& args) {
        auto* p = new QProcess;
        p->setProgram(ISOLAB_EXE);
        p->setArguments(args);
        p->start();
        p->waitForFinished(60000);
        return p;
    }
    /// As on a server or in CI: no display at all, no platform chosen.
    static QProcessEnvironment noDisplay() {
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        for (const char* v : {"DISPLAY", "WAYLAND_DISPLAY", "QT_QPA_PLATFORM"})
            env.remove(v);
        return env;
    }
    static QProcess* runIn(const QProcessEnvironment& env, const QStringList& args) {
        auto* p = new QProcess;
        p->setProcessEnvironment(env);
        p->setProgram(ISOLAB_EXE);
        p->setArguments(args);
        p->start();
        p->waitForFinished(60000);
        return p;
    }
private slots:
    void versionPrintsVersion() {
        std::unique_ptr<QProcess> p(run({"--version"}));
        QCOMPARE(p->exitCode(), 0);
        QCOMPARE(QString::fromUtf8(p->readAllStandardOutput()).trimmed(),
                 QString("isolab " ISOLAB_VERSION));
    }
    void helpListsSubcommands() {
        std::unique_ptr<QProcess> p(run({"--help"}));
        QCOMPARE(p->exitCode(), 0);
        const QString out = QString::fromUtf8(p->readAllStandardOutput());
        for (const char* c : {"analyze", "frf", "free", "sweep", "solve", "load-sensitivity",
                              "report", "validate", "examples"})
            QVERIFY2(out.contains(QString("isolab ") + c), c);
    }
    void mistypedCommandIsBadUsage() {
        // Not a file, not an example, not a sub-command: exit 2 with a message, no window.
        std::unique_ptr<QProcess> p(run({"analyse"}));
        QCOMPARE(p->exitCode(), 2);
        QVERIFY(QString::fromUtf8(p->readAllStandardError()).contains("unknown command"));
    }
    void unknownWordBeforeAFileIsAnUnknownCommand() {
        // A sub-command of a newer version: not a window to open (which has no display here).
        std::unique_ptr<QProcess> p(runIn(noDisplay(), {"frobnicate", "example:driver-seat"}));
        QCOMPARE(p->exitStatus(), QProcess::NormalExit);
        QCOMPARE(p->exitCode(), 2);
        const QString err = QString::fromUtf8(p->readAllStandardError());
        QVERIFY2(err.contains("unknown command \"frobnicate\""), qPrintable(err));
    }
    void unknownCommandIsNamedWhateverFollows() {
        std::unique_ptr<QProcess> p(
            runIn(noDisplay(), {"frobnicate", "example:driver-seat", "--vary", "x=1:2"}));
        QCOMPARE(p->exitStatus(), QProcess::NormalExit);
        QCOMPARE(p->exitCode(), 2);
        const QString err = QString::fromUtf8(p->readAllStandardError());
        QVERIFY2(err.contains("unknown command \"frobnicate\""), qPrintable(err));
        QVERIFY2(!err.contains("x=1:2"), qPrintable(err));
    }
    void windowWithoutDisplaySaysSoAndExits2() {
        std::unique_ptr<QProcess> p(runIn(noDisplay(), {"example:driver-seat"}));
        QCOMPARE(p->exitStatus(), QProcess::NormalExit); // not SIGABRT
        QCOMPARE(p->exitCode(), 2);
        const QString err = QString::fromUtf8(p->readAllStandardError());
        QVERIFY2(err.contains("no display"), qPrintable(err));
        // A file path goes to the window too (not "unknown command").
        std::unique_ptr<QProcess> f(
            runIn(noDisplay(), {QString(ISOLAB_EXAMPLES_DIR) + "/driver-seat.isolab"}));
        QCOMPARE(f->exitStatus(), QProcess::NormalExit);
        QCOMPARE(f->exitCode(), 2);
        const QString ferr = QString::fromUtf8(f->readAllStandardError());
        QVERIFY2(ferr.contains("no display"), qPrintable(ferr));
    }
    void unreachableDisplayExits2() {
        // DISPLAY names a server that is not there: Qt's xcb plugin fails fatally.
        QProcessEnvironment env = noDisplay();
        env.insert("DISPLAY", ":4711");
        std::unique_ptr<QProcess> p(runIn(env, {"example:driver-seat"}));
        QCOMPARE(p->exitStatus(), QProcess::NormalExit);
        QCOMPARE(p->exitCode(), 2);
        const QString err = QString::fromUtf8(p->readAllStandardError());
        QVERIFY2(err.contains("cannot open the window"), qPrintable(err));
    }
};

QTEST_GUILESS_MAIN(TestCliBasic)
#include "test_cli_basic.moc"
