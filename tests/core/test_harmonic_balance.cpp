// Harmonic balance with continuation and Floquet stability against independent results: the
// linear closed form (base and force), the one-term frequency–amplitude relation of a Duffing
// oscillator, the stepped-sine time domain (Duffing, Carrella QZS, an asymmetric well that needs
// the mean term), Liouville's formula for the monodromy and direct perturbed time integrations.
#include "support/Designs.h"
#include "support/StatusCompare.h"
#include "analysis/Dynamics.hpp"
#include "analysis/HarmonicBalance.hpp"
#include "model/Catalogue.hpp"

#include <QtTest>

#include <boost/numeric/odeint.hpp>

#include <atomic>
#include <cmath>
#include <numbers>

using namespace isolab;

namespace {
constexpr double kPi = std::numbers::pi;

// m = 10 kg on k = 4000 N/m (preload "balance"), vertical, ζ = 0.1.
Design linearDesign() {
    Design d = test::linearSpringMass(0.1);
    d.excitation = {0.001, 0.1, 100.0, 40};
    return d;
}

// The NLvib Duffing example: μ q'' + ζ q' + κ q + γ q³ = P cos Ωt, μ = 1, ζ = 0.05, κ = 1,
// γ = 0.1, P = 0.18 (Ω in rad/s; here a horizontal polynomial element, force excitation).
constexpr double kC = 0.05, kGamma = 0.1, kP = 0.18;
Design nlvibDuffing(double fMin = 0.5 / (2 * kPi), double fMax = 2.0 / (2 * kPi)) {
    Design d;
    d.payload.mass = 1;
    d.payload.orientation = Orientation::Horizontal;
    ElementData p = defaultElement("polynomial");
    p.numbers = {{"k1", 1.0}, {"k2", 0}, {"k3", kGamma}, {"k5", 0}};
    d.original.push_back(p);
    d.viscousDamping = kC;
    d.range = {-20, 20};
    d.excitation = {0.001, fMin, fMax, 100};
    d.excitation.kind = ExcitationKind::Force;
    d.excitation.force = kP;
    return d;
}

// One-term balance: [(κ − Ω² + ¾γX²)² + (ζΩ)²] X² = P², solved for Ω² at amplitude X
// (sign +1: the upper root, the resonant branch's right side).
double omegaOf(double X, int sign) {
    const double G = 1 + 0.75 * kGamma * X * X;
    const double b = 2 * G - kC * kC;
    const double disc = 0.25 * b * b - (G * G - kP * kP / (X * X));
    if (disc < 0)
        return std::nan("");
    const double w2 = 0.5 * b + sign * std::sqrt(disc);
    return w2 > 0 ? std::sqrt(w2) : std::nan("");
}

// The folds of the one-term relation: extrema of Ω(X) along each root, by a scan and a
// golden-section refinement (rad/s).
std::vector<double> oneTermFolds() {
    std::vector<double> out;
    for (int sign : {+1, -1}) {
        const int n = 20000;
        const double x0 = 0.05, x1 = 6;
        auto w = [&](double X) { return omegaOf(X, sign); };
        for (int i = 1; i + 1 < n; ++i) {
            const double a = x0 + (x1 - x0) * (i - 1) / n, b = x0 + (x1 - x0) * i / n,
                         c = x0 + (x1 - x0) * (i + 1) / n;
            const double wa = w(a), wb = w(b), wc = w(c);
            if (!(std::isfinite(wa) && std::isfinite(wb) && std::isfinite(wc)))
                continue;
            const bool max = wb > wa && wb > wc, min = wb < wa && wb < wc;
            if (!max && !min)
                continue;
            double lo = a, hi = c;
            const double g = (std::sqrt(5.0) - 1) / 2;
            for (int k = 0; k < 200; ++k) {
                const double m1 = hi - g * (hi - lo), m2 = lo + g * (hi - lo);
                if ((w(m1) > w(m2)) == max)
                    hi = m2;
                else
                    lo = m1;
            }
            out.push_back(w(0.5 * (lo + hi)));
        }
    }
    std::sort(out.begin(), out.end());
    return out;
}

StaticResult statics(const Model& m) { return analyzeStatics(m); }

// Carrella QZS as in resources/examples/carrella-qzs.isolab (20 kg, kv = 10 kN/m, two oblique
// springs 4950 N/m, L0 = 0.1 m, a = 0.05 m; c = 10 N·s/m; Y = 1 mm), on a narrower grid.
Design carrella(int points = 60) {
    Design d = test::carrellaQzs();
    d.excitation = {0.001, 0.3, 1.0, points};
    return d;
}

/// Relative frequency difference.
double rel(double a, double b) { return std::abs(a / b - 1); }

/// Both results Ok, both find a jump down and a jump up, and HB's jumps lie within `tol`
/// (relative) of the time domain's.
void checkJumpsAgree(const FrfResult& hb, const FrfResult& td, double tol) {
    QCOMPARE(hb.status, Status::Ok);
    QCOMPARE(td.status, Status::Ok);
    QVERIFY(hb.summary.jumpDownHz && td.summary.jumpDownHz);
    QVERIFY(hb.summary.jumpUpHz && td.summary.jumpUpHz);
    QVERIFY2(rel(*hb.summary.jumpDownHz, *td.summary.jumpDownHz) < tol,
             qPrintable(QString("%1 vs %2").arg(*hb.summary.jumpDownHz).arg(*td.summary.jumpDownHz)));
    QVERIFY2(rel(*hb.summary.jumpUpHz, *td.summary.jumpUpHz) < tol,
             qPrintable(QString("%1 vs %2").arg(*hb.summary.jumpUpHz).arg(*td.summary.jumpUpHz)));
}

/// T of the HB stable branch at f closest to `near` (linear interpolation between stable
/// neighbours), or NaN.
double hbStableT(const FrfResult& hb, double f, double near) {
    const auto& F = hb.up.frequencyHz;
    const auto& T = hb.up.transmissibility;
    double best = std::nan("");
    for (std::size_t i = 0; i + 1 < F.size(); ++i) {
        if (!hb.up.stable[i] || !hb.up.stable[i + 1])
            continue;
        const double lo = std::min(F[i], F[i + 1]), hi = std::max(F[i], F[i + 1]);
        if (f < lo || f > hi || hi == lo)
            continue;
        const double t = T[i] + (T[i + 1] - T[i]) * (f - F[i]) / (F[i + 1] - F[i]);
        if (!std::isfinite(best) || std::abs(t - near) < std::abs(best - near))
            best = t;
    }
    return best;
}

/// The HB branch of `m` with `harmonics` harmonics, default options otherwise.
HbBranch traceHb(const Model& m, int harmonics) {
    FrfOptions o;
    o.method = FrfMethod::HarmonicBalance;
    o.harmonics = harmonics;
    return traceHarmonicBalance(m, statics(m), o);
}

} // namespace

