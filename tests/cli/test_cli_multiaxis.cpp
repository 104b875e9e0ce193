// Multi-axis projects on the command line (SPEC §3): --axis, {"axes", "summary"} JSON, one text
// section per axis, axis-prefixed parameter paths for sweep and solve, one-axis projects
// unchanged. The 3d-table example's axes are checked against frequencies computed here by hand.
#include "support/IsolabRun.h"

#include <QJsonArray>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <numbers>

namespace {

using Result = isolab::test::IsolabRun;
Result run(const QStringList& args) {
    return isolab::test::runIsolab(args, 300000);
}

constexpr double pi = std::numbers::pi;
constexpr double g = 9.81;
// resources/examples/3d-table.isolab: payload 50 kg; stack x, y, z; stage masses z 3, y 4 (x 6).
// x and y: a 1 m pendulum and two oblique springs 2 x k (1 - L0/a), k = 500, L0 = 0.1, a = 0.0705.
// z: 5000 N/m and two oblique springs 2 x 2500 (1 - 0.12/0.0631).
double obliqueK(double k, double l0, double a) {
    return 2 * k * (1 - l0 / a);
}
double pendulumFn(double mass, double k) {
    return std::sqrt((mass * g / 1.0 + obliqueK(k, 0.1, 0.0705)) / mass) / (2 * pi);
}
double fnZ() {
    return std::sqrt((5000 + obliqueK(2500, 0.12, 0.0631)) / 50.0) / (2 * pi);
}

bool near(double a, double b, double rel) {
    return std::abs(a - b) <= rel * std::abs(b);
}

} // namespace

class TestCliMultiAxis : public QObject {
    Q_OBJECT
private slots:
    void analyzeJsonHasEveryAxisAndTheSummary() {
        const Result r = run({"analyze", "example:3d-table", "--json"});
        VERIFY_RUN(r, 0);
        const QJsonObject o = r.json();
        QCOMPARE(o.keys(), (QStringList{"axes", "summary"}));
        const QJsonObject axes = o["axes"].toObject();
        const QJsonObject summary = o["summary"].toObject();
        QCOMPARE(axes.keys(), (QStringList{"x", "y", "z"}));
        QCOMPARE(summary.keys(), (QStringList{"x", "y", "z"}));
        const std::map<QString, std::pair<double, double>> expected = {
            {"z", {50.0, fnZ()}},
            {"y", {53.0, pendulumFn(53, 500)}},
            {"x", {57.0, pendulumFn(57, 500)}}};
        for (const auto& [axis, massFn] : expected) {
            const QJsonObject op = axes[axis].toObject()["operating_point"].toObject();
            QVERIFY2(near(op["fn_hz"].toDouble(), massFn.second, 1e-9),
                     qPrintable(axis + ": " + QString::number(op["fn_hz"].toDouble(), 'g', 12)));
            QCOMPARE(op["inertia"].toDouble(), massFn.first);
            const QJsonObject s = summary[axis].toObject();
            QCOMPARE(s["fn_hz"].toDouble(), op["fn_hz"].toDouble());
            QCOMPARE(s["supported_mass_kg"].toDouble(), massFn.first);
            QCOMPARE(s["stability"].toString(), QString("stable"));
            for (const char* k :
                 {"peak_transmissibility", "peak_frequency_hz", "isolation_onset_hz",
                  "transmissibility_at_excitation", "excitation_hz"})
                QVERIFY2(s[k].isDouble(), k);
            QVERIFY(near(s["isolation_onset_hz"].toDouble(), std::sqrt(2.0) * massFn.second, 1e-9));
        }
        QCOMPARE(summary["x"].toObject()["excitation_hz"].toDouble(), 0.05); // x's f_min
        // The headline of the README's examples table.
        QVERIFY(near(fnZ(), 0.499, 0.002) && near(pendulumFn(57, 500), 0.250, 0.002) &&
                near(pendulumFn(53, 500), 0.220, 0.002));
    }

    void oneAxisOfSeveral() {
        const Result all = run({"analyze", "example:3d-table", "--json"});
        const Result x = run({"analyze", "example:3d-table", "--axis", "x", "--json"});
        VERIFY_RUN(x, 0);
        QCOMPARE(x.json(), all.json()["axes"].toObject()["x"].toObject());
        const Result y = run({"analyze", "example:3d-table", "--axis=y"});
        VERIFY_RUN(y, 0);
        QVERIFY(!y.out.contains("== axis") && y.out.contains("operating point"));
    }

    void analyzeTextHasOneSectionPerAxis() {
        const Result r = run({"analyze", "example:3d-table"});
        VERIFY_RUN(r, 0);
        const qsizetype z = r.out.indexOf("== axis z (vertical, carries 50 kg) =="),
                        x = r.out.indexOf("== axis x (horizontal, carries 57 kg) =="),
                        y = r.out.indexOf("== axis y (horizontal, carries 53 kg) =="),
                        s = r.out.indexOf("== 3-D summary");
        QVERIFY2(z >= 0 && z < x && x < y && y < s, qPrintable(r.out.left(3000)));
        QCOMPARE(r.out.count("operating point:"), 3);
    }

