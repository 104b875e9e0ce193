// The sub-commands of SPEC §3, run through the built executable as a user (or script) would.
#include "support/IsolabRun.h"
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

QString data(const QString& name) { return test::testData(name); }

using test::firstLine;

const QStringList kExamples = {"driver-seat",        "negative-stiffness-vertical",
                               "anti-vibration-table", "series-negative-stiffness",
                               "horizontal-pendulum", "horizontal-zero-length",
                               "lacoste",            "air-spring",
                               "euler-spring",       "carrella-qzs",
                               "machine-mount",      "3d-table"};

} // namespace

class TestCliCommands : public QObject {
    Q_OBJECT
private slots:
    void examplesListsAll() {
        const Result r = run({"examples"});
        VERIFY_RUN(r, 0);
        const QStringList lines = r.out.split('\n', Qt::SkipEmptyParts);
        QCOMPARE(lines.size(), kExamples.size());
        for (int i = 0; i < kExamples.size(); ++i) {
            QVERIFY2(lines[i].startsWith(kExamples[i] + " "), qPrintable(lines[i]));
            QVERIFY2(lines[i].mid(kExamples[i].size()).trimmed().size() > 5, "has a title");
        }
    }

    void analyzeJsonHasTheSpecKeys() {
        const Result r = run({"analyze", "example:driver-seat", "--json"});
        VERIFY_RUN(r, 0);
        QJsonParseError err;
        const QJsonDocument doc = QJsonDocument::fromJson(r.out.toUtf8(), &err);
        QVERIFY2(err.error == QJsonParseError::NoError, qPrintable(err.errorString()));
        const QJsonObject o = doc.object();
        QStringList keys = o.keys();
        keys.sort();
        QCOMPARE(keys, (QStringList{"equilibria", "fn_vs_amplitude", "operating_point",
                                    "qzs_band", "status", "taylor", "well"}));
        QCOMPARE(o["status"].toString(), QString("ok"));
        const QJsonObject op = o["operating_point"].toObject();
        QStringList opKeys = op.keys();
        opKeys.sort();
        QCOMPARE(opKeys, (QStringList{"fn_hz", "inertia", "q", "stiffness"}));
        QVERIFY2(std::abs(op["fn_hz"].toDouble() - 1.00) < 0.005,
                 qPrintable(QString::number(op["fn_hz"].toDouble())));
        QCOMPARE(op["inertia"].toDouble(), 80.0);
        const QJsonObject eq = o["equilibria"].toArray().at(0).toObject();
        for (const char* k : {"q", "stiffness", "stable", "neutral"})
            QVERIFY2(eq.contains(k), k);
        QVERIFY(eq["stable"].toBool());
        const QJsonObject well = o["well"].toObject();
        QVERIFY(well.contains("depth_j") && well.contains("escape_amplitude"));
        const QJsonObject t = o["taylor"].toObject();
        QVERIFY(t.contains("k1") && t.contains("k2") && t.contains("k3"));
        QVERIFY(std::abs(t["k1"].toDouble() - op["stiffness"].toDouble()) < 1e-6 * 3161);
        QVERIFY(o["qzs_band"].isNull() || o["qzs_band"].toArray().size() == 2);
        const QJsonArray fva = o["fn_vs_amplitude"].toArray();
        QVERIFY(fva.size() > 5);
        QVERIFY(fva[0].toObject().contains("amplitude") && fva[0].toObject().contains("fn_hz"));
        QVERIFY(!r.out.contains("nan", Qt::CaseInsensitive));
        QVERIFY(!r.out.contains("inf", Qt::CaseInsensitive));
    }

    void analyzeCurvesAndAmplitudes() {
        const Result r =
            run({"analyze", "example:driver-seat", "--json", "--curves", "--amplitudes", "0.01,0.02"});
        VERIFY_RUN(r, 0);
        const QJsonObject o = r.json();
        const QJsonArray fva = o["fn_vs_amplitude"].toArray();
        QCOMPARE(fva.size(), 2);
        QCOMPARE(fva[1].toObject()["amplitude"].toDouble(), 0.02);
        const QJsonObject curves = o["curves"].toObject();
        for (const char* g : {"original", "added", "total"}) {
            const QJsonObject c = curves[g].toObject();
            for (const char* k : {"q", "U", "F", "K"})
                QVERIFY2(c[k].toArray().size() > 100, g);
        }
    }

