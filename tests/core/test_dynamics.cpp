// Stepped-sine transmissibility and free response against independent results: the linear
// closed form, the fold of the single-harmonic balance of a Duffing isolator, the pendulum
// period and the logarithmic decrement; plus cancellation and escape.
#include "support/Designs.h"
#include "support/StatusCompare.h"
#include "analysis/Dynamics.hpp"
#include "analysis/SteppedSineInternal.hpp"
#include "analysis/Period.hpp"

#include <QtTest>

#include <atomic>
#include <chrono>
#include <cmath>
#include <numbers>
#include <thread>

#include <boost/math/special_functions/ellint_1.hpp>

using namespace isolab;

namespace {
constexpr double kPi = std::numbers::pi;

StaticResult handStatics(const Model& m, double q = 0) {
    StaticResult s;
    OperatingPoint op;
    op.q = q;
    op.stiffness = m.eval(Group::Total, q).K;
    op.inertia = m.inertia(q);
    op.fnHz = op.stiffness > 0 ? std::sqrt(op.stiffness / op.inertia) / (2 * kPi) : 0;
    s.operatingPoint = op;
    return s;
}

double closedForm(double r, double zeta) {
    const double a = 2 * zeta * r;
    return std::sqrt((1 + a * a) / ((1 - r * r) * (1 - r * r) + a * a));
}

// m = 10 kg on k = 4000 N/m, vertical, ζ = 0.1.
Design linearDesign(double zeta = 0.1) {
    Design d = test::linearSpringMass(zeta);
    d.excitation = {0.001, 0.1, 100.0, 40};
    return d;
}

// Duffing isolator: m = 1 kg, k1 = (2π)² (fn = 1 Hz), k3 = γ k1, ζ = 0.02, horizontal.
constexpr double kGamma = 150, kZeta = 0.02, kY = 0.002;
constexpr double kK1 = 4 * kPi * kPi; // fn = 1 Hz at 1 kg

/// 1 kg, horizontal, on a polynomial U = ½ kK1 q² + ¼ k3 q⁴.
Design cubicOneHz(double k3) {
    Design d;
    d.payload.mass = 1;
    d.payload.orientation = Orientation::Horizontal;
    ElementData p = defaultElement("polynomial");
    p.numbers = {{"k1", kK1}, {"k2", 0}, {"k3", k3}, {"k5", 0}};
    d.original.push_back(p);
    return d;
}

Design duffingDesign() {
    Design d = cubicOneHz(kGamma * kK1);
    d.viscousDamping = 2 * kZeta * std::sqrt(kK1);
    d.range = {-0.5, 0.5};
    d.excitation = {kY, 0.6, 1.8, 60};
    return d;
}

// Discriminant of the cubic in u = Z² of the single-harmonic balance
// u[(1 − Ω² + ¾γu)² + (2ζΩ)²] = Ω⁴Y²; positive ⇔ three real roots (inside the overhang).
double hbDiscriminant(double W) {
    const double a = 9.0 / 16 * kGamma * kGamma, b = 1.5 * kGamma * (1 - W * W),
                 c = (1 - W * W) * (1 - W * W) + 4 * kZeta * kZeta * W * W, d = -W * W * W * W * kY * kY;
    return 18 * a * b * c * d - 4 * b * b * b * d + b * b * c * c - 4 * a * c * c * c -
           27 * a * a * d * d;
}

// Where the upper branch ends: the highest Ω where the discriminant changes sign.
double hbFoldOmega() {
    double hi = 0;
    const int n = 20000;
    for (int i = n; i > 0; --i) {
        const double w0 = 0.5 + 2.5 * (i - 1) / n, w1 = 0.5 + 2.5 * i / n;
        if ((hbDiscriminant(w0) > 0) != (hbDiscriminant(w1) > 0)) {
            double lo = w0;
            hi = w1;
            for (int k = 0; k < 100; ++k) {
                const double m = 0.5 * (lo + hi);
                ((hbDiscriminant(m) > 0) == (hbDiscriminant(lo) > 0) ? lo : hi) = m;
            }
            return 0.5 * (lo + hi);
        }
    }
    return hi;
}
} // namespace

