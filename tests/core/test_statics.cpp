// Statics against closed forms: driver seat, bistable oblique springs (equilibria and barrier),
// exact QZS quartic well, tangent root, ideal LaCoste, Taylor coefficients, QZS band.
#include "analysis/Statics.hpp"
#include "support/Designs.h"

#include <QtTest>

#include <cmath>
#include <numbers>

using namespace isolab;
using test::driverSeat;
using test::near;

namespace {
constexpr double pi = std::numbers::pi;

Design horizontal(double k) {
    Design d;
    d.payload.mass = 10;
    d.payload.orientation = Orientation::Horizontal;
    ElementData s = defaultElement("linear_spring");
    s.numbers["stiffness"] = k;
    s.numbers["preload"] = 0;
    s.balance.clear();
    d.original.push_back(s);
    d.range = {-0.05, 0.05};
    return d;
}

ElementData polynomial(double k1, double k2, double k3, double k5 = 0) {
    ElementData p = defaultElement("polynomial");
    p.numbers["k1"] = k1;
    p.numbers["k2"] = k2;
    p.numbers["k3"] = k3;
    p.numbers["k5"] = k5;
    return p;
}

/// Strong oblique springs: K(0) = 1000 + 2·2000·(1 − 0.15/0.1) = −1000, stable branches at
/// √(q² + a²) = L0/1.25 = 0.12, i.e. q = ±√0.0044.
Design bistable() {
    Design d = horizontal(1000);
    ElementData o = defaultElement("oblique_springs");
    o.numbers = {{"count", 2}, {"stiffness", 2000}, {"free_length", 0.15}, {"span", 0.1}};
    d.added.push_back(o);
    d.range = {-0.1, 0.1};
    d.operatingPoint = 0.05;
    return d;
}
} // namespace

class TestStatics : public QObject {
    Q_OBJECT
private slots:
    void driverSeat_fnLoweredFrom1p7To1p0() {
        const Design d = driverSeat();
        const Model m = Model::build(d);
        const StaticResult s = analyzeStatics(m);
        QVERIFY(s.operatingPoint.has_value());
        QVERIFY(std::abs(s.operatingPoint->q) < 1e-12);
        const double k = 9128 + 2 * 2000 * (1 - 0.15 / 0.0602);
        const double fn = std::sqrt(k / 80) / (2 * pi);
        QVERIFY(near(s.operatingPoint->fnHz, fn, 1e-9));
        QVERIFY(std::abs(fn - 1.00) < 0.01);
        QCOMPARE(s.stability, StabilityClass::Stable);
        QCOMPARE(s.equilibria.size(), std::size_t(1));
        QVERIFY(!s.qzsBand); // K = 3161 N/m is above 10 % of 9128 N/m

        std::string why;
        const auto orig = originalAlone(d, &why);
        QVERIFY(orig.has_value());
        QVERIFY(near(orig->fnHz, std::sqrt(9128.0 / 80) / (2 * pi), 1e-9));
        QVERIFY(std::abs(orig->fnHz - 1.70) < 0.005);
    }

