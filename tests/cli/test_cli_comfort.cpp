// isolab comfort and the excitation.random file keys, run through the built executable: the
// figures of the two examples, their agreement between the linear and time-domain runs, the
// options, the exit statuses, the project-file round trip (version 2 only when the key is
// present) and validation messages naming the JSON path.
#include "support/IsolabRun.h"
#include "ProjectFile.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>

using namespace isolab;

namespace {

using Result = test::IsolabRun;

Result run(const QStringList& args, int timeoutMs = 120000) { return test::runIsolab(args, timeoutMs); }

QByteArray readAll(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

void writeFile(const QString& path, const QByteArray& data) {
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(data);
}

/// The driver-seat example with its excitation object replaced by `excitation` (JSON text).
QByteArray seatWith(const QByteArray& excitation) {
    QJsonObject root = QJsonDocument::fromJson(readAll(ISOLAB_EXAMPLES_DIR "/driver-seat.isolab"))
                           .object();
    root.insert("excitation", QJsonDocument::fromJson(excitation).object());
    return QJsonDocument(root).toJson();
}

} // namespace

class TestCliComfort : public QObject {
    Q_OBJECT
private slots:
    void driverSeat() {
        const Result r = run({"comfort", "example:driver-seat", "--json"});
        VERIFY_RUN(r, 0);
        const QJsonObject o = r.json();
        QCOMPARE(o.value("status").toString(), QString("ok"));
        QCOMPARE(o.value("weighting").toString(), QString("wk"));
        for (const char* k : {"base_rms", "payload_rms", "base_weighted_rms",
                              "payload_weighted_rms", "seat_percent", "stroke_rms"})
            QVERIFY2(o.value(k).toDouble() > 0, k);
        const double seat = o.value("seat_percent").toDouble();
        QCOMPARE_LT(std::abs(seat - 100 * o.value("payload_weighted_rms").toDouble() /
                                        o.value("base_weighted_rms").toDouble()),
                    1e-9);
        const QJsonObject t = o.value("time").toObject();
        QCOMPARE(t.value("escaped").toBool(true), false);
        // The seat is nonlinear (the oblique springs stiffen with the stroke, up to ~36 mm
        // here): the time domain sees it, the linearisation does not. They stay within 15 %
        // (the linear-design agreement to 5 % is in tests/core/test_comfort).
        const double e =
            std::abs(t.value("payload_weighted_rms").toDouble() /
                         o.value("payload_weighted_rms").toDouble() - 1);
        qInfo("driver-seat: a_w %.4f m/s², SEAT %.2f %% (time %.2f %%), VDV %.4f, stroke rms %.4g, "
              "max %.4g, class %s",
              o.value("payload_weighted_rms").toDouble(), seat,
              t.value("seat_percent").toDouble(), t.value("vdv").toDouble(),
              o.value("stroke_rms").toDouble(), t.value("stroke_max").toDouble(),
              qPrintable(o.value("vc").toObject().value("class").toString("null")));
        QCOMPARE_LT(e, 0.15);
        QVERIFY(t.value("vdv").toDouble() > 0);
        QVERIFY(t.value("crest_factor").toDouble() > 2);
        QVERIFY(t.value("stroke_max").toDouble() < 0.06);
        const QJsonObject vc = o.value("vc").toObject();
        QCOMPARE(vc.value("bands_hz").toArray().size(), 20);
        QCOMPARE(vc.value("payload_velocity_rms").toArray().size(), 20);
        QCOMPARE(vc.value("base_velocity_rms").toArray().size(), 20);
        QVERIFY(vc.contains("class") && vc.contains("base_class"));
    }

