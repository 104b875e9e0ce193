// isolab optimize through the built executable: the JSON keys and the answer of `solve` on the
// driver seat, the text table, an infeasible problem (exit 1, status infeasible, the
// least-violated point), bad usage (exit 2 naming the bad argument), --help.
#include "support/IsolabRun.h"

#include <QJsonArray>
#include <QJsonObject>
#include <QtTest>

#include <cmath>

using isolab::test::runIsolab;

class TestCliOptimize : public QObject {
    Q_OBJECT
private slots:
    void json_matchesSolve() {
        const auto r =
            runIsolab({"optimize", "example:driver-seat", "--vary", "added[0].stiffness=1000:3000",
                       "--objective", "fn", "--constraint", "fn>=0.8", "--json"});
        QCOMPARE(r.code, 0);
        const QJsonObject o = r.json();
        QCOMPARE(o.value("status").toString(), QString("ok"));
        const auto s = runIsolab({"solve", "example:driver-seat", "--param", "added[0].stiffness",
                                  "--target-fn", "0.8", "--json"});
        QCOMPARE(s.code, 0);
        const double want = s.json().value("value").toDouble();
        const double got = o.value("values").toObject().value("added[0].stiffness").toDouble();
        QVERIFY2(std::abs(got - want) <= 1e-6 * want,
                 qPrintable(QString("%1 vs %2").arg(got).arg(want)));
        QVERIFY(std::abs(o.value("objective").toDouble() - 0.8) < 1e-7);
        QVERIFY(o.value("evaluations").toInt() > 0);
        const QJsonArray c = o.value("constraints").toArray();
        QCOMPARE(c.size(), 1);
        QCOMPARE(c[0].toObject().value("text").toString(), QString("fn>=0.8"));
        QVERIFY(c[0].toObject().value("satisfied").toBool());
        QVERIFY(c[0].toObject().contains("value"));
    }

    void text_table() {
        const auto r = runIsolab({"optimize", "example:carrella-qzs", "--vary",
                                  "damping.viscous=5:50", "--objective", "peak_t", "--constraint",
                                  "stroke<=0.02", "--constraint", "stable"});
        QCOMPARE(r.code, 0);
        QVERIFY(r.out.contains("status: ok"));
        QVERIFY(r.out.contains("damping.viscous (N·s/m)"));
        QVERIFY(r.out.contains("stroke<=0.02"));
        QVERIFY(r.out.contains("objective peak_t"));
        // More damping lowers the peak of this QZS isolator: the optimum is the upper bound.
        QVERIFY(r.out.contains(QRegularExpression("damping.viscous \\(N·s/m\\)\\s+10\\s+50\\s")));
    }

    void infeasible_exit1() {
        const auto r =
            runIsolab({"optimize", "example:driver-seat", "--vary", "added[0].stiffness=1000:3000",
                       "--objective", "fn", "--constraint", "fn>=2", "--json"});
        QCOMPARE(r.code, 1);
        const QJsonObject o = r.json();
        QCOMPARE(o.value("status").toString(), QString("infeasible"));
        QVERIFY(!o.value("reason").toString().isEmpty());
        // The least violated point: the stiffest seat (fn is largest at the lower bound).
        QVERIFY(std::abs(o.value("values").toObject().value("added[0].stiffness").toDouble() -
                         1000) < 1e-3);
        QVERIFY(!o.value("constraints").toArray()[0].toObject().value("satisfied").toBool());
        QVERIFY(r.err.contains("infeasible"));
    }

    void badUsage_exit2() {
        const QStringList base{"optimize", "example:driver-seat"};
        struct Case {
            QStringList args;
            QString names;
        };
        const QList<Case> cases{
            {{"--vary", "added[9].stiffness=1:2", "--objective", "fn"}, "added[9].stiffness"},
            {{"--vary", "added[0].stiffness=3:2", "--objective", "fn"}, "LO must be below HI"},
            {{"--vary", "added[0].stiffness", "--objective", "fn"}, "PATH=LO:HI"},
            {{"--vary", "added[0].stiffness=a:2", "--objective", "fn"}, "numbers"},
            {{"--vary", "added[0].stiffness=1:2", "--objective", "fx"}, "--objective"},
            {{"--vary", "added[0].stiffness=1:2", "--objective", "fn", "--constraint", "fn>x"},
             "--constraint"},
            {{"--vary", "added[0].stiffness=1:2", "--objective", "seat"}, "random"},
            {{"--objective", "fn"}, "--vary"},
            {{"--vary", "added[0].stiffness=1:2"}, "--objective"},
            {{"--vary", "added[0].stiffness=1:2", "--vary", "added[0].stiffness=1:3", "--objective",
              "fn"},
             "twice"},
            {{"--vary", "added[0].stiffness=1:2", "--objective", "fn", "--max-evaluations", "0"},
             "--max-evaluations"},
        };
        for (const Case& c : cases) {
            QStringList args = base + c.args;
            if (c.names == "random") // driver-seat has a random excitation: use one without
                args[1] = "example:carrella-qzs";
            const auto r = runIsolab(args);
            QVERIFY2(r.code == 2, qPrintable(args.join(' ') + " → " + QString::number(r.code)));
            QVERIFY2(r.err.contains(c.names), qPrintable(r.err));
        }
    }

    void help() {
        const auto r = runIsolab({"optimize", "--help"});
        QCOMPARE(r.code, 0);
        for (const char* w : {"--vary PATH=LO:HI", "[--vary …]", "peak_t", "t_at:F", "seat",
                              "load:M1..M2:fn<=F", "stroke<=M", "qzs_band>=M", "--json"})
            QVERIFY2(r.out.contains(QString::fromUtf8(w)), w);
        QVERIFY(!r.out.contains("SPEC"));
        const auto all = runIsolab({"--help"});
        QVERIFY(all.out.contains("isolab optimize FILE --vary PATH=LO:HI [--vary …]"));
    }
};

QTEST_GUILESS_MAIN(TestCliOptimize)
#include "test_cli_optimize.moc"