    void oneAxisProjectPrintsAsBefore() {
        for (const QStringList& cmd :
             {QStringList{"analyze", "example:driver-seat"},
              QStringList{"analyze", "example:horizontal-pendulum", "--json"},
              QStringList{"frf", "example:driver-seat", "--json"}}) {
            const Result plain = run(cmd);
            VERIFY_RUN(plain, 0);
            QVERIFY(!plain.out.contains("\"axes\"") && !plain.out.contains("== axis"));
            const QString axis = cmd[1].contains("horizontal") ? "x" : "z";
            const Result named = run(cmd + QStringList{"--axis", axis});
            VERIFY_RUN(named, 0);
            QCOMPARE(named.out, plain.out);
        }
        const Result wrong = run({"analyze", "example:driver-seat", "--axis", "x"});
        VERIFY_RUN(wrong, 2);
        QVERIFY2(wrong.err.contains("--axis x: the project has one axis, z"),
                 qPrintable(wrong.err));
    }

    void badAxisOptions_data() {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QString>("message");
        QTest::newRow("unknown axis") << QStringList{"analyze", "example:3d-table", "--axis", "w"}
                                      << "--axis: expected z, x or y, got \"w\"";
        QTest::newRow("no value") << QStringList{"analyze", "example:3d-table", "--axis"}
                                  << "--axis needs a value";
        QTest::newRow("csv of several axes") << QStringList{"frf", "example:3d-table", "--csv", "-"}
                                             << "--csv writes one axis at a time";
        QTest::newRow("path and --axis disagree")
            << QStringList{"sweep",   "example:3d-table",
                           "--axis",  "z",
                           "--param", "axes.x.added[0].stiffness",
                           "--from",  "400",
                           "--to",    "450",
                           "--steps", "2"}
            << "--axis z, but the parameter path names axis x";
        QTest::newRow("unknown axis in a path")
            << QStringList{"sweep",   "example:3d-table",
                           "--param", "axes.w.added[0].stiffness",
                           "--from",  "400",
                           "--to",    "450",
                           "--steps", "2"}
            << "unknown axis \"w\"";
    }
    void badAxisOptions() {
        QFETCH(QStringList, args);
        QFETCH(QString, message);
        const Result r = run(args);
        VERIFY_RUN(r, 2);
        QVERIFY2(r.err.contains(message), qPrintable(r.err));
    }

    void sweepWithAnAxisPath() {
        const QStringList tail = {"--from", "400", "--to", "450", "--steps", "3", "--json"};
        const Result prefixed =
            run(QStringList{"sweep", "example:3d-table", "--param", "axes.x.added[0].stiffness"} +
                tail);
        VERIFY_RUN(prefixed, 0);
        const Result viaOption = run(QStringList{"sweep", "example:3d-table", "--axis", "x",
                                                 "--param", "added[0].stiffness"} +
                                     tail);
        VERIFY_RUN(viaOption, 0);
        QCOMPARE(prefixed.out, viaOption.out);
        QVERIFY(!prefixed.out.contains("\"axes\""));
        // One-axis projects accept the prefixed path too.
        const Result plain = run(
            QStringList{"sweep", "example:driver-seat", "--param", "added[0].stiffness"} + tail);
        const Result seat = run(
            QStringList{"sweep", "example:driver-seat", "--param", "axes.z.added[0].stiffness"} +
            tail);
        VERIFY_RUN(seat, 0);
        QCOMPARE(seat.out, plain.out);
    }

    void solveOnTheXAxis() {
        const Result r = run({"solve", "example:3d-table", "--param", "axes.x.added[0].stiffness",
                              "--target-fn", "0.2", "--json"});
        VERIFY_RUN(r, 0);
        // By hand: 57 (2π 0.2)² = 57 g + 2 k (1 − 0.1/0.0705).
        const double w = 2 * pi * 0.2;
        const double k = (57 * w * w - 57 * g) / (2 * (1 - 0.1 / 0.0705));
        QVERIFY2(near(r.json()["value"].toDouble(), k, 1e-5),
                 qPrintable(r.out + " expected " + QString::number(k, 'g', 10)));
    }

    void everyAnalysingCommandCoversEveryAxis_data() {
        QTest::addColumn<QStringList>("args");
        QTest::newRow("frf") << QStringList{"frf", "example:3d-table", "--json"};
        QTest::newRow("free") << QStringList{"free", "example:3d-table", "--json"};
        QTest::newRow("load-sensitivity") << QStringList{"load-sensitivity",
                                                         "example:3d-table",
                                                         "--from",
                                                         "40",
                                                         "--to",
                                                         "60",
                                                         "--steps",
                                                         "3",
                                                         "--json"};
        QTest::newRow("sweep") << QStringList{
            "sweep", "example:3d-table", "--param", "damping.viscous", "--from", "5", "--to",
            "20",    "--steps",          "2",       "--json"};
    }
    void everyAnalysingCommandCoversEveryAxis() {
        QFETCH(QStringList, args);
        const Result r = run(args);
        VERIFY_RUN(r, 0);
        const QJsonObject o = r.json();
        QCOMPARE(o["axes"].toObject().keys(), (QStringList{"x", "y", "z"}));
        QCOMPARE(o["summary"].toObject().keys(), (QStringList{"x", "y", "z"}));
        for (const char* axis : {"x", "y", "z"}) {
            const Result one = run(args + QStringList{"--axis", axis});
            VERIFY_RUN(one, 0);
            QCOMPARE(o["axes"].toObject()[axis].toObject(), one.json());
        }
    }

    void validateAndHelp() {
        const Result v = run({"validate", "example:3d-table"});
        VERIFY_RUN(v, 0);
        const Result h = run({"frf", "--help"});
        VERIFY_RUN(h, 0);
        QVERIFY2(h.out.contains("--axis z|x|y") && h.out.contains("f_min") &&
                     h.out.contains("axes.x.added[0].stiffness"),
                 qPrintable(h.out));
    }
};

QTEST_GUILESS_MAIN(TestCliMultiAxis)
#include "test_cli_multiaxis.moc"