class TestHarmonicBalance : public QObject {
    Q_OBJECT
private slots:
    void linearEqualsClosedFormBaseAndForce() {
        for (ExcitationKind kind : {ExcitationKind::Base, ExcitationKind::Force}) {
            Design d = linearDesign();
            d.excitation.kind = kind;
            d.excitation.force = 5;
            const Model m = Model::build(d);
            const StaticResult s = statics(m);
            FrfOptions o;
            o.method = FrfMethod::HarmonicBalance;
            const FrfResult r = computeFrf(m, s, o);
            QCOMPARE(r.status, Status::Ok);
            QVERIFY(r.folds.empty());
            QVERIFY(r.up.frequencyHz.size() >= 40);
            QCOMPARE(r.up.frequencyHz.front(), 0.1);
            QVERIFY(rel(r.up.frequencyHz.back(), 100.0) < 1e-12);
            const double K = 4000, A = 10, c = d.viscousDamping;
            for (std::size_t i = 0; i < r.up.frequencyHz.size(); ++i) {
                const double w = 2 * kPi * r.up.frequencyHz[i];
                const double den = std::hypot(K - A * w * w, c * w);
                const double T = std::hypot(K, c * w) / den;
                const double Z = (kind == ExcitationKind::Base ? A * w * w * 0.001 : 5.0) / den;
                QVERIFY2(rel(r.up.transmissibility[i], T) < 1e-9,
                         qPrintable(QString("T %1 vs %2").arg(r.up.transmissibility[i]).arg(T)));
                QVERIFY(rel(r.up.responseAmplitude[i], Z) < 1e-9);
                QVERIFY(r.up.stable[i]);
            }
            // The peak of the closed form (SPEC §1.2), and no jumps.
            const FrfResult lin = linearFrf(m, s, o);
            QVERIFY(rel(*r.summary.peakTransmissibility, *lin.summary.peakTransmissibility) < 1e-4);
            QVERIFY(rel(*r.summary.isolationOnsetHz, *lin.summary.isolationOnsetHz) < 1e-3);
            QVERIFY(!r.summary.jumpDownHz && !r.summary.jumpUpHz);
            QVERIFY(*r.truncation < 1e-12);
        }
    }

