// Random excitation and comfort (SPEC §1.5) against independent results: the ISO 2631-1
// weighting tables, spectral integrals written here, the time-domain run against the linear
// figures, Gaussian VDV, a Welch estimate of the synthesized series, and a VC class built to a
// known answer.
#include "support/Designs.h"
#include "support/StatusCompare.h"
#include "analysis/Comfort.hpp"
#include "analysis/Dynamics.hpp"

#include <QtTest>

#include <atomic>
#include <cmath>
#include <complex>
#include <numbers>

using namespace isolab;

namespace {
constexpr double kPi = std::numbers::pi;
using cd = std::complex<double>;

// ISO 2631-1 Table 3 (nominal one-third-octave frequencies), factors ×1000.
const std::vector<std::array<double, 2>> kWkTable = {
    {0.5, 418},  {0.63, 459}, {0.8, 477},  {1, 482},    {1.25, 484}, {1.6, 494},
    {2, 531},    {2.5, 631},  {3.15, 804}, {4, 967},    {5, 1039},   {6.3, 1054},
    {8, 1036},   {10, 988},   {12.5, 902}, {16, 768},   {20, 636},   {25, 513},
    {31.5, 405}, {40, 314},   {50, 246},   {63, 186},   {80, 132}};
const std::vector<std::array<double, 2>> kWdTable = {
    {0.5, 853}, {0.63, 944}, {0.8, 992}, {1, 1011},  {1.25, 1008}, {1.6, 968},
    {2, 890},   {2.5, 776},  {3.15, 642}, {4, 512},  {5, 409},     {6.3, 323},
    {8, 253},   {10, 202},   {12.5, 161}, {16, 125}, {20, 100}};

// The weighting written out again from ISO 2631-1 Annex A (products of the four transfer
// functions), independent of IsoWeighting.cpp's section table.
double isoWk(double f) {
    const cd s(0, 2 * kPi * f);
    auto w = [](double hz) { return 2 * kPi * hz; };
    const double q = 1 / std::sqrt(2.0);
    const cd hl = s * s / (s * s + w(0.4) / q * s + w(0.4) * w(0.4));
    const cd hh = 1.0 / (1.0 + std::sqrt(2.0) * s / w(100) + s * s / (w(100) * w(100)));
    const cd ht = (1.0 + s / w(12.5)) / (1.0 + s / (0.63 * w(12.5)) + s * s / (w(12.5) * w(12.5)));
    const cd hs = (1.0 + s / (0.91 * w(2.37)) + s * s / (w(2.37) * w(2.37))) /
                  (1.0 + s / (0.91 * w(3.35)) + s * s / (w(3.35) * w(3.35))) *
                  (w(2.37) * w(2.37)) / (w(3.35) * w(3.35));
    return std::abs(hl * hh * ht * hs);
}

// m = 10 kg on k = 4000 N/m (fn = 3.183 Hz), vertical, ζ.
Design linearDesign(double zeta, PsdPoints psd, double duration = 60) {
    Design d = test::linearSpringMass(zeta);
    RandomExcitation r;
    r.psd = std::move(psd);
    r.duration = duration;
    r.seed = 7;
    d.excitation.random = r;
    return d;
}

// A spectrum with corners and slopes: rises to 2 Hz, flat to 8, falls to 25 Hz.
PsdPoints shapedPsd(double level) {
    return {{1.0, 0.2 * level}, {2.0, level}, {8.0, level}, {25.0, 0.05 * level}};
}

// Radix-2 FFT written here for the Welch estimate (recursive, independent of the core's).
void fftRec(std::vector<cd>& a) {
    const std::size_t n = a.size();
    if (n == 1)
        return;
    std::vector<cd> even(n / 2), odd(n / 2);
    for (std::size_t i = 0; i < n / 2; ++i) {
        even[i] = a[2 * i];
        odd[i] = a[2 * i + 1];
    }
    fftRec(even);
    fftRec(odd);
    for (std::size_t k = 0; k < n / 2; ++k) {
        const cd t = std::polar(1.0, -2 * kPi * double(k) / double(n)) * odd[k];
        a[k] = even[k] + t;
        a[k + n / 2] = even[k] - t;
    }
}

// One-sided Welch PSD, Hann window, 50 % overlap; returns {estimate per bin, segment count}.
std::pair<std::vector<double>, int> welch(const std::vector<double>& x, double fs, std::size_t m) {
    std::vector<double> win(m), est(m / 2 + 1, 0.0);
    double u = 0;
    for (std::size_t i = 0; i < m; ++i) {
        win[i] = 0.5 - 0.5 * std::cos(2 * kPi * double(i) / double(m));
        u += win[i] * win[i];
    }
    int segs = 0;
    for (std::size_t start = 0; start + m <= x.size(); start += m / 2, ++segs) {
        std::vector<cd> a(m);
        for (std::size_t i = 0; i < m; ++i)
            a[i] = x[start + i] * win[i];
        fftRec(a);
        for (std::size_t k = 0; k <= m / 2; ++k)
            est[k] += 2 * std::norm(a[k]) / (fs * u);
    }
    for (double& e : est)
        e /= segs;
    return {est, segs};
}

} // namespace