    void bistable_twoStableOneUnstable_andBarrier() {
        const Model m = Model::build(bistable());
        const StaticResult s = analyzeStatics(m);
        QCOMPARE(s.equilibria.size(), std::size_t(3));
        const double qs = std::sqrt(0.0044);
        QVERIFY(near(s.equilibria[0].q, -qs, 1e-12));
        QVERIFY(std::abs(s.equilibria[1].q) < 1e-14);
        QVERIFY(near(s.equilibria[2].q, qs, 1e-12));
        QVERIFY(s.equilibria[0].stable && s.equilibria[2].stable);
        QVERIFY(!s.equilibria[1].stable && !s.equilibria[1].neutral);
        QVERIFY(near(s.equilibria[1].stiffness, -1000, 1e-12));
        QCOMPARE(s.stability, StabilityClass::Bistable);
        QCOMPARE(QString(toString(s.stability)), QString("bistable"));
        QVERIFY(s.operatingPoint && near(s.operatingPoint->q, qs, 1e-12));
        // Stiffness at the stable branch: k + n k_o (1 − L0 a²/r³), r = 0.12.
        const double kop = 1000 + 4000 * (1 - 0.15 * 0.01 / std::pow(0.12, 3));
        QVERIFY(near(s.operatingPoint->stiffness, kop, 1e-10));
        // Barrier: the saddle at 0. U(0) − U(q*) = 2000·0.05² − (2.2 + 2000·0.03²) = 1 J.
        QVERIFY(s.well.has_value());
        QVERIFY(near(s.well->depthJ, 1.0, 1e-10));
        QVERIFY(std::abs(s.well->barrierQ) < 1e-14);
        QVERIFY(!s.well->barrierIsRangeEnd);
        // The escape amplitude's upper turning point has the saddle's energy.
        const double qe = s.operatingPoint->q + s.well->escapeAmplitude;
        QVERIFY(qe > qs && qe < 0.1);
        QVERIFY(std::abs(m.energy(Group::Total, qe) - m.energy(Group::Total, 0.0)) < 1e-12);
    }

    void exactQuarticWell_stableNeutralFnZero() {
        Design d = horizontal(1000);
        d.added.push_back(polynomial(-1000, 0, 1e5));
        const Model m = Model::build(d);
        const StaticResult s = analyzeStatics(m);
        QCOMPARE(s.equilibria.size(), std::size_t(1));
        QVERIFY(s.equilibria[0].stable);
        QVERIFY(s.equilibria[0].neutral);
        QVERIFY(s.operatingPoint.has_value());
        QCOMPARE(s.operatingPoint->fnHz, 0.0);
        QCOMPARE(s.stability, StabilityClass::Neutral);
        // QZS band: 3·k3·q² < 0.1·1000.
        QVERIFY(s.qzsBand.has_value());
        const double edge = std::sqrt(100 / 3e5);
        QVERIFY(near(s.qzsBand->hi, edge, 1e-12));
        QVERIFY(near(s.qzsBand->lo, -edge, 1e-12));
        QVERIFY(s.taylor && near(s.taylor->k3, 1e5, 1e-12) && std::abs(s.taylor->k1) < 1e-9);
    }

    void qzsBandEdgesOnAnyGrid() {
        // K = 10 + 2000 q + 3e5 q² (k1 = 1000 − 990, k2 = 1000, k3 = 1e5): the band K < 100 is
        // the interval between the roots of 3e5 q² + 2000 q − 90, on the default scan (q = 0 a
        // grid point) and on curves of 1000 points (the op between two grid points).
        Design d = horizontal(1000);
        d.added.push_back(polynomial(-990, 1000, 1e5));
        const Model m = Model::build(d);
        const double root = std::sqrt(2000.0 * 2000.0 + 4 * 3e5 * 90);
        const double hi = (-2000 + root) / 6e5, lo = (-2000 - root) / 6e5;
        for (const StaticResult& s : {analyzeStatics(m), analyzeStatics(m, computeCurves(m, 1000))}) {
            QVERIFY(s.operatingPoint && std::abs(s.operatingPoint->q) < 1e-15);
            QVERIFY(s.qzsBand.has_value());
            QVERIFY2(near(s.qzsBand->hi, hi, 1e-12) && near(s.qzsBand->lo, lo, 1e-12),
                     qPrintable(QString("%1 %2").arg(s.qzsBand->lo, 0, 'g', 17).arg(s.qzsBand->hi, 0, 'g', 17)));
        }
        // K = 10 + 30 q² < 100 for |q| < √3: the band is the whole range.
        Design wide = horizontal(1000);
        wide.added.push_back(polynomial(-990, 0, 10));
        const StaticResult w = analyzeStatics(Model::build(wide));
        QVERIFY(w.qzsBand && w.qzsBand->lo == -0.05 && w.qzsBand->hi == 0.05);
    }