    void everyPointSolvesTheEquationOfMotion() {
        // The Galerkin residual of every point, from its coefficients alone: the equation
        // z'' + c z' + z + γ z³ = P sin ωt (force) or = Y ω² sin ωt (base, z = q − y) sampled
        // at 256 points of the period (alias-free for the cubic of 7 harmonics) and projected
        // on the harmonics 0 … 7. A point the corrector accepted too early shows up here.
        for (ExcitationKind kind : {ExcitationKind::Force, ExcitationKind::Base}) {
            Design d = nlvibDuffing(0.05, 0.6);
            d.excitation.kind = kind;
            d.excitation.amplitude = 0.3;
            const Model m = Model::build(d);
            const HbBranch b = traceHb(m, 7);
            QCOMPARE(b.status, Status::Ok);
            QVERIFY(b.points.size() > 100);
            const int ns = 256, H = 7;
            double worst = 0;
            for (const HbPoint& p : b.points) {
                const double w = 2 * kPi * p.frequencyHz;
                const double P = kind == ExcitationKind::Force ? kP : 0.3 * w * w;
                const auto& c = p.coefficients;
                std::vector<double> proj(2 * H + 1, 0.0);
                for (int j = 0; j < ns; ++j) {
                    const double tau = 2 * kPi * j / ns;
                    double z = c[0], v = 0, a = 0;
                    for (int k = 1; k <= H; ++k) {
                        const double co = std::cos(k * tau), si = std::sin(k * tau);
                        z += c[2 * k - 1] * co + c[2 * k] * si;
                        v += k * w * (-c[2 * k - 1] * si + c[2 * k] * co);
                        a -= k * k * w * w * (c[2 * k - 1] * co + c[2 * k] * si);
                    }
                    const double r = a + kC * v + z + kGamma * z * z * z - P * std::sin(tau);
                    proj[0] += r / ns;
                    for (int k = 1; k <= H; ++k) {
                        proj[2 * k - 1] += 2 * r * std::cos(k * tau) / ns;
                        proj[2 * k] += 2 * r * std::sin(k * tau) / ns;
                    }
                }
                for (double e : proj)
                    worst = std::max(worst, std::abs(e) / P);
            }
            QVERIFY2(worst < 1e-9, qPrintable(QString("worst residual %1 of P").arg(worst)));
        }
    }

    void duffingOneHarmonicFoldsEqualOneTermRelation() {
        const Model m = Model::build(nlvibDuffing());
        FrfOptions o;
        o.method = FrfMethod::HarmonicBalance;
        o.harmonics = 1;
        const FrfResult r = computeFrf(m, statics(m), o);
        QCOMPARE(r.status, Status::Ok);
        const std::vector<double> ref = oneTermFolds();
        QCOMPARE(ref.size(), std::size_t(2));
        QCOMPARE(r.folds.size(), std::size_t(2));
        // Hardening: the branch turns back at the upper fold (jump down), then at the lower.
        QVERIFY(r.folds[0].jumpDown && !r.folds[1].jumpDown);
        const double down = 2 * kPi * r.folds[0].frequencyHz, up = 2 * kPi * r.folds[1].frequencyHz;
        QVERIFY2(rel(down, ref[1]) < 1e-6, qPrintable(QString("%1 vs %2").arg(down, 0, 'g', 12).arg(ref[1], 0, 'g', 12)));
        QVERIFY2(rel(up, ref[0]) < 1e-6, qPrintable(QString("%1 vs %2").arg(up, 0, 'g', 12).arg(ref[0], 0, 'g', 12)));
        QCOMPARE(*r.summary.jumpDownHz, r.folds[0].frequencyHz);
        QCOMPARE(*r.summary.jumpUpHz, r.folds[1].frequencyHz);
    }

    void middleBranchExactlyUnstable() {
        // Between the two folds (in arc-length order) every point is unstable, elsewhere stable.
        const Model m = Model::build(nlvibDuffing());
        const HbBranch b = traceHb(m, 5);
        QCOMPARE(b.folds.size(), std::size_t(2));
        for (std::size_t i = 0; i < b.points.size(); ++i) {
            const bool middle = i > b.folds[0].before && i <= b.folds[1].before;
            QVERIFY2(b.points[i].stable == !middle,
                     qPrintable(QString("point %1 at %2 Hz").arg(i).arg(b.points[i].frequencyHz)));
            // Liouville: μ1 μ2 = det M = exp(−c T / A).
            const double det = std::exp(-kC / b.points[i].frequencyHz);
            const auto mu = b.points[i].multipliers;
            QVERIFY2(std::abs(std::abs(mu[0] * mu[1]) / det - 1) < 1e-4, qPrintable(QString::number(std::abs(mu[0] * mu[1]) / det - 1)));
        }
    }