class TestComfort : public QObject {
    Q_OBJECT
private slots:
    void weightingTables() {
        QCOMPARE_LT(std::abs(weightingMagnitude(Weighting::Wk, 1.0) - 0.482), 1e-3);
        QCOMPARE_LT(std::abs(weightingMagnitude(Weighting::Wk, 6.3) - 1.054), 1e-3);
        QCOMPARE_LT(std::abs(weightingMagnitude(Weighting::Wd, 1.0) - 1.011), 1e-3);
        QCOMPARE_LT(std::abs(weightingMagnitude(Weighting::Wd, 4.0) - 0.512), 1e-3);
        for (const auto& [f, v] : kWkTable)
            QVERIFY2(std::abs(weightingMagnitude(Weighting::Wk, f) - v / 1000) < 1e-3,
                     qPrintable(QString("Wk at %1 Hz: %2").arg(f).arg(weightingMagnitude(Weighting::Wk, f))));
        for (const auto& [f, v] : kWdTable)
            QVERIFY2(std::abs(weightingMagnitude(Weighting::Wd, f) - v / 1000) < 1e-3,
                     qPrintable(QString("Wd at %1 Hz: %2").arg(f).arg(weightingMagnitude(Weighting::Wd, f))));
        // The Annex A form written in the test (normalised step, gain restored) agrees closely.
        for (double f = 0.1; f < 400; f *= 1.1)
            QCOMPARE_LT(std::abs(weightingMagnitude(Weighting::Wk, f) / isoWk(f) - 1), 1e-12);
    }

