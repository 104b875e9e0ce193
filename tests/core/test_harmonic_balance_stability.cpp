// Harmonic-balance stability and the bundled examples that once disagreed, against
// computations written here: the Floquet multipliers of each HB point from a monodromy matrix
// integrated in this file (Dormand–Prince, tight tolerances) against the production Hill
// determinants; long direct integrations of the equation of motion started on the HB orbits;
// the stepped sine on a grid fine enough to resolve a narrow hysteresis; the linear closed form.
#include "analysis/Dynamics.hpp"
#include "analysis/HarmonicBalance.hpp"
#include "analysis/ForceField.hpp"
#include "analysis/HbSystem.hpp"
#include "model/Catalogue.hpp"
#include "support/Designs.h"

#include <QtTest>

#include <boost/numeric/odeint.hpp>

#include <cmath>
#include <complex>
#include <numbers>
#include <random>
#include <vector>

using namespace isolab;

namespace {
constexpr double kPi = std::numbers::pi;
namespace odeint = boost::numeric::odeint;

/// resources/examples/carrella-qzs.isolab (default grid 0.05–20 Hz, 200 points).
Design carrellaExample() { return test::carrellaQzs(); }


HbBranch traceHb(const Model& m, int harmonics = 7) {
    FrfOptions o;
    o.method = FrfMethod::HarmonicBalance;
    o.harmonics = harmonics;
    return traceHarmonicBalance(m, analyzeStatics(m), o);
}

/// Floquet multipliers of an HB orbit: the monodromy of A ξ'' + c ξ' + K(q_op + z(t)) ξ = 0
/// over one period, both columns integrated at once by adaptive Dormand–Prince.
std::array<std::complex<double>, 2> monodromy(const Model& m, const StaticResult& st,
                                              const HbPoint& p) {
    using State = std::array<double, 4>;
    const double A = st.operatingPoint->inertia, c = m.design().viscousDamping;
    const double qOp = st.operatingPoint->q;
    auto sys = [&](const State& s, State& ds, double t) {
        const double K = m.eval(Group::Total, qOp + hbState(p, t)[0]).K;
        ds[0] = s[1];
        ds[1] = -(c * s[1] + K * s[0]) / A;
        ds[2] = s[3];
        ds[3] = -(c * s[3] + K * s[2]) / A;
    };
    State s{1, 0, 0, 1};
    const double T = 1 / p.frequencyHz;
    // ξ' scaled by T: the columns then have comparable sizes.
    odeint::integrate_adaptive(odeint::make_controlled(1e-11, 1e-11, odeint::runge_kutta_dopri5<State>()),
                               sys, s, 0.0, T, T / 400);
    const double tr = s[0] + s[3], det = s[0] * s[3] - s[1] * s[2];
    const std::complex<double> disc = std::sqrt(std::complex<double>(0.25 * tr * tr - det));
    return {0.5 * tr + disc, 0.5 * tr - disc};
}

double largest(const std::array<std::complex<double>, 2>& mu) {
    return std::max(std::abs(mu[0]), std::abs(mu[1]));
}

/// Hill (production) against the monodromy at every point: the largest |multiplier| within
/// `tol`, the same stable/unstable verdict wherever the monodromy's is clear by more than
/// `tol`, and instability exactly between the two folds (in arc-length order).
void checkHillAgainstFloquet(const Design& d, double tol) {
    const Model m = Model::build(d);
    const StaticResult st = analyzeStatics(m);
    const HbBranch b = traceHb(m);
    QCOMPARE(b.status, Status::Ok);
    QCOMPARE(b.folds.size(), std::size_t(2));
    double worst = 0;
    int unstable = 0;
    for (std::size_t i = 0; i < b.points.size(); ++i) {
        const HbPoint& p = b.points[i];
        const auto mono = monodromy(m, st, p);
        const double f = largest(mono), h = largest(p.multipliers);
        worst = std::max(worst, std::abs(f - h));
        QVERIFY2(std::abs(f - h) < tol,
                 qPrintable(QString("%1 Hz: Hill %2, Floquet %3").arg(p.frequencyHz).arg(h).arg(f)));
        // tr M and det M fix both multipliers (near a double multiplier |μ| is √ sensitive
        // to tr, so tr is the sharper comparison).
        const double trF = (mono[0] + mono[1]).real(), trH = (p.multipliers[0] + p.multipliers[1]).real();
        QVERIFY2(std::abs(trF - trH) < 0.5 * tol * std::max(1.0, std::abs(trF)),
                 qPrintable(QString("%1 Hz: tr Hill %2, Floquet %3").arg(p.frequencyHz).arg(trH).arg(trF)));
        QVERIFY(std::abs(std::abs(mono[0] * mono[1]) / std::abs(p.multipliers[0] * p.multipliers[1]) - 1) < 1e-6);
        if (std::abs(f - 1) > tol)
            QVERIFY2(p.stable == (f < 1),
                     qPrintable(QString("%1 Hz: Floquet %2").arg(p.frequencyHz).arg(f)));
        const bool middle = i > b.folds[0].before && i <= b.folds[1].before;
        QVERIFY2(p.stable == !middle, qPrintable(QString("point %1 at %2 Hz").arg(i).arg(p.frequencyHz)));
        unstable += middle ? 1 : 0;
    }
    QVERIFY(unstable >= 5);
    qInfo("%zu points, %d unstable, max | |mu|Hill - |mu|Floquet | = %.2e", b.points.size(),
          unstable, worst);
}

/// T = |X1|/Y and the fundamental of z over the last period of a direct integration of
/// A z'' + c z' + F(q_op + z) − F(q_op) = A Y ω² sin ωt from z(0), z'(0), `periods` periods.
std::array<double, 2> integrateBase(const Model& m, const StaticResult& st, double fHz,
                                    std::array<double, 2> s, int periods) {
    using State = std::array<double, 2>;
    const double A = st.operatingPoint->inertia, c = m.design().viscousDamping;
    const double qOp = st.operatingPoint->q, fOp = m.eval(Group::Total, qOp).F;
    const double Y = m.design().excitation.amplitude, w = 2 * kPi * fHz, T = 1 / fHz;
    auto sys = [&](const State& x, State& dx, double t) {
        dx[0] = x[1];
        dx[1] = (A * Y * w * w * std::sin(w * t) - c * x[1] - (m.eval(Group::Total, qOp + x[0]).F - fOp)) / A;
    };
    auto stepper = odeint::make_dense_output(1e-10, 1e-10, odeint::runge_kutta_dopri5<State>());
    State x = s;
    odeint::integrate_adaptive(stepper, sys, x, 0.0, (periods - 1) * T, T / 200);
    // The last period by the trapezoidal rule on 400 samples (spectral for a periodic z).
    double a = 0, b = 0;
    const int n = 400;
    const double t0 = (periods - 1) * T;
    for (int j = 0; j < n; ++j) {
        const double t = t0 + T * j / n;
        odeint::integrate_adaptive(stepper, sys, x, j == 0 ? t0 : t - T / n, t, T / 200);
        a += 2.0 / n * x[0] * std::cos(w * t);
        b += 2.0 / n * x[0] * std::sin(w * t);
    }
    return {std::hypot(a, b + Y) / Y, std::hypot(a, b)}; // x = z + Y sin ωt
}

} // namespace