    void analyzeTableIsReadable() {
        const Result r = run({"analyze", "example:driver-seat"});
        VERIFY_RUN(r, 0);
        QVERIFY2(r.out.contains("fn = 1.000 Hz"), qPrintable(r.out));
        QVERIFY2(r.out.contains("original system alone: fn = 1.700 Hz"), qPrintable(r.out));
        QVERIFY(!r.out.contains("nan", Qt::CaseInsensitive));
    }

    // Each example's headline figure, through `isolab analyze` (SPEC §4).
    void exampleHeadlines_data() {
        QTest::addColumn<QString>("name");
        QTest::addColumn<double>("fnHz");
        QTest::addColumn<double>("tolerance");
        QTest::newRow("driver-seat") << "driver-seat" << 1.00 << 0.005;
        QTest::newRow("negative-stiffness-vertical") << "negative-stiffness-vertical" << 0.100 << 0.002;
        QTest::newRow("anti-vibration-table") << "anti-vibration-table" << 0.80 << 0.002;
        QTest::newRow("series-negative-stiffness") << "series-negative-stiffness" << 0.375 << 0.002;
        QTest::newRow("horizontal-pendulum") << "horizontal-pendulum" << 0.197 << 0.001;
        QTest::newRow("horizontal-zero-length") << "horizontal-zero-length" << 0.100 << 0.001;
        QTest::newRow("lacoste") << "lacoste" << 0.050 << 0.0005;
        QTest::newRow("air-spring") << "air-spring" << 0.90 << 0.005;
        QTest::newRow("euler-spring") << "euler-spring" << 0.976 << 0.005;
        QTest::newRow("carrella-qzs") << "carrella-qzs" << 0.356 << 0.002;
        QTest::newRow("machine-mount") << "machine-mount" << 2.05 << 0.005;
    }
    void exampleHeadlines() {
        QFETCH(QString, name);
        QFETCH(double, fnHz);
        QFETCH(double, tolerance);
        const Result r = run({"analyze", "example:" + name, "--json"});
        VERIFY_RUN(r, 0);
        const QJsonObject o = r.json();
        QCOMPARE(o["status"].toString(), QString("ok"));
        const double fn = o["operating_point"].toObject()["fn_hz"].toDouble();
        QVERIFY2(std::abs(fn - fnHz) <= tolerance,
                 qPrintable(QString("%1: fn = %2 Hz, expected %3").arg(name).arg(fn).arg(fnHz)));
        QVERIFY(!r.out.contains("nan", Qt::CaseInsensitive));
    }
    void exampleSecondaryFigures() {
        // driver-seat and the others that name the original system's fn.
        const Result seat = run({"analyze", "example:driver-seat"});
        QVERIFY(seat.out.contains("original system alone: fn = 1.700 Hz"));
        const Result table = run({"analyze", "example:anti-vibration-table"});
        QVERIFY2(table.out.contains("original system alone: fn = 1.592 Hz"), qPrintable(table.out));
        // Fig. 4.9: supplement stiffness 800, 450, 160, 155 N/m.
        const QList<QPair<double, double>> fig49 = {{800, 1.28}, {450, 0.87}, {160, 0.15}, {155, 0.10}};
        for (const auto& [k2, fn] : fig49) {
            const Result r = run({"sweep", "example:negative-stiffness-vertical", "--param",
                                  "original[1].stiffness", "--from", QString::number(k2), "--to",
                                  QString::number(k2), "--steps", "1", "--json"});
            VERIFY_RUN(r, 0);
            const double got = r.json()["points"].toArray()[0].toObject()["fn_hz"].toDouble();
            QVERIFY2(std::abs(got - fn) < 0.006, qPrintable(QString("K2 %1: %2").arg(k2).arg(got)));
        }
        // Carrella: hardening with amplitude.
        const Result c = run({"analyze", "example:carrella-qzs", "--json", "--amplitudes", "0.001,0.02"});
        const QJsonArray fva = c.json()["fn_vs_amplitude"].toArray();
        QVERIFY(fva[1].toObject()["fn_hz"].toDouble() > 2 * fva[0].toObject()["fn_hz"].toDouble());
        QVERIFY(c.json()["taylor"].toObject()["k3"].toDouble() > 0);
    }

