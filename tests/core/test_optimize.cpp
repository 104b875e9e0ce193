// Design optimisation against answers known independently: the driver seat's oblique
// stiffness for a target fn (closed form and solve), a two-parameter problem against a
// brute-force grid computed here from the statics, an infeasible problem, the HB-based
// quantities on a linear design (closed-form transmissibility), the load constraint (closed
// form), bad input, cancellation.
#include "analysis/Comfort.hpp"
#include "analysis/Optimize.hpp"
#include "analysis/Studies.hpp"
#include "model/ParamPath.hpp"
#include "support/Designs.h"

#include <QtTest>

#include <atomic>
#include <cmath>
#include <numbers>

using namespace isolab;

namespace {
constexpr double pi = std::numbers::pi;
double rel(double a, double b) {
    return test::relErr(a, b);
}
/// The driver seat's stiffness at the centre: 9128 + 2 k_o (1 − L0/a).
double seatK(double ko, double span = 0.0602) {
    return 9128 + 2 * ko * (1 - 0.15 / span);
}

OptimizeProblem fnProblem(double lo, double hi, double fnMin) {
    OptimizeProblem p;
    p.parameters = {{"added[0].stiffness", lo, hi}};
    p.objective = parseObjective("fn");
    p.constraints = {parseConstraint("fn>=" + std::to_string(fnMin))};
    return p;
}

/// Base-excitation transmissibility of a linear oscillator at frequency ratio r.
double linearT(double r, double zeta) {
    const double a = 1 + std::pow(2 * zeta * r, 2);
    return std::sqrt(a / (std::pow(1 - r * r, 2) + std::pow(2 * zeta * r, 2)));
}
} // namespace

class TestOptimize : public QObject {
    Q_OBJECT
private slots:
    void minFn_matchesSolveAndClosedForm() {
        const Design d = test::driverSeat(2000, 60);
        const OptimizeResult r = optimizeDesign(d, fnProblem(1000, 3000, 0.8));
        QVERIFY2(r.status == Status::Ok, r.reason.c_str());
        QCOMPARE(r.values.size(), std::size_t(1));
        const SolveResult s = solveForFn(d, "added[0].stiffness", 0.8);
        QVERIFY2(s.ok, s.reason.c_str());
        QVERIFY2(rel(r.values[0], s.value) < 1e-6, qPrintable(QString("optimum %1, solve %2")
                                                                  .arg(r.values[0], 0, 'g', 12)
                                                                  .arg(s.value, 0, 'g', 12)));
        // Closed form: fn = √(K/m)/2π = 0.8 Hz.
        const double ko = (80 * std::pow(2 * pi * 0.8, 2) - 9128) / (2 * (1 - 0.15 / 0.0602));
        QVERIFY(rel(r.values[0], ko) < 1e-6);
        QVERIFY(r.atOptimum.feasible && r.atOptimum.constraints[0].satisfied);
        QVERIFY(rel(*r.atOptimum.objective, 0.8) < 1e-8);
        QVERIFY(r.evaluations > 0 && r.evaluations <= 400);
        // The start (k = 2000: 1.0 Hz) is reported too.
        QVERIFY(rel(*r.atStart.objective, std::sqrt(seatK(2000) / 80) / (2 * pi)) < 1e-9);
    }