class TestDynamics : public QObject {
    Q_OBJECT
private slots:
    void linearTimeDomainMatchesClosedForm() {
        const Model m = Model::build(linearDesign());
        const StaticResult st = handStatics(m);
        const double fn = st.operatingPoint->fnHz;
        FrfOptions o;
        o.method = FrfMethod::Time;
        for (int i = 0; i <= 30; ++i)
            o.frequenciesHz.push_back(fn * std::pow(10.0, -1 + 2.0 * i / 30));
        const FrfResult r = computeFrf(m, st, o);
        QCOMPARE(r.status, Status::Ok);
        QVERIFY(r.hasUp && r.hasDown);
        QCOMPARE(int(r.up.frequencyHz.size()), 31);
        QCOMPARE(int(r.down.frequencyHz.size()), 31);
        double worst = 0;
        for (const FrfBranch* b : {&r.up, &r.down})
            for (std::size_t i = 0; i < b->frequencyHz.size(); ++i) {
                const double t = closedForm(b->frequencyHz[i] / fn, 0.1);
                worst = std::max(worst, std::abs(b->transmissibility[i] - t) / t);
                QVERIFY(std::abs(b->peakToPeak[i] - t) < 1e-3 * t); // a linear response is a sine
                QVERIFY(b->converged[i]);
            }
        qInfo("worst relative error %.3g", worst);
        QVERIFY(worst < 1e-4);
        QVERIFY(!r.summary.jumpUpHz && !r.summary.jumpDownHz);
        const double zeta = 0.1;
        const double rp = std::sqrt(std::sqrt(1 + 8 * zeta * zeta) - 1) / (2 * zeta);
        QVERIFY(r.summary.peakFrequencyHz && r.summary.isolationOnsetHz);
        QVERIFY(std::abs(*r.summary.peakFrequencyHz / (rp * fn) - 1) < 0.02);
        QVERIFY(std::abs(*r.summary.isolationOnsetHz / (std::numbers::sqrt2 * fn) - 1) < 0.01);
    }

    // A sharp linear resonance (ζ = 0.02) between grid points 8 % apart: the reported peak is
    // the closed form's, not a parabola through T that overshoots it by several percent.
    void linearPeakBetweenCoarseGridPoints() {
        constexpr double zeta = 0.02;
        const Model m = Model::build(linearDesign(zeta));
        const StaticResult st = handStatics(m);
        const double fn = st.operatingPoint->fnHz;
        FrfOptions o;
        o.method = FrfMethod::Time;
        o.direction = SweepDirection::Up;
        // Off-centre: the peak falls between the grid points 0.97 fn and 1.05 fn.
        for (const double r : {0.6, 0.75, 0.9, 0.97, 1.05, 1.2, 1.5})
            o.frequenciesHz.push_back(r * fn);
        const FrfResult r = computeFrf(m, st, o);
        QCOMPARE(r.status, Status::Ok);
        const double rp = std::sqrt(std::sqrt(1 + 8 * zeta * zeta) - 1) / (2 * zeta);
        const double tp = closedForm(rp, zeta);
        double sampled = 0;
        for (double t : r.up.transmissibility)
            sampled = std::max(sampled, t);
        QVERIFY(r.summary.peakTransmissibility && r.summary.peakFrequencyHz);
        qInfo("peak %.4f (closed form %.4f, best sample %.4f) at %.5f fn (%.5f)",
              *r.summary.peakTransmissibility, tp, sampled, *r.summary.peakFrequencyHz / fn, rp);
        QVERIFY(sampled < 0.8 * tp); // the grid really misses the peak
        QVERIFY(std::abs(*r.summary.peakTransmissibility / tp - 1) < 5e-3);
        QVERIFY(std::abs(*r.summary.peakFrequencyHz / (rp * fn) - 1) < 1e-3);
    }

    // A softening fold no sweep resolved: T falls from 7.28 to 2.34 between two grid points
    // (the series-negative-stiffness samples). Three points alone look like a sharp resonance
    // (a parabola through them peaks at 44); the fourth point refutes it, and the peak is the
    // best sample.
    void droppedFoldIsNoSharpPeak() {
        FrfResult r;
        r.method = FrfMethod::Time;
        r.hasUp = true;
        r.up.frequencyHz = {0.4207, 0.4321, 0.4437, 0.4557, 0.4680, 0.4806, 0.4936};
        r.up.transmissibility = {6.3795, 6.735, 7.0555, 7.2763, 2.3435, 1.8754, 1.5784};
        detail::summarize(r, {});
        QVERIFY(r.summary.peakTransmissibility);
        QCOMPARE(*r.summary.peakTransmissibility, 7.2763);
        QCOMPARE(*r.summary.peakFrequencyHz, 0.4557);
        // The same summary on a linear resonance's samples does interpolate (closed form).
        constexpr double zeta = 0.02;
        FrfResult l;
        l.method = FrfMethod::Time;
        l.hasUp = true;
        for (const double f : {0.6, 0.75, 0.9, 0.97, 1.05, 1.2, 1.5}) {
            l.up.frequencyHz.push_back(f);
            l.up.transmissibility.push_back(closedForm(f, zeta));
        }
        detail::summarize(l, {});
        const double rp = std::sqrt(std::sqrt(1 + 8 * zeta * zeta) - 1) / (2 * zeta);
        QVERIFY(std::abs(*l.summary.peakTransmissibility / closedForm(rp, zeta) - 1) < 5e-3);
    }