    void analyzeWithoutStableOperatingPointExitsOne() {
        const Result r = run({"analyze", data("unstable.isolab"), "--json"});
        VERIFY_RUN(r, 1);
        const QJsonObject o = r.json();
        QVERIFY(o["operating_point"].isNull());
        QCOMPARE(o["status"].toString(), QString("unstable"));
        QVERIFY(!o["reason"].toString().isEmpty());
        QVERIFY(!o["equilibria"].toArray().isEmpty());
        QVERIFY(!o["equilibria"].toArray()[0].toObject()["stable"].toBool());
        QCOMPARE(r.err.trimmed().count('\n'), 0);
        const Result ind = run({"analyze", data("indifferent-zero-length.isolab"), "--json"});
        VERIFY_RUN(ind, 1);
        QCOMPARE(ind.json()["status"].toString(), QString("indifferent"));
        QVERIFY(ind.json()["operating_point"].isNull());
        const Result table = run({"analyze", data("unstable.isolab")});
        VERIFY_RUN(table, 1);
        QVERIFY(table.out.contains("operating point: —"));
    }

    void badInputExitsTwoWithOneLine_data() {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QString>("expect");
        QTest::newRow("validate bad number")
            << QStringList{"validate", data("bad-number-is-text.isolab")}
            << "added[0].stiffness: expected a number, got \"abc\"";
        QTest::newRow("validate negative mass")
            << QStringList{"validate", data("bad-negative-mass.isolab")} << "payload.mass";
        QTest::newRow("analyze bad file")
            << QStringList{"analyze", data("bad-missing-parameter.isolab")} << "added[0].span";
        QTest::newRow("missing file") << QStringList{"analyze", data("nope.isolab")} << "no such file";
        QTest::newRow("unknown example") << QStringList{"analyze", "example:nope"} << "no bundled example";
        QTest::newRow("no file") << QStringList{"analyze"} << "missing FILE";
        QTest::newRow("unknown option")
            << QStringList{"analyze", "example:driver-seat", "--jsn"} << "unknown option --jsn";
        QTest::newRow("bad amplitudes")
            << QStringList{"analyze", "example:driver-seat", "--amplitudes", "x"} << "--amplitudes";
        QTest::newRow("bad method")
            << QStringList{"frf", "example:driver-seat", "--method", "magic"} << "--method";
        QTest::newRow("json and csv")
            << QStringList{"frf", "example:driver-seat", "--json", "--csv", "x.csv"} << "cannot be combined";
        QTest::newRow("sweep bad path")
            << QStringList{"sweep", "example:driver-seat", "--param", "added[7].stiffness", "--from",
                           "1", "--to", "2", "--steps", "3"}
            << "added[7]";
        QTest::newRow("sweep no steps")
            << QStringList{"sweep", "example:driver-seat", "--param", "added[0].stiffness", "--from",
                           "1", "--to", "2"}
            << "--steps";
        QTest::newRow("solve no target")
            << QStringList{"solve", "example:driver-seat", "--param", "added[0].stiffness"} << "--target-fn";
        QTest::newRow("report without -o") << QStringList{"report", "example:driver-seat"}
                                           << "-o";
    }
    void badInputExitsTwoWithOneLine() {
        QFETCH(QStringList, args);
        QFETCH(QString, expect);
        const Result r = run(args);
        VERIFY_RUN(r, 2);
        QVERIFY2(r.err.contains(expect), qPrintable(r.err));
        QCOMPARE(r.err.trimmed().count('\n'), 0);
        QVERIFY(r.out.isEmpty());
    }

    void validateOkAndWarnings() {
        Result r = run({"validate", "example:driver-seat"});
        VERIFY_RUN(r, 0);
        QCOMPARE(r.out, QString("ok\n"));
        r = run({"validate", data("unknown-keys.isolab")});
        VERIFY_RUN(r, 0);
        QVERIFY(r.out.endsWith("ok\n"));
        QCOMPARE(r.out.count("warning: "), 3);
        QVERIFY(r.out.contains("added[0].supplier"));
    }