    void twoParameters_againstGrid() {
        // Lowest SEAT % on the example's bus-floor spectrum over the oblique stiffness and the
        // damping, keeping fn at least 0.8 Hz: softer is better until the constraint, and the
        // damping trades the resonance against the isolation above it.
        Design d = test::driverSeat(2000, 60);
        RandomExcitation rx;
        rx.psd = {{0.5, 0.001}, {1, 0.008},  {2, 0.06},    {4, 0.06},   {8, 0.02},
                  {12, 0.04},   {20, 0.008}, {50, 0.0005}, {80, 0.0002}};
        d.excitation.random = rx;
        OptimizeProblem p;
        const double kLo = 1000, kHi = 3000, cLo = 20, cHi = 600;
        p.parameters = {{"added[0].stiffness", kLo, kHi}, {"damping.viscous", cLo, cHi}};
        p.objective = parseObjective("seat");
        p.constraints = {parseConstraint("fn>=0.8")};
        const OptimizeResult r = optimizeDesign(d, p);
        QVERIFY2(r.status == Status::Ok, r.reason.c_str());

        // Brute force here, straight from the statics and the linear comfort figures.
        const int n = 41;
        const double dk = (kHi - kLo) / (n - 1), dc = (cHi - cLo) / (n - 1);
        auto seat = [&](double k, double c, bool* feasible) {
            Design g = d;
            setParameter(g, "added[0].stiffness", k);
            setParameter(g, "damping.viscous", c);
            const Model m = Model::build(g);
            const StaticResult s = analyzeStatics(m);
            *feasible = s.operatingPoint && s.operatingPoint->fnHz >= 0.8;
            return *feasible ? linearComfort(m, s, Weighting::Wk).seatPercent : 1e9;
        };
        double best = 1e9, bestK = 0, bestC = 0;
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j) {
                bool ok = false;
                const double v = seat(kLo + dk * i, cLo + dc * j, &ok);
                if (ok && v < best) {
                    best = v;
                    bestK = kLo + dk * i;
                    bestC = cLo + dc * j;
                }
            }
        QVERIFY(best < 1e9);
        // The optimum is feasible by the same independent check (to the search's tolerance),
        // no worse than the best grid point, and near it (within two grid cells).
        bool ok = false;
        Design o = applyOptimum(d, p, r);
        const StaticResult so = analyzeStatics(Model::build(o));
        QVERIFY(so.operatingPoint && so.operatingPoint->fnHz >= 0.8 * (1 - 1e-7));
        const double at = seat(r.values[0], std::min(r.values[1], cHi), &ok);
        QVERIFY(rel(at, *r.atOptimum.objective) < 1e-9 || !ok);
        QVERIFY2(
            *r.atOptimum.objective <= best * (1 + 1e-9),
            qPrintable(QString("optimum %1 %, grid %2 %").arg(*r.atOptimum.objective).arg(best)));
        QVERIFY2(std::abs(r.values[0] - bestK) <= 2 * dk && std::abs(r.values[1] - bestC) <= 2 * dc,
                 qPrintable(QString("optimum %1, %2; grid %3, %4")
                                .arg(r.values[0])
                                .arg(r.values[1])
                                .arg(bestK)
                                .arg(bestC)));
    }

    void infeasible_returnsLeastViolated() {
        // fn >= 2 Hz cannot be had: fn is at most √(K(1000)/80)/2π = 1.39 Hz, at the lower bound.
        const Design d = test::driverSeat(2000, 60);
        const OptimizeResult r = optimizeDesign(d, fnProblem(1000, 3000, 2.0));
        QCOMPARE(r.status, Status::Infeasible);
        QVERIFY(!r.reason.empty());
        QCOMPARE(r.values.size(), std::size_t(1));
        QVERIFY2(std::abs(r.values[0] - 1000) < 1e-3,
                 qPrintable(QString::number(r.values[0], 'g', 12)));
        const ConstraintValue& c = r.atOptimum.constraints[0];
        QVERIFY(!c.satisfied && !r.atOptimum.feasible);
        const double fnMax = std::sqrt(seatK(1000) / 80) / (2 * pi);
        QVERIFY(c.value && rel(*c.value, fnMax) < 1e-6);
        QVERIFY(std::abs(c.margin - (fnMax - 2.0)) < 1e-6);

        // Oblique springs of 20 … 30 kN/m leave no stable equilibrium in the range at all: the
        // answer says so (never a silent ok, never NaN).
        OptimizeProblem hard = fnProblem(20000, 30000, 0.5);
        hard.constraints.push_back(parseConstraint("stable"));
        const OptimizeResult h = optimizeDesign(d, hard);
        QCOMPARE(h.status, Status::Infeasible);
        QVERIFY(QString::fromStdString(h.reason).contains("stable operating point"));
        QCOMPARE(h.values.size(), std::size_t(1));
        QVERIFY(h.values[0] >= 20000 && h.values[0] <= 30000);
        QVERIFY(!h.atOptimum.evaluated && !h.atOptimum.objective);
        for (const auto& cv : h.atOptimum.constraints)
            QVERIFY(!cv.satisfied && !std::isnan(cv.margin) && !std::isnan(cv.violation));
        // At 4 kN/m the centre is a barrier between two stable wells: bistable, so "stable"
        // fails while fn (of the well nearest the centre) exists.
        const OptEvaluation b = evaluateDesign(test::driverSeat(4000, 60), hard);
        QVERIFY(b.evaluated && !b.feasible);
        QCOMPARE(b.constraints[1].note, std::string("bistable"));
        QVERIFY(!b.constraints[1].satisfied);
    }

    void hbQuantities_linearDesign() {
        // A linear oscillator (ζ = 0.1): the harmonic balance is exact, so peak T and T at F
        // are the closed forms, and the stroke is T·Y… of the relative motion: |Z|/Y = r²/√(…).
        const double zeta = 0.1;
        Design d = test::linearSpringMass(zeta);
        d.excitation.fMin = 0.5;
        d.excitation.fMax = 20;
        d.excitation.points = 400;
        const double fn = std::sqrt(4000.0 / 10) / (2 * pi);
        OptimizeProblem p;
        p.parameters = {{"original[0].stiffness", 3000, 5000}};
        p.objective = parseObjective("peak_t");
        p.constraints = {parseConstraint("stroke<=1")};
        const OptEvaluation e = evaluateDesign(d, p);
        QVERIFY2(e.evaluated, e.reason.c_str());
        const double r2 = (std::sqrt(1 + 8 * zeta * zeta) - 1) / (4 * zeta * zeta);
        // (The branch's peak is a parabola through three points: 1e-4 is its accuracy here.)
        QVERIFY2(rel(*e.objective, linearT(std::sqrt(r2), zeta)) < 1e-4,
                 qPrintable(QString("%1 vs %2")
                                .arg(*e.objective, 0, 'g', 12)
                                .arg(linearT(std::sqrt(r2), zeta), 0, 'g', 12)));
        // Relative stroke |Z|/Y = r²/√((1−r²)² + (2ζr)²): its maximum over the grid range.
        double strokeMax = 0;
        for (int i = 0; i <= 20000; ++i) {
            const double f = 0.5 * std::pow(40.0, i / 20000.0), r = f / fn;
            strokeMax = std::max(
                strokeMax, r * r / std::sqrt(std::pow(1 - r * r, 2) + std::pow(2 * zeta * r, 2)));
        }
        strokeMax *= d.excitation.amplitude;
        QVERIFY(e.constraints[0].value);
        QVERIFY2(rel(*e.constraints[0].value, strokeMax) < 1e-3,
                 qPrintable(QString("%1 vs %2").arg(*e.constraints[0].value).arg(strokeMax)));
        QVERIFY(e.constraints[0].satisfied);
        // T at 7.3 Hz (between grid points) and at 25 Hz (outside the grid: added to it).
        for (double f : {7.3, 25.0}) {
            p.objective = parseObjective("t_at:" + std::to_string(f));
            const OptEvaluation t = evaluateDesign(d, p);
            QVERIFY2(t.evaluated, t.reason.c_str());
            QVERIFY2(rel(*t.objective, linearT(f / fn, zeta)) < 1e-3,
                     qPrintable(QString("%1 vs %2").arg(*t.objective).arg(linearT(f / fn, zeta))));
        }
    }

    void loadConstraint_closedForm() {
        // Continuous re-centring keeps K at the centre value: fn(m) = √(K/m)/2π, largest at
        // the lightest payload.
        Design d = test::driverSeat(2000, 60);
        d.recenter.mode = RecenterMode::Continuous;
        OptimizeProblem p = fnProblem(1000, 3000, 0.5);
        p.constraints = {parseConstraint("load:60..100:fn<=1.1")};
        const OptEvaluation e = evaluateDesign(d, p);
        QVERIFY(e.evaluated && e.constraints[0].value);
        const double fn60 = std::sqrt(seatK(2000) / 60) / (2 * pi);
        QVERIFY(rel(*e.constraints[0].value, fn60) < 1e-9);
        QCOMPARE(e.constraints[0].satisfied, fn60 <= 1.1);
        QVERIFY(std::abs(e.constraints[0].margin - (1.1 - fn60)) < 1e-9);
    }

    void texts_roundTrip_andErrors() {
        for (const char* t : {"fn", "peak_t", "t_at:2.5", "seat"})
            QCOMPARE(toText(parseObjective(t)), std::string(t));
        for (const char* t :
             {"stable", "fn>=0.8", "fn<=1.5", "well_depth>=0.2", "escape_amplitude>=0.005",
              "qzs_band>=0.002", "stroke<=0.01", "load:60..100:fn<=1.2"})
            QCOMPARE(toText(parseConstraint(t)), std::string(t));
        for (const char* t : {"", "fm", "t_at:", "t_at:-1", "t_at:x", "peak"})
            QVERIFY_THROWS_EXCEPTION(OptimizeSpecError, parseObjective(t));
        for (const char* t : {"", "fn>", "fn>=x", "fn>=1e999", "stroke>=1", "load:60:fn<=1",
                              "load:100..60:fn<=1", "load:0..60:fn<=1", "load:60..100:fn>=1"})
            QVERIFY_THROWS_EXCEPTION(OptimizeSpecError, parseConstraint(t));
    }

    void badProblems() {
        const Design d = test::driverSeat();
        OptimizeProblem p = fnProblem(1000, 3000, 0.8);
        p.parameters[0].path = "added[3].stiffness";
        try {
            checkProblem(d, p);
            QFAIL("a path that names nothing was accepted");
        } catch (const DesignError& e) {
            QCOMPARE(e.path(), std::string("added[3].stiffness"));
        }
        p = fnProblem(3000, 1000, 0.8);
        QVERIFY_THROWS_EXCEPTION(OptimizeSpecError, checkProblem(d, p));
        p = fnProblem(1000, 1000, 0.8);
        QVERIFY_THROWS_EXCEPTION(OptimizeSpecError, checkProblem(d, p));
        p = fnProblem(1000, std::numeric_limits<double>::infinity(), 0.8);
        QVERIFY_THROWS_EXCEPTION(OptimizeSpecError, checkProblem(d, p));
        p = fnProblem(1000, 3000, 0.8);
        p.parameters.push_back(p.parameters[0]);
        QVERIFY_THROWS_EXCEPTION(OptimizeSpecError, checkProblem(d, p));
        p = fnProblem(1000, 3000, 0.8);
        p.objective = parseObjective("seat"); // the test seat has no random excitation
        QVERIFY_THROWS_EXCEPTION(OptimizeSpecError, optimizeDesign(d, p));
        p.parameters.clear();
        QVERIFY_THROWS_EXCEPTION(OptimizeSpecError, checkProblem(d, p));
        p = fnProblem(1000, 3000, 0.8);
        p.parameters[0] = {"added[0].count", 1, 4}; // a whole number: COBYLA would try 1.99
        try {
            checkProblem(d, p);
            QFAIL("a whole-number parameter was accepted");
        } catch (const OptimizeSpecError& e) {
            QVERIFY2(std::string(e.what()).rfind("added[0].count:", 0) == 0, e.what());
        }
    }

    void unbuildable_isAViolation() {
        // A negative payload mass cannot be built: such points are violations, never NaN, and
        // the optimum lies where the design can be built.
        const Design d = test::driverSeat(2000, 60);
        OptimizeProblem p;
        p.parameters = {{"payload.mass", -50, 100}};
        p.objective = parseObjective("fn");
        const OptimizeResult r = optimizeDesign(d, p);
        QVERIFY2(r.status == Status::Ok, r.reason.c_str());
        QVERIFY(r.values[0] > 0);
        // fn = √(K/m)/2π falls with m: the optimum is the upper bound.
        QVERIFY(std::abs(r.values[0] - 100) < 1e-6);
        QVERIFY(rel(*r.atOptimum.objective, std::sqrt(seatK(2000) / 100) / (2 * pi)) < 1e-9);
    }

    void cancel_andProgress() {
        const Design d = test::driverSeat(2000, 60);
        std::atomic<bool> stop{true};
        Progress pr;
        pr.cancel = &stop;
        const OptimizeResult r = optimizeDesign(d, fnProblem(1000, 3000, 0.8), pr);
        QCOMPARE(r.status, Status::Cancelled);
        QVERIFY(r.evaluations <= 1);
        std::vector<double> seen;
        Progress count;
        count.report = [&](double f) { seen.push_back(f); };
        const OptimizeResult full = optimizeDesign(d, fnProblem(1000, 3000, 0.8), count);
        QCOMPARE(int(seen.size()), full.evaluations);
        QVERIFY(std::is_sorted(seen.begin(), seen.end()) && seen.back() <= 1);
    }
};

QTEST_APPLESS_MAIN(TestOptimize)
#include "test_optimize.moc"