class TestHarmonicBalanceStability : public QObject {
    Q_OBJECT
private slots:
    void hillAgreesWithFloquetAlongCarrellaQzs() { checkHillAgainstFloquet(carrellaExample(), 1e-3); }

    void hillAgreesWithFloquetAlongDuffing() { checkHillAgainstFloquet(test::nlvibDuffing(), 1e-3); }

    void hillFindsPeriodDoublingLikeTheMonodromy() {
        // A prescribed orbit z = a cos ωt in a quadratic-stiffness well (K = 1 + 2 k2 z, mass 1,
        // c = 0.05): the variational equation is a damped Mathieu equation with a cos ωt
        // modulation, whose first tongue (ω ≈ 2 √K̄) has real multipliers below −1. Not an HB
        // solution: Hill's determinants need only K along the orbit.
        Design d;
        d.payload.mass = 1;
        d.payload.orientation = Orientation::Horizontal;
        ElementData p = defaultElement("polynomial");
        p.numbers = {{"k1", 1.0}, {"k2", 0.5}, {"k3", 0}, {"k5", 0}};
        d.original.push_back(p);
        d.viscousDamping = 0.05;
        d.range = {-1.5, 1.5};
        d.excitation = {0.001, 0.1, 1, 10};
        d.excitation.kind = ExcitationKind::Force;
        d.excitation.force = 1;
        const Model m = Model::build(d);
        const StaticResult st = analyzeStatics(m);
        const double a = 0.5;
        int doubling = 0, complexPair = 0;
        for (double w : {1.4, 1.8, 1.9, 2.0, 2.1, 2.2, 2.6}) {
            const detail::HbSystem sys(m, st, 7, true, 1.0, 1 / (2 * kPi), 0.01);
            Eigen::VectorXd y = Eigen::VectorXd::Zero(sys.unknowns() + 1);
            y[1] = a / sys.length();
            y[sys.unknowns()] = sys.mu(w);
            const auto hill = sys.hill(y);
            HbPoint pt;
            pt.frequencyHz = w / (2 * kPi);
            pt.coefficients.assign(static_cast<std::size_t>(sys.unknowns()), 0.0);
            pt.coefficients[1] = a;
            const auto mono = monodromy(m, st, pt);
            for (int k = 0; k < 2; ++k) {
                // Same multipliers (as a set: sorted by real part).
                const auto h = std::minmax(hill[0], hill[1], [](auto x, auto z) { return x.real() < z.real(); });
                const auto f = std::minmax(mono[0], mono[1], [](auto x, auto z) { return x.real() < z.real(); });
                const std::complex<double> hk = k ? h.second : h.first, fk = k ? f.second : f.first;
                QVERIFY2(std::abs(hk - fk) < 1e-3 * std::max(1.0, std::abs(fk)),
                         qPrintable(QString("ω %1: Hill %2%3i, monodromy %4%5i").arg(w).arg(hk.real()).arg(hk.imag()).arg(fk.real()).arg(fk.imag())));
            }
            const bool pd = mono[0].imag() == 0 && std::min(mono[0].real(), mono[1].real()) < -1;
            doubling += pd ? 1 : 0;
            complexPair += mono[0].imag() != 0 ? 1 : 0;
        }
        QVERIFY(doubling >= 2);
        QVERIFY(complexPair >= 2);
    }