    void negativeQuarticWell_unstable() {
        Design d = horizontal(1000);
        d.added.push_back(polynomial(-1000, 0, -1e5));
        const StaticResult s = analyzeStatics(Model::build(d));
        QCOMPARE(s.equilibria.size(), std::size_t(1));
        QVERIFY(!s.equilibria[0].stable && s.equilibria[0].neutral);
        QVERIFY(!s.operatingPoint);
        QVERIFY(!s.operatingPointReason.empty());
    }

    void tangentRoot_isAnInflection() {
        // F = k2 q² touches zero at q = 0 without changing sign; 0 is not a scan sample here.
        Design d = horizontal(1000);
        d.original[0] = polynomial(0, 1e4, 0);
        d.range = {-0.05, 0.07};
        const StaticResult s = analyzeStatics(Model::build(d));
        QCOMPARE(s.equilibria.size(), std::size_t(1));
        QVERIFY(std::abs(s.equilibria[0].q) < 1e-9);
        QVERIFY(s.equilibria[0].neutral);
        QVERIFY(!s.equilibria[0].stable);
        QVERIFY(QString::fromStdString(s.equilibria[0].reason).contains("inflection"));
        QVERIFY(!s.operatingPoint);
        QCOMPARE(s.stability, StabilityClass::Unstable);
    }

    void closeRootPair_insideOneScanInterval() {
        // F = k1 (q − q1)(q − q2) with q1, q2 only 1e-5 apart: a sign change is not seen by
        // the 400-interval scan, the extremum test catches it.
        const double q1 = 0.01, q2 = 0.01001, c = 1e6;
        // U' = c(q² − (q1+q2) q + q1 q2) - polynomial has no constant force term, so add a
        // linear spring with a preload: U = -P q.
        Design d = horizontal(0);
        d.original[0].numbers["stiffness"] = 0;
        d.original[0].numbers["preload"] = -c * q1 * q2;
        d.original.push_back(polynomial(-c * (q1 + q2), c, 0));
        const StaticResult s = analyzeStatics(Model::build(d));
        QCOMPARE(s.equilibria.size(), std::size_t(2));
        QVERIFY(near(s.equilibria[0].q, q1, 1e-9));
        QVERIFY(near(s.equilibria[1].q, q2, 1e-9));
        QVERIFY(!s.equilibria[0].stable && s.equilibria[1].stable);
    }

    void onlyUnstable_nullOperatingPointWithReason() {
        Design d = horizontal(100);
        d.added.push_back(polynomial(-300, 0, 0));
        const StaticResult s = analyzeStatics(Model::build(d));
        QCOMPARE(s.equilibria.size(), std::size_t(1));
        QVERIFY(!s.equilibria[0].stable);
        QVERIFY(!s.operatingPoint);
        QVERIFY(QString::fromStdString(s.operatingPointReason).contains("no stable equilibrium"));
        QVERIFY(!s.well && !s.qzsBand && !s.taylor);
        QCOMPARE(s.stability, StabilityClass::Unstable);
    }

    void taylorCoefficients_matchPolynomial() {
        Design d = horizontal(0);
        d.original[0] = polynomial(1200, 3.4e4, 5.6e6, 7e9);
        const StaticResult s = analyzeStatics(Model::build(d));
        QVERIFY(s.taylor.has_value());
        QVERIFY(near(s.taylor->k1, 1200, 1e-12));
        QVERIFY(near(s.taylor->k2, 3.4e4, 1e-12));
        QVERIFY(near(s.taylor->k3, 5.6e6, 1e-12));

        // About a shifted operating point: F(q0 + z) expanded by hand.
        Design v = horizontal(0);
        v.original[0] = polynomial(1200, 3.4e4, 5.6e6);
        v.original[0].center = 0.01;
        const StaticResult sv = analyzeStatics(Model::build(v));
        QVERIFY(sv.operatingPoint && near(sv.operatingPoint->q, 0.01, 1e-12));
        QVERIFY(near(sv.taylor->k2, 3.4e4, 1e-12));
    }