    void frfLinearJsonAndCsv() {
        Result r = run({"frf", "example:driver-seat", "--json"});
        VERIFY_RUN(r, 0);
        const QJsonObject o = r.json();
        for (const char* k : {"frequency_hz", "transmissibility", "peak_frequency_hz",
                              "peak_transmissibility", "isolation_onset_hz", "jump_up_hz",
                              "jump_down_hz", "status"})
            QVERIFY2(o.contains(k), k);
        QCOMPARE(o["frequency_hz"].toArray().size(), 200);
        QVERIFY(std::abs(o["peak_frequency_hz"].toDouble() - 1.0) < 0.02);
        QVERIFY(o["jump_up_hz"].isNull());
        QVERIFY(!r.out.contains("nan", Qt::CaseInsensitive));
        QTemporaryDir dir;
        const QString csv = dir.filePath("frf.csv");
        r = run({"frf", "example:driver-seat", "--csv", csv});
        VERIFY_RUN(r, 0);
        QCOMPARE(firstLine(csv), QString("frequency_hz,transmissibility"));
        r = run({"frf", "example:driver-seat", "--frequencies", "0.5,1,2", "--csv", "-"});
        VERIFY_RUN(r, 0);
        QCOMPARE(r.out.split('\n', Qt::SkipEmptyParts).size(), 4);
    }

    void frfTimeUpAndDown() {
        QTemporaryDir dir;
        const QString csv = dir.filePath("time.csv");
        Result r = run({"frf", "example:driver-seat", "--method", "time", "--frequencies",
                        "0.5,1,2", "--csv", csv});
        VERIFY_RUN(r, 0);
        QCOMPARE(firstLine(csv), QString("frequency_hz,transmissibility_up,transmissibility_down"));
        r = run({"frf", "example:driver-seat", "--method", "time", "--direction", "up",
                 "--frequencies", "0.5,1,2", "--json"});
        VERIFY_RUN(r, 0);
        const QJsonObject o = r.json();
        QVERIFY(o.contains("up"));
        QVERIFY(!o.contains("down"));
        QCOMPARE(o["up"].toObject()["transmissibility"].toArray().size(), 3);
        QVERIFY(o.contains("jump_down_hz"));
    }

    void frfHarmonicBalance() {
        Result r = run({"frf", "example:carrella-qzs", "--method", "hb", "--json"});
        VERIFY_RUN(r, 0);
        const QJsonObject o = r.json();
        for (const char* k : {"frequency_hz", "transmissibility", "response_amplitude", "stable",
                              "folds", "harmonics", "truncation", "jump_down_hz", "jump_up_hz",
                              "peak_frequency_hz", "peak_transmissibility", "isolation_onset_hz",
                              "status"})
            QVERIFY2(o.contains(k), k);
        QCOMPARE(o["status"].toString(), QString("ok"));
        QCOMPARE(o["harmonics"].toInt(), 7);
        const int n = static_cast<int>(o["frequency_hz"].toArray().size());
        QVERIFY(n > 100);
        QCOMPARE(o["stable"].toArray().size(), n);
        QCOMPARE(o["response_amplitude"].toArray().size(), n);
        const QJsonArray folds = o["folds"].toArray();
        QCOMPARE(folds.size(), 2);
        QCOMPARE(folds[0].toObject()["kind"].toString(), QString("jump_down"));
        QCOMPARE(folds[1].toObject()["kind"].toString(), QString("jump_up"));
        QCOMPARE(o["jump_down_hz"].toDouble(), folds[0].toObject()["frequency_hz"].toDouble());
        // The README's ≈0.57/0.47 Hz.
        QVERIFY(std::abs(o["jump_down_hz"].toDouble() - 0.57) < 0.02);
        QVERIFY(std::abs(o["jump_up_hz"].toDouble() - 0.47) < 0.02);
        QVERIFY(o["truncation"].toDouble() < 1e-3);
        QVERIFY(!r.out.contains("nan", Qt::CaseInsensitive));
        // The text table marks the middle branch.
        r = run({"frf", "example:carrella-qzs", "--method", "hb", "--harmonics", "3"});
        VERIFY_RUN(r, 0);
        QVERIFY(r.out.contains("UNSTABLE"));
        QVERIFY(r.out.contains("3 harmonics"));
        r = run({"frf", "example:carrella-qzs", "--method", "hb", "--harmonics", "0"});
        VERIFY_RUN(r, 2);
        r = run({"frf", "--help"});
        QVERIFY(r.out.contains("isolas") && r.out.contains("not searched for"));
        // Force excitation: every method.
        for (const char* m : {"linear", "time", "hb"}) {
            r = run({"frf", "example:machine-mount", "--method", m, "--json", "--frequencies",
                     "1,2,5,10"});
            VERIFY_RUN(r, 0);
            QVERIFY2(r.out.contains("response_amplitude"), m);
        }
    }