    void antiVibrationTable() {
        const Result r = run({"comfort", "example:anti-vibration-table", "--json"});
        VERIFY_RUN(r, 0);
        const QJsonObject vc = r.json().value("vc").toObject();
        qInfo("anti-vibration-table: floor %s, table %s",
              qPrintable(vc.value("base_class").toString("null")),
              qPrintable(vc.value("class").toString("null")));
        // A laboratory floor near VC-A; the 0.8 Hz table is several classes quieter.
        QCOMPARE(vc.value("base_class").toString(), QString("VC-A"));
        const QString cls = vc.value("class").toString();
        QVERIFY2(cls > QString("VC-B") && cls <= QString("VC-G"), qPrintable(cls));
        const QJsonArray base = vc.value("base_velocity_rms").toArray();
        double worst = 0;
        for (const auto& v : base)
            worst = std::max(worst, v.toDouble());
        QVERIFY2(worst > 25e-6 && worst <= 50e-6, "the floor's worst band is within VC-A");
    }

    void optionsAndText() {
        const Result noTime = run({"comfort", "example:driver-seat", "--no-time", "--json"});
        VERIFY_RUN(noTime, 0);
        QVERIFY(noTime.json().value("time").isNull());
        const Result wd =
            run({"comfort", "example:driver-seat", "--no-time", "--weighting", "wd", "--json"});
        VERIFY_RUN(wd, 0);
        QCOMPARE(wd.json().value("weighting").toString(), QString("wd"));
        QVERIFY(wd.json().value("base_weighted_rms").toDouble() !=
                noTime.json().value("base_weighted_rms").toDouble());
        VERIFY_RUN(run({"comfort", "example:driver-seat", "--weighting", "wz"}), 2);
        VERIFY_RUN(run({"comfort", "example:driver-seat", "--json", "--csv", "-"}), 2);
        const Result text = run({"comfort", "example:driver-seat", "--no-time"});
        VERIFY_RUN(text, 0);
        QVERIFY2(text.out.contains("SEAT") && text.out.contains("vibration criterion"),
                 qPrintable(text.out));
        QTemporaryDir dir;
        const QString csv = dir.filePath("spectra.csv");
        VERIFY_RUN(run({"comfort", "example:driver-seat", "--no-time", "--csv", csv}), 0);
        const QList<QByteArray> lines = readAll(csv).split('\n');
        QCOMPARE(lines[0], QByteArray("frequency_hz,base_psd,payload_psd,base_weighted_psd,"
                                      "payload_weighted_psd,stroke_psd"));
        QVERIFY(lines.size() > 100);
        const Result help = run({"comfort", "--help"});
        VERIFY_RUN(help, 0);
        QVERIFY(help.out.contains("--weighting"));
        QVERIFY(run({"--help"}).out.contains("comfort"));
    }

    void exitOneWithoutRandomExcitation() {
        const Result r = run({"comfort", "example:carrella-qzs", "--json"});
        VERIFY_RUN(r, 1);
        QCOMPARE(r.json().value("status").toString(), QString("no_random_excitation"));
        QVERIFY2(r.err.contains("excitation.random"), qPrintable(r.err));
        // No stable point: an inverted pendulum alone.
        QTemporaryDir dir;
        const QString path = dir.filePath("unstable.isolab");
        QFile::copy(ISOLAB_TEST_DATA "/unstable.isolab", path);
        QJsonObject root = QJsonDocument::fromJson(readAll(path)).object();
        QJsonObject x = root.value("excitation").toObject();
        x.insert("random", QJsonDocument::fromJson(R"({"psd": [[1, 0.01], [10, 0.01]]})").object());
        root.insert("excitation", x);
        root.insert("version", 2);
        QFile::remove(path);
        writeFile(path, QJsonDocument(root).toJson());
        const Result u = run({"comfort", path});
        VERIFY_RUN(u, 1);
        QVERIFY2(u.err.contains("stable"), qPrintable(u.err));
    }