    void digitalAgainstContinuous() {
        for (Weighting w : {Weighting::Wk, Weighting::Wd}) {
            for (double fs : {256.0, 1024.0, 1748.0}) {
                // The bilinear transform's error grows as (f/fs)²: below 0.6 % up to fs/25 (the
                // time-domain run samples at 16 × the top of the spectrum), 0.15 % up to fs/50.
                const DigitalWeighting d(w, fs);
                double worst25 = 0, worst50 = 0;
                for (double f = 0.05; f <= fs / 25; f *= 1.01) {
                    const double e = std::abs(d.magnitude(f) / weightingMagnitude(w, f) - 1);
                    worst25 = std::max(worst25, e);
                    if (f <= fs / 50)
                        worst50 = std::max(worst50, e);
                }
                QVERIFY2(worst25 < 6e-3 && worst50 < 1.5e-3,
                         qPrintable(QString("%1 at fs %2: %3, %4").arg(toString(w)).arg(fs)
                                        .arg(worst25).arg(worst50)));
            }
            // Filtering a sine gives the magnitude: the recursion is the transfer function.
            DigitalWeighting d(w, 512);
            const double f = 4.0;
            double peak = 0;
            for (int i = 0; i < 512 * 30; ++i) {
                const double y = d.process(std::sin(2 * kPi * f * i / 512.0));
                if (i > 512 * 20)
                    peak = std::max(peak, std::abs(y));
            }
            QCOMPARE_LT(std::abs(peak / d.magnitude(f) - 1), 2e-3);
        }
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, DigitalWeighting(Weighting::Wk, 200));
    }

    void psdInterpolation() {
        const PsdPoints p{{1, 1e-2}, {10, 1e-4}, {100, 1e-4}};
        QCOMPARE(psdValue(p, 0.5), 0.0);
        QCOMPARE(psdValue(p, 101), 0.0);
        QCOMPARE_LT(std::abs(psdValue(p, std::sqrt(10.0)) / 1e-3 - 1), 1e-12); // log–log midpoint
        QCOMPARE_LT(std::abs(psdValue(p, 50) / 1e-4 - 1), 1e-12);
        // ∫ 1e-2 f⁻² df over 1…10 = 1e-2 (1 − 0.1) = 9e-3, plus 1e-4 · 90.
        QCOMPARE_LT(std::abs(psdIntegral(p) / (9e-3 + 9e-3) - 1), 1e-12);
    }

    void linearAgainstIntegral() {
        const double zeta = 0.1;
        const Design d = linearDesign(zeta, shapedPsd(0.05));
        const Model m = Model::build(d);
        const StaticResult st = analyzeStatics(m);
        const ComfortResult r = linearComfort(m, st, Weighting::Wk);
        QCOMPARE(r.status, Status::Ok);
        // The integrals again, by the trapezoid rule on a fine log grid, with H written here.
        const double k = 4000, mass = 10, c = d.viscousDamping;
        double base = 0, pay = 0, bw = 0, pw = 0, z = 0;
        const int n = 200000;
        const double f0 = 1, f1 = 25;
        double prevF = f0;
        std::array<double, 5> prev{};
        for (int i = 0; i <= n; ++i) {
            const double f = f0 * std::pow(f1 / f0, double(i) / n);
            const double w = 2 * kPi * f;
            const cd h = cd(k, c * w) / cd(k - mass * w * w, c * w);
            const cd zr = -mass / cd(k - mass * w * w, c * w); // z / ÿ
            const double s = psdValue(d.excitation.random->psd, f), wk2 = isoWk(f) * isoWk(f);
            const std::array<double, 5> g{s, std::norm(h) * s, wk2 * s, wk2 * std::norm(h) * s,
                                          std::norm(zr) * s};
            if (i > 0) {
                const double df = f - prevF;
                base += 0.5 * (g[0] + prev[0]) * df;
                pay += 0.5 * (g[1] + prev[1]) * df;
                bw += 0.5 * (g[2] + prev[2]) * df;
                pw += 0.5 * (g[3] + prev[3]) * df;
                z += 0.5 * (g[4] + prev[4]) * df;
            }
            prev = g;
            prevF = f;
        }
        QCOMPARE_LT(std::abs(r.baseRms / std::sqrt(base) - 1), 1e-6);
        QCOMPARE_LT(std::abs(r.payloadRms / std::sqrt(pay) - 1), 1e-6);
        QCOMPARE_LT(std::abs(r.baseWeightedRms / std::sqrt(bw) - 1), 1e-6);
        QCOMPARE_LT(std::abs(r.payloadWeightedRms / std::sqrt(pw) - 1), 1e-6);
        QCOMPARE_LT(std::abs(r.strokeRms / std::sqrt(z) - 1), 1e-6);
        QCOMPARE_LT(std::abs(r.seatPercent - 100 * std::sqrt(pw / bw)), 1e-4);
        // Narrow resonance (ζ = 0.005): still integrated accurately (breaks at fn).
        const Design d2 = linearDesign(0.005, {{1, 0.01}, {20, 0.01}});
        const Model m2 = Model::build(d2);
        const ComfortResult r2 = linearComfort(m2, analyzeStatics(m2), Weighting::Wk);
        // White base PSD S0 through an SDOF: ∫|H|² df ≈ S0 π fn (1 + 4ζ²)/(4ζ) over all f; the
        // band 1…20 Hz holds all but the tails: compare with the trapezoid on a fine grid.
        double pay2 = 0;
        const double c2 = d2.viscousDamping;
        for (int i = 0; i < n; ++i) {
            const double fa = 1 + 19.0 * i / n, fb = 1 + 19.0 * (i + 1) / n;
            auto h2 = [&](double f) {
                const double w = 2 * kPi * f;
                return std::norm(cd(k, c2 * w) / cd(k - mass * w * w, c2 * w));
            };
            pay2 += 0.5 * (h2(fa) + h2(fb)) * (fb - fa) * 0.01;
        }
        QCOMPARE_LT(std::abs(r2.payloadRms / std::sqrt(pay2) - 1), 1e-5);
    }

    void timeAgainstLinear() {
        const Design d = linearDesign(0.1, shapedPsd(0.05), 60);
        const Model m = Model::build(d);
        const StaticResult st = analyzeStatics(m);
        const ComfortResult r = computeComfort(m, st, Weighting::Wk, true);
        QVERIFY(r.time);
        const ComfortTime& t = *r.time;
        QCOMPARE(t.status, Status::Ok);
        QVERIFY(!t.escaped);
        const double e = std::abs(t.payloadWeightedRms / r.payloadWeightedRms - 1);
        const double eb = std::abs(t.baseWeightedRms / r.baseWeightedRms - 1);
        qInfo("a_w time %.5f vs linear %.5f (%.3f %%); base %.5f vs %.5f (%.3f %%); stroke max %.4g"
              " vs rms %.4g", t.payloadWeightedRms, r.payloadWeightedRms, 100 * e,
              t.baseWeightedRms, r.baseWeightedRms, 100 * eb, t.strokeMax, r.strokeRms);
        QCOMPARE_LT(e, 0.05);
        QCOMPARE_LT(eb, 0.05);
        QCOMPARE_LT(std::abs(t.seatPercent / r.seatPercent - 1), 0.05);
        // Gaussian response: E a⁴ = 3σ⁴, so VDV = (∫ a_w⁴ dt)^¼ ≈ a_w (3T)^¼.
        const double vdvGauss = t.payloadWeightedRms * std::pow(3 * t.duration, 0.25);
        qInfo("VDV %.5f vs Gaussian %.5f; crest factor %.3f", t.vdv, vdvGauss, t.crestFactor);
        QCOMPARE_LT(std::abs(t.vdv / vdvGauss - 1), 0.10);
        // A Gaussian record of ~10⁴ independent values peaks at 3…5 σ.
        QVERIFY(t.crestFactor > 2.5 && t.crestFactor < 6);
        QVERIFY(t.strokeMax > 2 * r.strokeRms && t.strokeMax < 6 * r.strokeRms);
        // Reproducible for a seed, different for another.
        const ComfortTime again = timeComfort(m, st, Weighting::Wk);
        QCOMPARE(again.vdv, t.vdv);
        Design d2 = d;
        d2.excitation.random->seed = 8;
        const Model m2 = Model::build(d2);
        const ComfortTime other = timeComfort(m2, analyzeStatics(m2), Weighting::Wk);
        QVERIFY(other.vdv != t.vdv);
        QCOMPARE_LT(std::abs(other.payloadWeightedRms / r.payloadWeightedRms - 1), 0.05);
    }

    void synthesizedSeriesHasThePsd() {
        const PsdPoints psd{{2, 1e-3}, {5, 4e-3}, {12, 4e-3}, {40, 1e-4}};
        const double fs = 256;
        const std::size_t n = 1 << 16;
        const std::vector<double> x = synthesizeSeries(psd, fs, n, 42);
        QCOMPARE(synthesizeSeries(psd, fs, n, 42), x);
        double mean = 0, m2 = 0, m4 = 0;
        for (double v : x)
            mean += v / double(n);
        for (double v : x) {
            m2 += (v - mean) * (v - mean) / double(n);
            m4 += std::pow(v - mean, 4) / double(n);
        }
        QCOMPARE_LT(std::abs(mean), 1e-12);
        QCOMPARE_LT(std::abs(m2 / psdIntegral(psd) - 1), 5e-3);
        QCOMPARE_LT(std::abs(m4 / (m2 * m2) - 3), 0.1); // Gaussian kurtosis
        const std::size_t seg = 1024;
        const auto [est, segs] = welch(x, fs, seg);
        // Each Welch bin averages `segs` half-overlapping Hann segments: relative standard
        // error ≈ 1/√(0.95·segs) for a Gaussian process (Welch 1967); 4 σ, in the band's
        // interior where the window's leakage across the corners is negligible.
        const double sigma = 1 / std::sqrt(0.95 * segs);
        double sumEst = 0, sumTarget = 0;
        for (std::size_t k = 0; k <= seg / 2; ++k) {
            const double f = double(k) * fs / double(seg);
            if (f < 2.5 || f > 35)
                continue;
            const double target = psdValue(psd, f);
            QVERIFY2(std::abs(est[k] / target - 1) < 4 * sigma,
                     qPrintable(QString("at %1 Hz: %2 vs %3").arg(f).arg(est[k]).arg(target)));
            sumEst += est[k];
            sumTarget += target;
        }
        QCOMPARE_LT(std::abs(sumEst / sumTarget - 1), 0.02);
        // Zero outside the spectrum.
        QCOMPARE_LT(est[int(60 * seg / fs)], 1e-6 * 4e-3);
    }

    void vcClassOfAKnownFloor() {
        // Constant velocity PSD Sv: band rms² = Sv·fc·(10^0.05 − 10^−0.05), largest in the top
        // band (79.4 Hz). Choose Sv so that the top band is 0.9 × the VC-C limit 12.5 µm/s.
        const double width = std::pow(10.0, 0.05) - std::pow(10.0, -0.05);
        const double top = std::pow(10.0, 1.9);
        const double sv = std::pow(0.9 * 12.5e-6, 2) / (top * width);
        const auto acc = [&](double f) { return std::pow(2 * kPi * f, 2) * sv; };
        Design d = linearDesign(0.1, {{0.5, acc(0.5)}, {100, acc(100)}});
        const Model m = Model::build(d);
        const ComfortResult r = linearComfort(m, analyzeStatics(m), Weighting::Wk);
        QCOMPARE(int(r.vc.bandsHz.size()), 20);
        for (std::size_t i = 0; i < r.vc.bandsHz.size(); ++i)
            QCOMPARE_LT(std::abs(r.vc.baseVelocityRms[i] /
                                     std::sqrt(sv * r.vc.bandsHz[i] * width) - 1), 1e-6);
        QVERIFY(r.vc.baseClass);
        QCOMPARE(QString::fromStdString(vcClassNames()[*r.vc.baseClass]), QString("VC-C"));
        // The isolated payload (fn 3.2 Hz) is far quieter above its resonance, but amplifies at
        // 3.2 Hz: the class is whatever its worst band allows, checked band by band here.
        std::optional<int> expect;
        for (int c = 0; c < 7; ++c) {
            bool ok = true;
            for (std::size_t i = 0; i < 20; ++i) {
                double lim = std::array{50.0, 25.0, 12.5, 6.25, 3.12, 1.56, 0.78}[c] * 1e-6;
                if (c < 2 && r.vc.bandsHz[i] < 8)
                    lim *= 8 / r.vc.bandsHz[i];
                ok = ok && r.vc.payloadVelocityRms[i] <= lim;
            }
            if (!ok)
                break;
            expect = c;
        }
        QCOMPARE(r.vc.payloadClass, expect);
        // VC-A and VC-B allow constant acceleration below 8 Hz: 300 µm/s at 1 Hz passes VC-A
        // (limit 400) but not VC-B (200).
        std::vector<double> v(20, 1e-6);
        v[0] = 300e-6;
        QCOMPARE(vcClassMet(vcBands(), v), std::optional<int>(0));
        v[0] = 500e-6;
        QCOMPARE(vcClassMet(vcBands(), v), std::optional<int>());
    }

    void escapeCancelAndErrors() {
        // A narrow range and a strong spectrum near fn: the payload leaves the range.
        Design d = linearDesign(0.05, {{2, 5}, {5, 5}}, 30);
        d.range = {-0.002, 0.002};
        const Model m = Model::build(d);
        const StaticResult st = analyzeStatics(m);
        const ComfortTime t = timeComfort(m, st, Weighting::Wk);
        QVERIFY(t.escaped);
        QCOMPARE(t.status, Status::Escaped);
        QVERIFY(QString::fromStdString(t.reason).contains("left the design range"));

        std::atomic<bool> cancel{true};
        Progress p;
        p.cancel = &cancel;
        const Design ok = linearDesign(0.1, shapedPsd(0.05), 60);
        const Model mo = Model::build(ok);
        QCOMPARE(timeComfort(mo, analyzeStatics(mo), Weighting::Wk, p).status, Status::Cancelled);

        Design none = ok;
        none.excitation.random.reset();
        const Model mn = Model::build(none);
        QCOMPARE(linearComfort(mn, analyzeStatics(mn), Weighting::Wk).status, Status::NoRandomExcitation);

        auto path = [](const RandomExcitation& r) {
            try {
                validateRandomExcitation(r);
            } catch (const DesignError& e) {
                return QString::fromStdString(e.path());
            }
            return QString();
        };
        RandomExcitation r;
        r.psd = {{1, 1}};
        QCOMPARE(path(r), QString("excitation.random.psd"));
        r.psd = {{1, 1}, {2, 0}};
        QCOMPARE(path(r), QString("excitation.random.psd[1][1]"));
        r.psd = {{1, 1}, {0.5, 1}};
        QCOMPARE(path(r), QString("excitation.random.psd[1][0]"));
        r.psd = {{-1, 1}, {2, 1}};
        QCOMPARE(path(r), QString("excitation.random.psd[0][0]"));
        r.psd = {{1, 1}, {2, 1}};
        QCOMPARE(path(r), QString());
        r.duration = 0;
        QCOMPARE(path(r), QString("excitation.random.duration"));
    }
};

QTEST_GUILESS_MAIN(TestComfort)
#include "test_comfort.moc"