    void duffingJumpMatchesHarmonicBalanceFold() {
        const Model m = Model::build(duffingDesign());
        const StaticResult st = handStatics(m);
        FrfOptions o;
        o.method = FrfMethod::Time;
        const auto t0 = std::chrono::steady_clock::now();
        const FrfResult r = timeFrf(m, st, o);
        const double secs =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        QCOMPARE(r.status, Status::Ok);
        const double foldHz = hbFoldOmega() * 1.0; // fn = 1 Hz
        QVERIFY(r.summary.jumpDownHz && r.summary.jumpUpHz);
        qInfo("HB fold %.6f Hz, jump_down %.6f Hz, jump_up %.6f Hz, peak %.4f at %.4f Hz (%.2f s)",
              foldHz, *r.summary.jumpDownHz, *r.summary.jumpUpHz, *r.summary.peakTransmissibility,
              *r.summary.peakFrequencyHz, secs);
        QVERIFY(std::abs(*r.summary.jumpDownHz / foldHz - 1) < 5e-3);
        // Hardening: the up sweep rides the resonant branch past the down sweep's jump back.
        QVERIFY(*r.summary.jumpUpHz < *r.summary.jumpDownHz);
        // Hysteresis between the two jumps: the up branch is above the down branch there.
        const double fmid = std::sqrt(*r.summary.jumpUpHz * *r.summary.jumpDownHz);
        for (std::size_t i = 0; i < r.up.frequencyHz.size(); ++i)
            if (std::abs(r.up.frequencyHz[i] / fmid - 1) < 0.02)
                QVERIFY(r.up.transmissibility[i] > 1.5 * r.down.transmissibility[i]);
    }

    void cancelReturnsQuickly() {
        const Model m = Model::build(duffingDesign());
        const StaticResult st = handStatics(m);
        FrfOptions o;
        o.method = FrfMethod::Time;
        o.steadyTol = 1e-12; // effectively never steady: the sweep would run for long
        o.maxPeriods = 100000;
        std::atomic<bool> cancel{false};
        Progress p;
        p.cancel = &cancel;
        std::chrono::steady_clock::time_point set;
        std::thread t([&] {
            std::this_thread::sleep_for(std::chrono::milliseconds(100));
            set = std::chrono::steady_clock::now();
            cancel = true;
        });
        const FrfResult r = timeFrf(m, st, o, p);
        const auto done = std::chrono::steady_clock::now();
        t.join();
        const double ms = std::chrono::duration<double, std::milli>(done - set).count();
        qInfo("returned %.2f ms after cancel", ms);
        QCOMPARE(r.status, Status::Cancelled);
        QVERIFY(ms < 50);
    }

    void escapeGivesStatusNotNaN() {
        // Softening well F = k1 z − k3 z³: saddles at ±√(k1/k3) = ±0.05; driven hard near fn.
        Design d = cubicOneHz(-kK1 / 0.0025);
        d.viscousDamping = 2 * 0.02 * std::sqrt(kK1);
        d.range = {-0.2, 0.2};
        d.excitation = {0.01, 0.3, 3, 30};
        const Model m = Model::build(d);
        StaticResult st = handStatics(m);
        for (double q : {-0.05, 0.05}) {
            Equilibrium e;
            e.q = q;
            e.stiffness = m.eval(Group::Total, q).K;
            st.equilibria.push_back(e);
        }
        FrfOptions o;
        o.method = FrfMethod::Time;
        // Also through the real static analysis: its well bounds must give the same verdict.
        const FrfResult viaStatics = timeFrf(m, analyzeStatics(m), o);
        QCOMPARE(viaStatics.status, Status::Escaped);
        const FrfResult r = timeFrf(m, st, o);
        qInfo("%s: %s", statusText(r.status), r.reason.c_str());
        QCOMPARE(r.status, Status::Escaped);
        QVERIFY(r.reason.find("escaped the well at") == 0);
        for (const FrfBranch* b : {&r.up, &r.down}) {
            QCOMPARE(b->frequencyHz.size(), b->transmissibility.size());
            for (double t : b->transmissibility)
                QVERIFY(std::isfinite(t));
        }
    }