    void fileRoundTripAndVersion() {
        // Without the key: version 1, byte-identical after a round trip.
        const ProjectDocument plain = ProjectFile::read("example:carrella-qzs");
        QVERIFY(!plain.design.excitation.random);
        QVERIFY(ProjectFile::toJson(plain).contains("\"version\": 1,"));
        // With it: version 2, the points, duration and seed back as written.
        const ProjectDocument seat = ProjectFile::read("example:driver-seat");
        QVERIFY(seat.design.excitation.random);
        const QByteArray out = ProjectFile::toJson(seat);
        QVERIFY(out.contains("\"version\": 2,"));
        const ProjectDocument back = ProjectFile::fromJson(out, "again");
        QVERIFY(back.design == seat.design);
        QCOMPARE(ProjectFile::toJson(back), out);
        // Removing the random excitation writes version 1 again.
        ProjectDocument noRandom = seat;
        noRandom.design.excitation.random.reset();
        QVERIFY(ProjectFile::toJson(noRandom).contains("\"version\": 1,"));
        // A CSV spectrum relative to the project keeps its path.
        QTemporaryDir dir;
        writeFile(dir.filePath("floor.csv"), "f_hz,S\n0.5,0.001\n2,0.05\n# comment\n20,0.001\n");
        const QString path = dir.filePath("seat.isolab");
        writeFile(path, seatWith(R"({"random": {"csv": "floor.csv", "duration": 60, "seed": 3}})"));
        const ProjectDocument csv = ProjectFile::read(path);
        QCOMPARE(csv.design.excitation.random->psd.size(), std::size_t(3));
        QCOMPARE(csv.design.excitation.random->psd[1][1], 0.05);
        QCOMPARE(csv.design.excitation.random->seed, std::uint64_t(3));
        QVERIFY(ProjectFile::toJson(csv).contains("\"random\": {\"csv\": \"floor.csv\""));
        VERIFY_RUN(run({"comfort", path, "--no-time"}), 0);
    }

    void validationNamesThePath_data() {
        QTest::addColumn<QByteArray>("excitation");
        QTest::addColumn<QString>("path");
        QTest::newRow("one point") << QByteArray(R"({"random": {"psd": [[1, 0.1]]}})")
                                   << "excitation.random.psd";
        QTest::newRow("zero PSD") << QByteArray(R"({"random": {"psd": [[1, 0.1], [2, 0]]}})")
                                  << "excitation.random.psd[1][1]";
        QTest::newRow("negative PSD") << QByteArray(R"({"random": {"psd": [[1, -0.1], [2, 1]]}})")
                                      << "excitation.random.psd[0][1]";
        QTest::newRow("unsorted") << QByteArray(R"({"random": {"psd": [[2, 0.1], [1, 0.1]]}})")
                                  << "excitation.random.psd[1][0]";
        QTest::newRow("not a pair") << QByteArray(R"({"random": {"psd": [[2, 0.1, 3], [4, 1]]}})")
                                    << "excitation.random.psd[0]";
        QTest::newRow("text") << QByteArray(R"({"random": {"psd": [[2, "a"], [4, 1]]}})")
                              << "excitation.random.psd[0][1]";
        QTest::newRow("no psd") << QByteArray(R"({"random": {"duration": 10}})")
                                << "excitation.random.psd";
        QTest::newRow("duration") << QByteArray(R"({"random": {"psd": [[1, 1], [2, 1]], "duration": -1}})")
                                  << "excitation.random.duration";
        QTest::newRow("seed") << QByteArray(R"({"random": {"psd": [[1, 1], [2, 1]], "seed": 1.5}})")
                              << "excitation.random.seed";
        QTest::newRow("missing csv") << QByteArray(R"({"random": {"csv": "nope.csv"}})")
                                     << "excitation.random.csv";
        QTest::newRow("not an object") << QByteArray(R"({"random": [1, 2]})")
                                       << "excitation.random";
    }
    void validationNamesThePath() {
        QFETCH(QByteArray, excitation);
        QFETCH(QString, path);
        QTemporaryDir dir;
        const QString file = dir.filePath("bad.isolab");
        writeFile(file, seatWith(excitation));
        const Result r = run({"validate", file});
        VERIFY_RUN(r, 2);
        QVERIFY2(r.err.contains(": " + path + ": "), qPrintable(r.err));
        QCOMPARE(r.err.trimmed().count('\n'), 0); // one line
    }
};

QTEST_GUILESS_MAIN(TestCliComfort)
#include "test_cli_comfort.moc"