    void freeResponse() {
        QTemporaryDir dir;
        const QString csv = dir.filePath("free.csv");
        Result r = run({"free", "example:driver-seat", "--initial", "0.005", "--csv", csv});
        VERIFY_RUN(r, 0);
        QCOMPARE(firstLine(csv), QString("t_s,q,v"));
        r = run({"free", "example:driver-seat", "--initial", "0.005", "--duration", "5", "--json"});
        VERIFY_RUN(r, 0);
        const QJsonObject o = r.json();
        QVERIFY2(std::abs(o["period_s"].toDouble() - 1.0) < 0.02, qPrintable(r.out.left(200)));
        QVERIFY(o["t"].toArray().size() == o["q"].toArray().size());
        QVERIFY(o["log_decrement"].toDouble() > 0);
    }

    void sweepCsvAndJson() {
        QTemporaryDir dir;
        const QString csv = dir.filePath("sweep.csv");
        Result r = run({"sweep", "example:driver-seat", "--param", "added[0].stiffness", "--from",
                        "0", "--to", "3000", "--steps", "4", "--frf", "--csv", csv});
        VERIFY_RUN(r, 0);
        QCOMPARE(firstLine(csv), QString("added[0].stiffness,fn_hz,stiffness,stable,"
                                         "peak_frequency_hz,peak_transmissibility"));
        r = run({"sweep", "example:driver-seat", "--param", "added[0].stiffness", "--from", "0",
                 "--to", "2000", "--steps", "5", "--json"});
        VERIFY_RUN(r, 0);
        const QJsonArray pts = r.json()["points"].toArray();
        QCOMPARE(pts.size(), 5);
        // 0 N/m is not a valid oblique spring: reported, not fatal.
        QVERIFY(!pts[0].toObject()["ok"].toBool());
        QVERIFY(pts[0].toObject()["fn_hz"].isNull());
        QVERIFY(!pts[0].toObject()["reason"].toString().isEmpty());
        QVERIFY(std::abs(pts[4].toObject()["fn_hz"].toDouble() - 1.00) < 0.005);
        QVERIFY(!r.out.contains("nan", Qt::CaseInsensitive));
    }

    void solveFindsTheValue() {
        Result r = run({"solve", "example:driver-seat", "--param", "added[0].stiffness",
                        "--target-fn", "1.0", "--bracket", "1000,3000", "--json"});
        VERIFY_RUN(r, 0);
        const double v = r.json()["value"].toDouble();
        QVERIFY2(std::abs(v - 2000) < 20, qPrintable(r.out));
        r = run({"solve", "example:driver-seat", "--param", "added[0].stiffness", "--target-fn",
                 "50", "--json"});
        VERIFY_RUN(r, 1);
        QVERIFY(r.json()["value"].isNull());
        QCOMPARE(r.json()["status"].toString(), QString("failed"));
        QVERIFY(!r.json()["reason"].toString().isEmpty());
    }