    void coarseStepKeepsTheFoldsAndTheirStability() {
        // FrfOptions::hbStepScale (interactive use): fewer points, the same refined folds.
        const Model m = Model::build(carrellaExample());
        const StaticResult st = analyzeStatics(m);
        FrfOptions o;
        o.method = FrfMethod::HarmonicBalance;
        const FrfResult fine = computeFrf(m, st, o);
        o.hbStepScale = 4;
        const FrfResult coarse = computeFrf(m, st, o);
        QCOMPARE(coarse.status, Status::Ok);
        QVERIFY2(coarse.up.frequencyHz.size() * 2 < fine.up.frequencyHz.size(),
                 qPrintable(QString("%1 vs %2 points").arg(coarse.up.frequencyHz.size()).arg(fine.up.frequencyHz.size())));
        QCOMPARE(coarse.folds.size(), fine.folds.size());
        for (std::size_t i = 0; i < fine.folds.size(); ++i) {
            QVERIFY(std::abs(coarse.folds[i].frequencyHz / fine.folds[i].frequencyHz - 1) < 1e-6);
            QCOMPARE(coarse.folds[i].jumpDown, fine.folds[i].jumpDown);
        }
        QVERIFY(std::abs(*coarse.summary.jumpDownHz / *fine.summary.jumpDownHz - 1) < 1e-6);
        QVERIFY(std::abs(*coarse.summary.jumpUpHz / *fine.summary.jumpUpHz - 1) < 1e-6);
        for (std::size_t i = 0; i < coarse.up.frequencyHz.size(); ++i) {
            const bool middle = i > coarse.folds[0].before && i <= coarse.folds[1].before;
            QVERIFY(coarse.up.stable[i] == !middle);
        }
    }