    void idealLaCoste_indifferentInterval() {
        Design d;
        d.payload.mass = 2;
        d.payload.coordinate = Coordinate::Rotation;
        d.payload.arm = 0.3;
        d.gravity = 9.81;
        ElementData z = defaultElement("zero_length_spring");
        const double a = 0.2, b = 0.25;
        z.numbers["free_length"] = 0;
        z.numbers["anchor_tilt"] = 0;
        z.numbers["anchor_radius"] = a;
        z.numbers["attach_radius"] = b;
        z.numbers["stiffness"] = 2 * 9.81 * 0.3 / (a * b);
        d.original.push_back(z);
        d.range = {-0.5, 0.5};
        d.operatingPoint = 0.1;
        const StaticResult s = analyzeStatics(Model::build(d));
        QCOMPARE(s.equilibria.size(), std::size_t(1));
        const Equilibrium& e = s.equilibria[0];
        QVERIFY(e.interval.has_value());
        QVERIFY(e.neutral && !e.stable);
        QVERIFY(!e.reason.empty());
        QVERIFY(near(e.q, 0.1, 1e-12));
        QVERIFY((*e.interval)[0] <= -0.49 && (*e.interval)[1] >= 0.49);
        QVERIFY(!s.operatingPoint);
        QCOMPARE(s.operatingPointReason, e.reason);
    }

    void curvesOverload_sameResult() {
        const Model m = Model::build(bistable());
        const StaticResult a = analyzeStatics(m);
        const StaticResult b = analyzeStatics(m, computeCurves(m, 1001));
        QCOMPARE(a.equilibria.size(), b.equilibria.size());
        for (std::size_t i = 0; i < a.equilibria.size(); ++i)
            QVERIFY(std::abs(a.equilibria[i].q - b.equilibria[i].q) < 1e-14);
        QVERIFY(a.well && b.well && std::abs(a.well->depthJ - b.well->depthJ) < 1e-12);
        // Too coarse curves: scanned afresh, same answer.
        const StaticResult c = analyzeStatics(m, computeCurves(m, 11));
        QCOMPARE(c.equilibria.size(), a.equilibria.size());
    }

    void seriesInternalNodeUnstable() {
        // Spring 300 N/m in series with −500 N/m: the chain's stiffness 300·(−500)/(−200) =
        // 750 N/m looks stable, but the massless node between them has ka + kb = −200 < 0.
        Design d = horizontal(0);
        ElementData ser = defaultElement("series");
        ser.children = {defaultElement("linear_spring"), polynomial(-500, 0, 0)};
        ser.children[0].numbers = {{"stiffness", 300}, {"preload", 0}};
        ser.children[0].balance.clear();
        d.original[0] = ser;
        const Model m = Model::build(d);
        const StaticResult s = analyzeStatics(m);
        QCOMPARE(s.equilibria.size(), std::size_t(1));
        QVERIFY(near(s.equilibria[0].stiffness, 750, 1e-9));
        QVERIFY(!s.equilibria[0].stable);
        QVERIFY(!s.equilibria[0].reason.empty());
        QVERIFY(!s.operatingPoint);
        // The same chain with a stable node (+500 N/m): stable, K = 300·500/800.
        d.original[0].children[1] = polynomial(500, 0, 0);
        const StaticResult t = analyzeStatics(Model::build(d));
        QVERIFY(t.operatingPoint && near(t.operatingPoint->stiffness, 187.5, 1e-9));
    }

    void curves_totalIsTheSum() {
        const Model m = Model::build(driverSeat());
        const Curves c = computeCurves(m, 101);
        QCOMPARE(c.total.q.size(), std::size_t(101));
        QCOMPARE(c.total.q.front(), -0.06);
        QCOMPARE(c.total.q.back(), 0.06);
        for (std::size_t i = 0; i < 101; i += 10) {
            const PointValue t = m.eval(Group::Total, c.total.q[i]);
            QVERIFY(near(c.total.K[i], t.K, 1e-12, 1e-9));
            QVERIFY(near(c.total.F[i], t.F, 1e-12, 1e-9));
            QVERIFY(near(c.original.U[i] + c.added.U[i], c.total.U[i], 0, 1e-12));
        }
    }
};

QTEST_APPLESS_MAIN(TestStatics)
#include "test_statics.moc"
