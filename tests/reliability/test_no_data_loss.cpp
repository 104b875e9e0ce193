// No data loss (issue 10).
//  * Crash recovery through the GUI code path: a child process (this executable run with
//    --autosave-child) opens example:driver-seat in a MainWindow, edits a parameter, forces an
//    autosave, prints "ready" and sleeps; it is killed with SIGKILL; a MainWindow here recovers
//    the autosave (offerRecovery(true)) and must show exactly the autosaved design, dirty.
//  * Failed saves (read-only folder, vanished folder, full disk via RLIMIT_FSIZE): a clear
//    message naming the file, the document stays open, dirty and keeps its name; an existing
//    file is never half-overwritten.
#include "Autosave.h"
#include "MainWindow.h"
#include "Project.h"
#include "ProjectFile.h"

#include <QApplication>
#include <QDir>
#include <QFile>
#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QThread>
#include <QtTest>

#include <csignal>
#include <cstdio>
#include <sys/resource.h>
#include <unistd.h>

using namespace isolab;

namespace {
const char* kChildArg = "--autosave-child";
const QString kParam = QStringLiteral("added[0].stiffness");
constexpr double kEdited = 2345.5;

void setUpApplication() {
    // Both processes: the same (test-mode) app data location, so the same autosave folder.
    QCoreApplication::setOrganizationName(QStringLiteral("isolab-tests"));
    QCoreApplication::setApplicationName(QStringLiteral("reliability-no-data-loss"));
    QStandardPaths::setTestModeEnabled(true);
}

/// The child: edit, autosave, report, then wait to be killed.
int autosaveChild(int argc, char** argv) {
    QApplication app(argc, argv);
    setUpApplication();
    MainWindow w;
    if (!w.openFile(QStringLiteral("example:driver-seat"), /*quiet=*/true))
        return 3;
    QString error;
    if (!w.project()->setParameter(kParam, kEdited, &error)) {
        std::fprintf(stderr, "setParameter: %s\n", qPrintable(error));
        return 4;
    }
    if (!w.project()->isDirty() || !w.autosave()->saveNow())
        return 5;
    std::printf("ready %s\n", qPrintable(w.autosave()->sessionFile()));
    std::fflush(stdout);
    for (;;)
        QThread::sleep(1);
}

double stiffness(const Project* p) {
    return p->design().added.at(0).numbers.at("stiffness");
}

} // namespace