    void seriesNegativeStiffnessIsBistableBetweenTheFolds() {
        // The HB folds (0.4563 and 0.4661 Hz) lie between two points of the default grid
        // (0.4557, 0.4680 Hz), so the stepped sine on that grid sees the same T up and down
        // and reports no jump. Both HB stable branches are real: started on either, a long
        // direct integration at a frequency between the folds stays on it.
        const Model m = Model::build(test::seriesNegativeStiffness());
        const StaticResult st = analyzeStatics(m);
        const HbBranch b = traceHb(m);
        QCOMPARE(b.status, Status::Ok);
        QCOMPARE(b.folds.size(), std::size_t(2));
        const double fDown = b.folds[0].frequencyHz, fUp = b.folds[1].frequencyHz;
        QVERIFY(b.folds[0].jumpDown && !b.folds[1].jumpDown);
        QVERIFY2(fDown > 0.4557 && fDown < 0.4680 && fUp > 0.4557 && fUp < 0.4680,
                 qPrintable(QString("%1, %2").arg(fDown).arg(fUp)));
        const double fMid = 0.5 * (fDown + fUp);
        // The stable HB points nearest fMid on the upper and on the lower branch.
        std::size_t upper = 0, lower = b.points.size() - 1;
        for (std::size_t i = 0; i <= b.folds[0].before; ++i)
            if (std::abs(b.points[i].frequencyHz - fMid) < std::abs(b.points[upper].frequencyHz - fMid))
                upper = i;
        for (std::size_t i = b.folds[1].before + 1; i < b.points.size(); ++i)
            if (std::abs(b.points[i].frequencyHz - fMid) < std::abs(b.points[lower].frequencyHz - fMid))
                lower = i;
        for (std::size_t idx : {upper, lower}) {
            const HbPoint& p = b.points[idx];
            QVERIFY(p.stable);
            // At the point's own frequency, from its state, 150 periods (the transient decays
            // by e^{−ζωn t}, ζωn ≈ 0.2 /s: 1e-6 after ~70 s).
            const auto [T, Z] = integrateBase(m, st, p.frequencyHz, hbState(p, 0), 150);
            QVERIFY2(std::abs(T / p.transmissibility - 1) < 1e-4,
                     qPrintable(QString("%1 Hz: time %2, HB %3").arg(p.frequencyHz).arg(T).arg(p.transmissibility)));
            QVERIFY(std::abs(Z / p.responseAmplitude - 1) < 1e-4);
        }
        QVERIFY(b.points[upper].transmissibility > 2 * b.points[lower].transmissibility);
        // The stepped sine on a 1 mHz grid resolves the hysteresis: the same jumps to 0.1 %.
        FrfOptions o;
        o.method = FrfMethod::Time;
        for (int i = 0; i <= 25; ++i)
            o.frequenciesHz.push_back(0.45 + 0.001 * i);
        const FrfResult td = computeFrf(m, st, o);
        QCOMPARE(td.status, Status::Ok);
        QVERIFY(td.summary.jumpDownHz && td.summary.jumpUpHz);
        QVERIFY2(std::abs(*td.summary.jumpDownHz / fDown - 1) < 1e-3,
                 qPrintable(QString("%1 vs %2").arg(*td.summary.jumpDownHz).arg(fDown)));
        QVERIFY2(std::abs(*td.summary.jumpUpHz / fUp - 1) < 1e-3,
                 qPrintable(QString("%1 vs %2").arg(*td.summary.jumpUpHz).arg(fUp)));
    }

    void forceFieldBatchAgreesWithItsOnePointReads() {
        // HbSystem reads its samples through the batch (eight Chebyshev recurrences side by
        // side, the trailing terms at the rounding floor skipped); it must agree with the
        // one-point read the time domain uses far inside the fit's own tolerance (1e-12 of the
        // force scale), inside the well and on the linear extension past the bounds.
        for (const Design& d : {test::seriesNegativeStiffness(), carrellaExample(), test::nlvibDuffing()}) {
            const Model m = Model::build(d);
            const StaticResult st = analyzeStatics(m);
            const detail::ForceField field(m, detail::wellBounds(m, st));
            QVERIFY(field.approximated());
            const double lo = field.bounds().lo, hi = field.bounds().hi;
            std::vector<double> q;
            for (int i = 0; i <= 201; ++i) // 202 points: the last batch of eight is partial
                q.push_back(lo + (hi - lo) * (-0.1 + 1.2 * i / 201.0));
            std::vector<double> f(q.size()), k(q.size()), f1(q.size()), k1(q.size());
            field.forceStiffness(q.data(), f.data(), k.data(), q.size());
            double fScale = 0, kScale = 0;
            for (std::size_t i = 0; i < q.size(); ++i) {
                field.forceStiffness(q[i], f1[i], k1[i]);
                fScale = std::max(fScale, std::abs(f1[i]));
                kScale = std::max(kScale, std::abs(k1[i]));
            }
            for (std::size_t i = 0; i < q.size(); ++i) {
                // Past the bounds f extends with K: K's difference times the distance adds.
                const double past = std::max({0.0, lo - q[i], q[i] - hi});
                QVERIFY2(std::abs(f[i] - f1[i]) <= 1e-14 * fScale + 1e-13 * kScale * past &&
                             std::abs(k[i] - k1[i]) <= 1e-13 * kScale,
                         qPrintable(QString("q = %1: batch %2, %3; one point %4, %5")
                                        .arg(q[i], 0, 'g', 17).arg(f[i], 0, 'g', 17)
                                        .arg(k[i], 0, 'g', 17).arg(f1[i], 0, 'g', 17)
                                        .arg(k1[i], 0, 'g', 17)));
            }
        }
    }