    void loadSensitivityCsv() {
        QTemporaryDir dir;
        const QString csv = dir.filePath("load.csv");
        Result r = run({"load-sensitivity", "example:driver-seat", "--from", "60", "--to", "100",
                        "--steps", "5", "--csv", csv});
        VERIFY_RUN(r, 0);
        QCOMPARE(firstLine(csv), QString("mass_kg,fn_none_hz,fn_continuous_hz,fn_ratchet_hz,"
                                         "q_none,q_continuous,q_ratchet"));
        r = run({"load-sensitivity", "example:driver-seat", "--from", "60", "--to", "100",
                 "--steps", "5", "--json"});
        VERIFY_RUN(r, 0);
        QCOMPARE(r.json()["points"].toArray().size(), 5);
    }

    void statusesAreSpelledOnce() {
        // Each status has one snake_case spelling in JSON (core/analysis/Status.hpp).
        Result r = run({"frf", data("unstable.isolab"), "--json"});
        VERIFY_RUN(r, 1);
        QCOMPARE(r.json()["status"].toString(), QString("unstable"));
        r = run({"sweep", data("unstable.isolab"), "--param", "payload.mass", "--from", "1",
                 "--to", "2", "--steps", "2", "--json"});
        VERIFY_RUN(r, 1);
        QCOMPARE(r.json()["status"].toString(), QString("no_stable_point"));
        QVERIFY(!r.json()["reason"].toString().isEmpty());
    }

    void columnNamesAgreeAcrossOutputs() {
        // One column declaration per command: the JSON key, the CSV header and the table header
        // are the same word (they used to drift: peak_hz, peak_T, mass).
        QTemporaryDir dir;
        const QStringList sweep{"sweep", "example:driver-seat", "--param", "added[0].stiffness",
                                "--from", "1500", "--to", "2500", "--steps", "3", "--frf"};
        Result r = run(sweep + QStringList{"--json"});
        VERIFY_RUN(r, 0);
        const QJsonObject p0 = r.json()["points"].toArray()[0].toObject();
        r = run(sweep);
        VERIFY_RUN(r, 0);
        const QString tableHeader = r.out.section('\n', 0, 0);
        for (const char* key : {"fn_hz", "stiffness", "stable", "peak_frequency_hz",
                                "peak_transmissibility"}) {
            QVERIFY2(p0.contains(key), key);
            QVERIFY2(tableHeader.split(' ', Qt::SkipEmptyParts).contains(key),
                     qPrintable(tableHeader));
        }
        const QStringList load{"load-sensitivity", "example:driver-seat", "--from", "60", "--to",
                               "100", "--steps", "3"};
        r = run(load + QStringList{"--json"});
        VERIFY_RUN(r, 0);
        const QJsonObject l0 = r.json()["points"].toArray()[0].toObject();
        QCOMPARE(l0["mass_kg"].toDouble(), 60.0);
        QVERIFY(!l0.contains("mass"));
        r = run(load);
        VERIFY_RUN(r, 0);
        const QString loadHeader = r.out.section('\n', 2, 2); // after "ratchet step: …" and a blank
        for (const QString& key : l0.keys())
            QVERIFY2(loadHeader.split(' ', Qt::SkipEmptyParts).contains(key), qPrintable(loadHeader));
    }

    void textTablesHeadLikeTheCsv_data() {
        QTest::addColumn<QStringList>("args");
        QTest::newRow("frf time both")
            << QStringList{"frf", "example:driver-seat", "--method", "time", "--frequencies", "0.5,1,2"};
        QTest::newRow("frf hb")
            << QStringList{"frf", "example:carrella-qzs", "--method", "hb", "--harmonics", "3"};
        QTest::newRow("frf linear") << QStringList{"frf", "example:driver-seat"};
        QTest::newRow("free")
            << QStringList{"free", "example:driver-seat", "--initial", "0.005", "--duration", "2"};
        QTest::newRow("load-sensitivity") << QStringList{"load-sensitivity", "example:driver-seat",
                                                         "--from", "60", "--to", "100", "--steps", "3"};
    }
    void textTablesHeadLikeTheCsv() {
        // One declaration per column: the text table is headed by the CSV's words (frf's text
        // said T_up / T_down and "stability" where the CSV says transmissibility_up, stable).
        QFETCH(QStringList, args);
        const Result csv = run(args + QStringList{"--csv", "-"});
        VERIFY_RUN(csv, 0);
        const QStringList csvHeader = csv.out.section('\n', 0, 0).split(',');
        const Result text = run(args);
        VERIFY_RUN(text, 0);
        bool found = false;
        for (const QString& line : text.out.split('\n'))
            found = found || line.split(' ', Qt::SkipEmptyParts) == csvHeader;
        QVERIFY2(found, qPrintable(csvHeader.join(',') + "\n" + text.out.left(1500)));
    }

