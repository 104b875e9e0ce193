// Malformed project files (issue 10): `isolab validate` on every file of tests/data/malformed
// exits 2 with one line on stderr that names the file and the JSON path or the line/column,
// never crashes, never hangs, stays within a memory limit; a 50 MB file is refused by size.
// The loader itself throws only ProjectFileError. tests/data/malformed/roundtrip holds files the
// fuzzer found that are valid but did not survive a save: they must now round-trip.
#include "support/IsolabRun.h"
#include "ProjectFile.h"

#include <QDir>
#include <QFile>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include <sys/resource.h>

#if defined(__SANITIZE_ADDRESS__)
#define ISOLAB_UNDER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define ISOLAB_UNDER_ASAN 1
#endif
#endif

using namespace isolab;

namespace {

const QString kMalformed = QStringLiteral(ISOLAB_TEST_DATA "/malformed");
constexpr int kTimeoutMs = 30000;

using Run = test::IsolabRun;

/// Runs the isolab binary with an address-space limit (not under ASan: its shadow memory needs
/// terabytes of address space).
Run runIsolab(const QStringList& args, rlim_t addressSpaceBytes = rlim_t(1) << 30) {
#ifndef ISOLAB_UNDER_ASAN
    return test::runIsolab(args, kTimeoutMs, [addressSpaceBytes] {
        const rlimit lim{addressSpaceBytes, addressSpaceBytes};
        setrlimit(RLIMIT_AS, &lim);
    });
#else
    Q_UNUSED(addressSpaceBytes);
    return test::runIsolab(args, kTimeoutMs);
#endif
}

/// EXPECTED.tsv: file name, TAB, a text the message must contain.
QMap<QString, QString> expectations() {
    QMap<QString, QString> m;
    QFile f(kMalformed + "/EXPECTED.tsv");
    if (!f.open(QIODevice::ReadOnly | QIODevice::Text))
        return m;
    while (!f.atEnd()) {
        const QString line = QString::fromUtf8(f.readLine()).chopped(1);
        if (line.isEmpty() || line.startsWith('#'))
            continue;
        const auto cells = line.split('\t');
        if (cells.size() == 2)
            m.insert(cells[0], cells[1]);
    }
    return m;
}

QStringList corpus() {
    return QDir(kMalformed).entryList({"*.isolab"}, QDir::Files, QDir::Name);
}

} // namespace

class TestMalformedFiles : public QObject {
    Q_OBJECT
private slots:
    void corpusIsComplete() {
        const QStringList files = corpus();
        const auto expected = expectations();
        QVERIFY2(files.size() >= 30, qPrintable(QString::number(files.size())));
        for (const QString& f : files)
            QVERIFY2(expected.contains(f), qPrintable(f + " is not in EXPECTED.tsv"));
        for (const QString& f : expected.keys())
            QVERIFY2(files.contains(f), qPrintable(f + " in EXPECTED.tsv does not exist"));
    }

    void validateRefuses_data() {
        QTest::addColumn<QString>("file");
        QTest::addColumn<QString>("expected");
        const auto expected = expectations();
        for (const QString& f : corpus())
            QTest::newRow(qPrintable(f)) << f << expected.value(f);
    }
    void validateRefuses() {
        QFETCH(QString, file);
        QFETCH(QString, expected);
        const Run r = runIsolab({"validate", kMalformed + "/" + file});
        QVERIFY2(!r.timedOut, "hang");
        QVERIFY2(!r.crashed, qPrintable("crash: " + r.err.left(2000)));
        QCOMPARE(r.code, 2);
        QVERIFY2(r.out.isEmpty(), qPrintable(r.out));
        const QString msg = r.err.trimmed();
        QVERIFY2(!msg.isEmpty(), "no message");
        QVERIFY2(!msg.contains('\n'), qPrintable("more than one line: " + msg));
        QVERIFY2(msg.size() < 400, qPrintable("message too long: " + msg));
        QVERIFY2(msg.contains(file), qPrintable(msg));
        QVERIFY2(!expected.isEmpty() && msg.contains(expected),
                 qPrintable("expected \"" + expected + "\" in: " + msg));
    }

    /// The loader throws ProjectFileError (one line) and nothing else.
    void loaderThrowsProjectFileError() {
        for (const QString& f : corpus()) {
            try {
                (void)ProjectFile::read(kMalformed + "/" + f);
                QFAIL(qPrintable(f + " was accepted"));
            } catch (const ProjectFileError& e) {
                QVERIFY2(!e.message().contains('\n'), qPrintable(e.message()));
            }
        }
    }

    /// 50 MB: refused by size before it is read, quickly, in little memory.
    void hugeFileRefusedBySize() {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const QString path = dir.filePath("huge.isolab");
        {
            QFile f(path);
            QVERIFY(f.open(QIODevice::WriteOnly));
            QByteArray chunk = "{\"format\": \"isolab\", \"version\": 1, \"title\": \"";
            f.write(chunk);
            const QByteArray block(1 << 20, 'x');
            for (int i = 0; i < 50; ++i)
                f.write(block);
            f.write("\"}");
        }
        QElapsedTimer t;
        t.start();
        const Run r = runIsolab({"validate", path}, rlim_t(512) << 20);
        QVERIFY2(!r.timedOut && !r.crashed, qPrintable(r.err.left(2000)));
        QCOMPARE(r.code, 2);
        const QString msg = r.err.trimmed();
        QVERIFY2(!msg.contains('\n'), qPrintable(msg));
        QVERIFY2(msg.contains("huge.isolab") && msg.contains("16 MiB limit"), qPrintable(msg));
        QVERIFY2(t.elapsed() < 10000, qPrintable(QString::number(t.elapsed())));
        // The in-memory entry point has the same limit.
        QFile f(path);
        QVERIFY(f.open(QIODevice::ReadOnly));
        QVERIFY_THROWS_EXCEPTION(ProjectFileError, ProjectFile::fromJson(f.readAll(), "huge"));
    }

    /// Files the fuzzer found: valid, but saving them changed them. They must round-trip.
    void roundTrip_data() {
        QTest::addColumn<QString>("file");
        const QDir dir(kMalformed + "/roundtrip");
        for (const QString& f : dir.entryList({"*.isolab"}, QDir::Files, QDir::Name))
            QTest::newRow(qPrintable(f)) << dir.filePath(f);
    }
    void roundTrip() {
        QFETCH(QString, file);
        const ProjectDocument doc = ProjectFile::read(file);
        const QByteArray once = ProjectFile::toJson(doc);
        const ProjectDocument again = ProjectFile::fromJson(once, "again");
        QCOMPARE(ProjectFile::toJson(again), once);
        QVERIFY(again.design.extra == doc.design.extra);
        QCOMPARE(again.design.viscousDamping, doc.design.viscousDamping);
        QCOMPARE(again.design.payload.mass, doc.design.payload.mass);
    }
};

QTEST_GUILESS_MAIN(TestMalformedFiles)
#include "test_malformed_files.moc"