    void noOperatingPointIsUnstable() {
        const Model m = Model::build(linearDesign());
        StaticResult s;
        s.operatingPointReason = "no stable equilibrium in range";
        FrfOptions o;
        o.method = FrfMethod::Time;
        const FrfResult r = computeFrf(m, s, o);
        QCOMPARE(r.status, Status::Unstable);
        QCOMPARE(QString::fromStdString(r.reason), QString("no stable equilibrium in range"));
        QCOMPARE(freeResponse(m, s, 0.01).status, Status::Unstable);
    }

    void forceExcitationTimeDomainEqualsClosedForm() {
        // Force transmissibility |K + icω|/|K − Aω² + icω| and stroke F0/|K − Aω² + icω|.
        Design d = linearDesign();
        d.excitation.kind = ExcitationKind::Force;
        d.excitation.force = 20;
        const Model m = Model::build(d);
        FrfOptions o;
        o.method = FrfMethod::Time;
        o.frequenciesHz = {0.5, 3.18, 10};
        const FrfResult r = computeFrf(m, handStatics(m), o);
        QCOMPARE(r.status, Status::Ok);
        const double K = 4000, A = 10, c = d.viscousDamping;
        for (const FrfBranch* b : {&r.up, &r.down})
            for (std::size_t i = 0; i < b->frequencyHz.size(); ++i) {
                const double w = 2 * kPi * b->frequencyHz[i];
                const double den = std::hypot(K - A * w * w, c * w);
                QVERIFY(std::abs(b->transmissibility[i] / (std::hypot(K, c * w) / den) - 1) < 1e-4);
                QVERIFY(std::abs(b->responseAmplitude[i] / (20 / den) - 1) < 1e-4);
            }
        const FrfResult lin = linearFrf(m, handStatics(m), o);
        QVERIFY(std::abs(lin.up.responseAmplitude[1] -
                         20 / std::hypot(K - A * std::pow(2 * kPi * 3.18, 2), c * 2 * kPi * 3.18)) < 1e-12);
    }

    void pendulumFreePeriod() {
        // Rotation coordinate: U = m g l (1 − cos θ), A = m l²; undamped.
        const Model m = Model::build(test::pendulumDesign(2, 0.8, 3.0, Coordinate::Rotation));
        const StaticResult st = handStatics(m);
        for (double th0 : {0.2, 1.0, 2.5}) {
            const FreeResponse fr = freeResponse(m, st, th0, 0, 2000);
            QCOMPARE(fr.status, Status::Ok);
            QVERIFY(fr.periodS);
            const double T = 4 * std::sqrt(0.8 / 9.81) * boost::math::ellint_1(std::sin(th0 / 2));
            qInfo("theta0 %.2f: period %.9f, closed form %.9f", th0, *fr.periodS, T);
            QVERIFY(std::abs(*fr.periodS / T - 1) < 1e-4);
            QCOMPARE(int(fr.t.size()), 2000);
            QVERIFY(std::abs(fr.q.front() - th0) < 1e-12);
        }
    }

    void nonlinearInertiaPeriodMatchesPeriodIntegral() {
        // Translation pendulum: A(q) = m l²/(l² − q²) and U = m g (l − √(l² − q²)): the ½A'q'²
        // term matters. Compared with the period integral of Period.hpp at the same amplitude.
        const Model m = Model::build(test::pendulumDesign(3, 1.0, 0.95));
        const StaticResult st = handStatics(m);
        for (double a : {0.1, 0.6, 0.9}) {
            const FreeResponse fr = freeResponse(m, st, a);
            QCOMPARE(fr.status, Status::Ok);
            QVERIFY(fr.periodS);
            const double T = periodAtAmplitude(m, 0.0, a);
            qInfo("amplitude %.2f: period %.9f, period integral %.9f", a, *fr.periodS, T);
            QVERIFY(std::abs(*fr.periodS / T - 1) < 1e-4);
        }
    }