    void floquetAgreesWithPerturbedTimeIntegration() {
        // Start the full nonlinear equation on the HB orbit, slightly perturbed: on the middle
        // branch the perturbation grows, on the stable branches it dies out.
        const Model m = Model::build(nlvibDuffing());
        const HbBranch b = traceHb(m, 9);
        QCOMPARE(b.folds.size(), std::size_t(2));
        const std::size_t mid = (b.folds[0].before + b.folds[1].before) / 2 + 1;
        // A stable point at the same frequency: the upper branch before the first fold.
        std::size_t upper = 0;
        for (std::size_t i = 0; i <= b.folds[0].before; ++i)
            if (std::abs(b.points[i].frequencyHz - b.points[mid].frequencyHz) <
                std::abs(b.points[upper].frequencyHz - b.points[mid].frequencyHz))
                upper = i;
        namespace odeint = boost::numeric::odeint;
        using State = std::array<double, 2>;
        for (std::size_t idx : {mid, upper}) {
            const HbPoint& p = b.points[idx];
            const double w = 2 * kPi * p.frequencyHz, T = 1 / p.frequencyHz;
            auto sys = [&](const State& s, State& ds, double t) {
                ds[0] = s[1];
                ds[1] = kP * std::sin(w * t) - kC * s[1] - s[0] - kGamma * s[0] * s[0] * s[0];
            };
            State s = hbState(p, 0);
            const double amp = p.responseAmplitude;
            s[0] += 1e-4 * amp;
            double dev0 = 1e-4 * amp, devEnd = 0;
            const int periods = 40;
            // A fixed count of output steps, and the orbit compared at the time reached:
            // integrate_const to 40 T could stop one step (T/200) short when 8000 · T/200
            // rounds above 40 T, and that phase error looked like growth.
            const double tEnd = odeint::integrate_n_steps(
                odeint::make_controlled(1e-12, 1e-12, odeint::runge_kutta_dopri5<State>()), sys,
                s, 0.0, T / 200, periods * 200);
            const std::array<double, 2> ref = hbState(p, tEnd);
            devEnd = std::hypot(s[0] - ref[0], (s[1] - ref[1]) / w);
            if (idx == mid)
                QVERIFY2(!p.stable && devEnd > 100 * dev0, qPrintable(QString::number(devEnd / dev0)));
            else
                QVERIFY2(p.stable && devEnd < 0.1 * dev0, qPrintable(QString::number(devEnd / dev0)));
        }
    }

    void duffingSevenHarmonicsAgreeWithTimeDomain() {
        // Around the folds only, so that the stepped sine stays short.
        const Model m = Model::build(nlvibDuffing(0.9 / (2 * kPi), 1.6 / (2 * kPi)));
        FrfOptions o;
        o.method = FrfMethod::HarmonicBalance;
        const FrfResult hb = computeFrf(m, statics(m), o);
        o.method = FrfMethod::Time;
        o.frequenciesHz.clear();
        const FrfResult td = computeFrf(m, statics(m), o);
        checkJumpsAgree(hb, td, 2e-3);
        QVERIFY(*hb.truncation < 1e-3);
    }