class TestNoDataLoss : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        setUpApplication();
        QDir(Autosave::folder()).removeRecursively(); // leftovers of an earlier run
    }

    void recoversAfterSigkill() {
        QProcess child;
        child.setProcessChannelMode(QProcess::SeparateChannels);
        child.start(QCoreApplication::applicationFilePath(), {kChildArg});
        QVERIFY(child.waitForStarted(10000));
        QByteArray out;
        QElapsedTimer t;
        t.start();
        while (!out.contains('\n') && t.elapsed() < 60000 && child.state() == QProcess::Running) {
            child.waitForReadyRead(500);
            out += child.readAllStandardOutput();
        }
        QVERIFY2(out.startsWith("ready "), qPrintable(out + child.readAllStandardError()));
        const QString session = QString::fromUtf8(out.mid(6).trimmed());
        QVERIFY2(QFile::exists(session), qPrintable(session));
        // What the child autosaved, read before recovery removes it.
        const ProjectDocument autosaved = ProjectFile::read(session);
        QCOMPARE(autosaved.design.added.at(0).numbers.at("stiffness"), kEdited);

        child.kill(); // SIGKILL: no destructor, no clean-up, the lock stays behind
        QVERIFY(child.waitForFinished(10000));
        QCOMPARE(child.exitStatus(), QProcess::CrashExit);
        QVERIFY2(Autosave::recoverable().contains(QFileInfo(session).absoluteFilePath()),
                 qPrintable(Autosave::recoverable().join(", ")));

        MainWindow w;
        QVERIFY(w.offerRecovery(/*autoAccept=*/true));
        QCOMPARE(stiffness(w.project()), kEdited);
        QCOMPARE(ProjectFile::toJson({w.project()->design(), {}, {}, {}}),
                 ProjectFile::toJson({autosaved.design, {}, {}, {}}));
        QVERIFY2(w.project()->isDirty(), "recovered work must be unsaved work");
        QVERIFY(!QFile::exists(session));
        QVERIFY(!w.offerRecovery(true)); // offered once
    }

    void failedSave_data() {
        QTest::addColumn<QString>("kind");
        QTest::newRow("read-only folder") << "readonly";
        QTest::newRow("folder vanished") << "vanished";
        QTest::newRow("disk full (RLIMIT_FSIZE)") << "full";
    }
    void failedSave() {
        QFETCH(QString, kind);
        QTemporaryDir tmp;
        QVERIFY(tmp.isValid());
        QString path;
        QByteArray before; // an existing target must keep its bytes
        if (kind == "readonly") {
            if (geteuid() == 0) {
                path = "/proc/isolab-readonly-test.isolab"; // read-only even for root
            } else {
                const QString dir = tmp.filePath("ro");
                QVERIFY(QDir().mkpath(dir));
                QVERIFY(QFile::setPermissions(dir, QFile::ReadOwner | QFile::ExeOwner));
                path = dir + "/design.isolab";
            }
        } else if (kind == "vanished") {
            const QString dir = tmp.filePath("gone");
            QVERIFY(QDir().mkpath(dir));
            path = dir + "/design.isolab";
            QVERIFY(QDir(dir).removeRecursively());
        } else {
            path = tmp.filePath("design.isolab");
            before = "{\"an\": \"older file that must survive\"}\n";
            QFile f(path);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write(before);
        }

        MainWindow w;
        QVERIFY(w.openFile(QStringLiteral("example:driver-seat"), true));
        QVERIFY(w.project()->setParameter(kParam, kEdited));
        QVERIFY(w.project()->isDirty());
        const QString nameBefore = w.project()->filePath();

        QString message;
        bool saved = false;
        {
            rlimit old{};
            if (kind == "full") {
                std::signal(SIGXFSZ, SIG_IGN); // a write beyond the limit fails with EFBIG
                getrlimit(RLIMIT_FSIZE, &old);
                const rlimit tiny{256, old.rlim_max};
                setrlimit(RLIMIT_FSIZE, &tiny);
            }
            try {
                w.project()->save(path);
            } catch (const ProjectFileError& e) {
                message = e.message();
            }
            saved = w.saveTo(path, /*quiet=*/true); // the GUI path, message box off
            if (kind == "full")
                setrlimit(RLIMIT_FSIZE, &old);
        }
        QVERIFY2(!saved, "the save succeeded");
        QVERIFY2(message.contains(path) && message.contains("cannot save"), qPrintable(message));
        QVERIFY2(!message.contains('\n'), qPrintable(message));
        qInfo("%s: %s", qPrintable(kind), qPrintable(message));
        QVERIFY(w.project()->isDirty());
        QCOMPARE(w.project()->filePath(), nameBefore);
        QCOMPARE(stiffness(w.project()), kEdited);
        if (!before.isEmpty()) {
            QFile f(path);
            QVERIFY(f.open(QIODevice::ReadOnly));
            QCOMPARE(f.readAll(), before);
        } else {
            QVERIFY(!QFile::exists(path));
        }
        // No temporary file left next to the target.
        if (kind == "full")
            QCOMPARE(QDir(tmp.path()).entryList(QDir::Files | QDir::Hidden).size(), 1);
    }
};

int main(int argc, char** argv) {
    if (argc > 1 && qstrcmp(argv[1], kChildArg) == 0)
        return autosaveChild(argc, argv);
    QApplication app(argc, argv);
    TestNoDataLoss t;
    return QTest::qExec(&t, argc, argv);
}
#include "test_no_data_loss.moc"