    void textTablesShowUnitsUnderTheHeader() {
        // The unit line follows the header, each unit right-aligned under its column; units along
        // q follow the coordinate (lacoste is a rotation).
        const auto unitsOf = [](const QString& out, const QString& firstKey) {
            const QStringList lines = out.split('\n');
            QMap<QString, QString> units;
            for (qsizetype i = 0; i + 1 < lines.size(); ++i) {
                if (!lines[i].split(' ', Qt::SkipEmptyParts).startsWith(firstKey))
                    continue;
                const QString& header = lines[i];
                const QString& under = lines[i + 1];
                // Right-aligned: a column's header and unit end at the same character.
                for (qsizetype end = 0; end < header.size(); ++end) {
                    if (header[end] == ' ' || (end + 1 < header.size() && header[end + 1] != ' '))
                        continue;
                    const qsizetype start = header.lastIndexOf(' ', end) + 1;
                    const QString key = header.mid(start, end - start + 1);
                    const qsizetype uStart = under.lastIndexOf(' ', end) + 1;
                    units[key] = end < under.size() && under[end] != ' '
                                     ? under.mid(uStart, end - uStart + 1)
                                     : QString();
                }
                break;
            }
            return units;
        };
        Result r = run({"sweep", "example:driver-seat", "--param", "added[0].stiffness", "--from",
                        "1500", "--to", "2500", "--steps", "3", "--frf"});
        VERIFY_RUN(r, 0);
        auto u = unitsOf(r.out, "added[0].stiffness");
        QCOMPARE(u.value("added[0].stiffness"), QString("N/m"));
        QCOMPARE(u.value("fn_hz"), QString("Hz"));
        QCOMPARE(u.value("stiffness"), QString("N/m"));
        QCOMPARE(u.value("peak_frequency_hz"), QString("Hz"));
        QVERIFY(u.contains("stable") && u.value("stable").isEmpty());
        r = run({"sweep", "example:lacoste", "--param", "payload.mass", "--from", "1", "--to", "2",
                 "--steps", "2"});
        QVERIFY2(r.code == 0 || r.code == 1, qPrintable(r.err));
        u = unitsOf(r.out, "payload.mass");
        QCOMPARE(u.value("payload.mass"), QString("kg"));
        QCOMPARE(u.value("stiffness"), QString("N·m/rad"));
        r = run({"analyze", "example:lacoste"});
        VERIFY_RUN(r, 0);
        u = unitsOf(r.out, "q");
        QCOMPARE(u.value("q"), QString("rad"));
        QCOMPARE(u.value("stiffness"), QString("N·m/rad"));
        r = run({"free", "example:driver-seat", "--initial", "0.005", "--duration", "2"});
        VERIFY_RUN(r, 0);
        u = unitsOf(r.out, "t_s");
        QCOMPARE(u.value("t_s"), QString("s"));
        QCOMPARE(u.value("q"), QString("m"));
        QCOMPARE(u.value("v"), QString("m/s"));
        // The CSV keeps one header line: the next line is numbers.
        r = run({"free", "example:driver-seat", "--initial", "0.005", "--duration", "2", "--csv", "-"});
        VERIFY_RUN(r, 0);
        bool number = false;
        r.out.section('\n', 1, 1).section(',', 0, 0).toDouble(&number);
        QVERIFY(number);
    }

    void helpPerCommand() {
        for (const char* c : {"analyze", "frf", "free", "sweep", "solve", "load-sensitivity",
                              "validate", "examples"}) {
            const Result r = run({c, "--help"});
            VERIFY_RUN(r, 0);
            QVERIFY2(r.out.startsWith(QString("usage: isolab ") + c), c);
        }
    }
};

QTEST_GUILESS_MAIN(TestCliCommands)
#include "test_cli_commands.moc"