    void carrellaQzsFoldsAndTransmissibilityAgreeWithTimeDomain() {
        const Model m = Model::build(carrella());
        const StaticResult st = statics(m);
        FrfOptions o;
        o.method = FrfMethod::Time;
        const FrfResult td = computeFrf(m, st, o);
        o.method = FrfMethod::HarmonicBalance;
        Design fine = carrella(3000); // dense points: interpolation error well below 1e-3
        const Model mf = Model::build(fine);
        const FrfResult hb = computeFrf(mf, statics(mf), o);
        checkJumpsAgree(hb, td, 3e-3);
        int compared = 0;
        for (const FrfBranch* br : {&td.up, &td.down})
            for (std::size_t i = 0; i < br->frequencyHz.size(); ++i) {
                if (!br->converged[i])
                    continue;
                const double t = hbStableT(hb, br->frequencyHz[i], br->transmissibility[i]);
                QVERIFY(std::isfinite(t));
                QVERIFY2(rel(t, br->transmissibility[i]) < 1e-3,
                         qPrintable(QString("%1 Hz: HB %2, time %3").arg(br->frequencyHz[i]).arg(t).arg(br->transmissibility[i])));
                ++compared;
            }
        QVERIFY(compared > 100);
        // Issue 13 item 14: the stepped sine's summary peak is a point of its arrays (the plot)
        // and agrees with the HB peak over stable points (7.06 at 0.5605 Hz, below the jump-down
        // fold, where T = 6.96): the 7.77 it once reported came from a bisection point that had
        // not reached its steady state. The stepped sine's peak is limited by its grid where the
        // peak point's neighbour lies across the jump (0.3 % low on this grid).
        QVERIFY2(rel(*td.summary.peakTransmissibility, *hb.summary.peakTransmissibility) < 5e-3,
                 qPrintable(QString("time %1, hb %2").arg(*td.summary.peakTransmissibility).arg(*hb.summary.peakTransmissibility)));
        QVERIFY2(rel(*td.summary.peakFrequencyHz, *hb.summary.peakFrequencyHz) < 1e-2,
                 qPrintable(QString("time %1 Hz, hb %2 Hz").arg(*td.summary.peakFrequencyHz).arg(*hb.summary.peakFrequencyHz)));
        double arrayMax = 0;
        for (const FrfBranch* br : {&td.up, &td.down})
            for (double t : br->transmissibility)
                arrayMax = std::max(arrayMax, t);
        QVERIFY(*td.summary.peakTransmissibility >= arrayMax);
        QVERIFY(rel(*td.summary.peakTransmissibility, arrayMax) < 2e-3);
    }

    void asymmetricSofteningWellNeedsTheMean() {
        // U = ½k1 q² + ⅓k2 q³, k2 = 8 k1 per metre: a well with a saddle at q = −0.125 m that
        // softens; the orbit's mean shifts towards the saddle (the quadratic force's DC part).
        const double k1 = 4 * kPi * kPi;
        Design d;
        d.payload.mass = 1;
        d.payload.orientation = Orientation::Horizontal;
        ElementData p = defaultElement("polynomial");
        p.numbers = {{"k1", k1}, {"k2", 8 * k1}, {"k3", 0}, {"k5", 0}};
        d.original.push_back(p);
        d.viscousDamping = 2 * 0.02 * std::sqrt(k1);
        d.range = {-0.3, 0.3};
        d.excitation = {0.002, 0.8, 1.05, 40};
        const Model m = Model::build(d);
        FrfOptions o;
        o.method = FrfMethod::HarmonicBalance;
        const HbBranch b = traceHarmonicBalance(m, statics(m), o);
        QCOMPARE(b.status, Status::Ok);
        QCOMPARE(b.folds.size(), std::size_t(2));
        // Softening: the branch first turns back where the up sweep jumps up.
        QVERIFY(!b.folds[0].jumpDown && b.folds[1].jumpDown);
        const HbPoint& top = b.points[b.folds[1].before];
        QVERIFY2(top.coefficients[0] < -0.1 * top.responseAmplitude,
                 qPrintable(QString("mean %1, amplitude %2").arg(top.coefficients[0]).arg(top.responseAmplitude)));
        const FrfResult hb = computeFrf(m, statics(m), o);
        o.method = FrfMethod::Time;
        const FrfResult td = computeFrf(m, statics(m), o);
        checkJumpsAgree(hb, td, 3e-3);
    }

    void cancelAndProgress() {
        const Model m = Model::build(nlvibDuffing());
        FrfOptions o;
        o.method = FrfMethod::HarmonicBalance;
        double last = -1;
        bool monotone = true;
        Progress p;
        p.report = [&](double f) {
            monotone = monotone && f >= last;
            last = f;
        };
        const FrfResult r = computeFrf(m, statics(m), o, p);
        QCOMPARE(r.status, Status::Ok);
        QVERIFY(monotone);
        QCOMPARE(last, 1.0);
        std::atomic<bool> cancel{true};
        Progress c;
        c.cancel = &cancel;
        const FrfResult rc = computeFrf(m, statics(m), o, c);
        QCOMPARE(rc.status, Status::Cancelled);
        for (double t : rc.up.transmissibility)
            QVERIFY(std::isfinite(t));
    }
};

QTEST_GUILESS_MAIN(TestHarmonicBalance)
#include "test_harmonic_balance.moc"
