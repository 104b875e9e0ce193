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
};

QTEST_GUILESS_MAIN(TestCliBasic)
#include "test_cli_basic.moc"