    void linearLogDecrement() {
        for (double zeta : {0.02, 0.1}) {
            const Model m = Model::build(linearDesign(zeta));
            const StaticResult st = handStatics(m);
            const FreeResponse fr = freeResponse(m, st, 0.01);
            QVERIFY(fr.logDecrement && fr.periodS);
            const double expect = 2 * kPi * zeta / std::sqrt(1 - zeta * zeta);
            const double Td = 1 / (st.operatingPoint->fnHz * std::sqrt(1 - zeta * zeta));
            qInfo("zeta %.2f: delta %.8f expected %.8f; period %.8f expected %.8f", zeta,
                  *fr.logDecrement, expect, *fr.periodS, Td);
            QVERIFY(std::abs(*fr.logDecrement / expect - 1) < 1e-4);
            QVERIFY(std::abs(*fr.periodS / Td - 1) < 1e-4);
        }
    }

    /// A nearly flat well with a hardening term (k1 → 0, k3 > 0) oscillates at its amplitude,
    /// not at its linear period: ten "linear periods" were 10⁵ s of stepping in the GUI thread
    /// (the monkey, seed 15). The automatic duration now spans ~10 periods at the amplitude;
    /// the period against the closed form of m q'' + k3 q³ = 0: T = 4√2 I / (a √(k3/m)),
    /// I = ∫₀¹ du/√(1 − u⁴) = Γ(1/4)²/(4√(2π)).
    void hardeningFlatWellGetsTenPeriodsAtItsAmplitude() {
        const double m = 10, k3 = 1e7, a = 0.01, k1 = 1e-9 * k3 * a * a;
        Design d;
        d.payload.mass = m;
        d.gravity = 0;
        d.payload.orientation = Orientation::Horizontal;
        d.range = {-0.05, 0.05};
        ElementData poly;
        poly.type = "polynomial";
        poly.numbers = {{"k1", k1}, {"k3", k3}};
        d.original = {poly};
        const Model model = Model::build(d);
        const StaticResult st = handStatics(model);
        QVERIFY(st.operatingPoint);
        const FreeResponse fr = freeResponse(model, st, a);
        QCOMPARE(fr.status, Status::Ok);
        QVERIFY(fr.periodS);
        const double I = std::pow(std::tgamma(0.25), 2) / (4 * std::sqrt(2 * kPi));
        const double T = 4 * std::sqrt(2.0) * I / (a * std::sqrt(k3 / m));
        qInfo("quartic well: period %.9f s, closed form %.9f s, duration %.3f s = %.1f periods",
              *fr.periodS, T, fr.t.back(), fr.t.back() / T);
        QVERIFY(std::abs(*fr.periodS / T - 1) < 1e-5);
        QVERIFY(fr.t.back() / T > 8 && fr.t.back() / T < 15);
        // The step budget stops a long request with a reason instead of a frozen window.
        const FreeResponse cut = freeResponse(model, st, a, 1000 * T, 2000, {}, 500);
        QCOMPARE(cut.status, Status::Timeout);
        QVERIFY2(cut.reason.find("after 500 steps") != std::string::npos, cut.reason.c_str());
    }

    /// The GUI monkey (seed 13, its CTest run) found a free response with a typed initial
    /// displacement of 1e-303 stepping at 1e-9 s for minutes in the GUI thread (the design it had
    /// edited into is not rebuilt here; the monkey run is the regression). Here: such a request
    /// comes back sampled and at rest at the operating point.
    void subRoundOffInitialDisplacementReturns() {
        // driver-seat: a balanced preload against oblique springs, so F carries round-off.
        Design d;
        d.payload.mass = 80;
        d.viscousDamping = 60;
        d.range = {-0.06, 0.06};
        ElementData spring;
        spring.type = "linear_spring";
        spring.numbers = {{"stiffness", 9128}};
        spring.balance = {"preload"};
        ElementData oblique;
        oblique.type = "oblique_springs";
        oblique.numbers = {{"count", 2}, {"stiffness", 2000}, {"free_length", 0.15}, {"span", 0.0602}};
        d.original = {spring};
        d.added = {oblique};
        const Model m = Model::build(d);
        const StaticResult st = analyzeStatics(m);
        QVERIFY(st.operatingPoint);
        const FreeResponse fr = freeResponse(m, st, 1e-303);
        QCOMPARE(fr.status, Status::Ok);
        QCOMPARE(fr.q.size(), std::size_t(2000));
        for (double q : fr.q)
            QVERIFY(std::abs(q - st.operatingPoint->q) < 1e-12);
    }
};

QTEST_APPLESS_MAIN(TestDynamics)
#include "test_dynamics.moc"