    void smallLuAgreesWithEigen() {
        // The continuation's hand-written 16 × 16 LU (and Eigen's for other sizes) against
        // Eigen's full-pivoting LU: solutions and determinants, on random matrices and on one
        // whose first pivot is zero (row exchanges needed).
        std::mt19937_64 rng(5);
        std::uniform_real_distribution<double> u(-1, 1);
        for (const int n : {16, 15, 17})
            for (int trial = 0; trial < 20; ++trial) {
                Eigen::MatrixXd a(n, n);
                for (Eigen::Index i = 0; i < a.size(); ++i)
                    a.data()[i] = u(rng);
                if (trial == 0)
                    a(0, 0) = 0;
                Eigen::VectorXd b(n), x;
                for (int i = 0; i < n; ++i)
                    b[i] = u(rng);
                detail::SmallLu lu;
                lu.compute(a);
                lu.solve(b, x);
                const Eigen::FullPivLU<Eigen::MatrixXd> ref(a);
                const Eigen::VectorXd xr = ref.solve(b);
                QVERIFY2((x - xr).lpNorm<Eigen::Infinity>() <= 1e-10 * xr.lpNorm<Eigen::Infinity>(),
                         qPrintable(QString("n = %1, trial %2").arg(n).arg(trial)));
                const double det = ref.determinant();
                const detail::LogDet d = lu.logDet();
                QCOMPARE(d.sign, det < 0 ? -1.0 : 1.0);
                QVERIFY(std::abs(d.logAbs - std::log(std::abs(det))) < 1e-10);
            }
    }

    void lacosteTracesFromItsLowestFrequency() {
        // f_min = fn/10: the force is a difference of ~5 N·m moments, far above the 2.5e-6 N·m
        // residual scale, so Newton stops at the rounding floor instead of a fixed 1e-11.
        const Model m = Model::build(test::lacosteExample());
        const StaticResult st = analyzeStatics(m);
        FrfOptions o;
        o.method = FrfMethod::HarmonicBalance;
        const FrfResult r = computeFrf(m, st, o);
        QCOMPARE(r.status, Status::Ok);
        QCOMPARE(r.up.frequencyHz.front(), 0.005);
        QVERIFY(std::abs(r.up.frequencyHz.back() / 2.0 - 1) < 1e-12);
        // Far below and far above resonance the stroke is tiny: the linear closed form.
        const double K = st.operatingPoint->stiffness, A = st.operatingPoint->inertia, c = 0.002;
        int compared = 0;
        for (std::size_t i = 0; i < r.up.frequencyHz.size(); ++i) {
            const double f = r.up.frequencyHz[i], w = 2 * kPi * f;
            if (f > 0.02 && f < 0.5)
                continue;
            const double T = std::hypot(K, c * w) / std::hypot(K - A * w * w, c * w);
            QVERIFY2(std::abs(r.up.transmissibility[i] / T - 1) < 1e-5,
                     qPrintable(QString("%1 Hz: HB %2, linear %3").arg(f).arg(r.up.transmissibility[i]).arg(T)));
            ++compared;
        }
        QVERIFY(compared > 50);
        // The resonance (ζ = 0.013, narrower than a grid step): a 4 mrad stroke is still nearly
        // linear, so the summary peak is the closed form's (the stepped sine's grid shows 27.6).
        const FrfResult lin = linearFrf(m, st, o);
        QVERIFY2(std::abs(*r.summary.peakTransmissibility / *lin.summary.peakTransmissibility - 1) < 1e-3,
                 qPrintable(QString("HB %1, linear %2").arg(*r.summary.peakTransmissibility).arg(*lin.summary.peakTransmissibility)));
        QVERIFY(std::abs(*r.summary.peakFrequencyHz / *lin.summary.peakFrequencyHz - 1) < 1e-3);
        // At the peak (a stroke of ~4 mrad) a direct integration from the HB orbit stays on it.
        const HbBranch b = traceHb(m);
        std::size_t peak = 0;
        for (std::size_t i = 0; i < b.points.size(); ++i)
            if (b.points[i].transmissibility > b.points[peak].transmissibility)
                peak = i;
        const HbPoint& p = b.points[peak];
        const auto [T, Z] = integrateBase(m, st, p.frequencyHz, hbState(p, 0), 20);
        QVERIFY2(std::abs(T / p.transmissibility - 1) < 1e-3,
                 qPrintable(QString("%1 Hz: time %2, HB %3").arg(p.frequencyHz).arg(T).arg(p.transmissibility)));
        QVERIFY(p.stable);
        Q_UNUSED(Z);
    }
};

QTEST_GUILESS_MAIN(TestHarmonicBalanceStability)
#include "test_harmonic_balance_stability.moc"
