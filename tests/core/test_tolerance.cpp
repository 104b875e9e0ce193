// Tolerance Monte Carlo (SPEC §1.7): distributions, the (seed, i) stream against the normal CDF,
// shards and threads that change nothing, and the stable fraction of a design on the edge of
// stability against Φ((k − kc)/σ).
#include "analysis/Dynamics.hpp"
#include "analysis/Statics.hpp"
#include "analysis/Tolerance.hpp"
#include "model/Catalogue.hpp"
#include "model/Model.hpp"
#include "model/ParamPath.hpp"
#include "support/Designs.h"

#include <QtTest>

#include <algorithm>
#include <cmath>

using namespace isolab;

namespace {

constexpr double g0 = 9.81;

/// 10 kg, horizontal, on a spring k (no preload) with an inverted pendulum (mp, l) added:
/// K(0) = k − mp g/l, and for k < mp g/l no equilibrium in |q| < l is stable (F = q(k − mp g/
/// √(l² − q²)) has the single root 0), so the sample is stable exactly when k > kc = mp g/l.
Design pendulumEdge(double k, double mp, double l) {
    Design d;
    d.payload.mass = 10;
    d.payload.orientation = Orientation::Horizontal;
    d.gravity = g0;
    d.original.push_back(test::fixedSpring(k));
    ElementData p = defaultElement("inverted_pendulum");
    p.numbers["mass"] = mp;
    p.numbers["length"] = l;
    d.added.push_back(p);
    d.range = {-0.5 * l, 0.5 * l};
    return d;
}

double Phi(double z) {
    return 0.5 * std::erfc(-z / std::sqrt(2.0));
}

ToleranceOptions stiffnessStudy(double sdPercent, std::int64_t n, std::uint64_t seed = 7) {
    ToleranceOptions o;
    o.vary = {
        {"original[0].stiffness", parseDistribution("normal:" + std::to_string(sdPercent) + "%")}};
    o.samples = n;
    o.seed = seed;
    o.metrics.harmonicBalance = false;
    return o;
}

} // namespace

class TestTolerance : public QObject {
    Q_OBJECT
private slots:
    // The histograms' values: stable samples only, each figure where it exists, in order.
    void stableFigures_skipUnstableAndMissing() {
        std::vector<ToleranceSample> v(4);
        v[0].stable = true, v[0].fnHz = 1.0, v[0].peakT = 5.0;
        v[1].stable = false, v[1].fnHz = 2.0, v[1].peakT = 6.0; // (not stable: left out)
        v[2].stable = true, v[2].fnHz = 3.0;                     // no peak T
        v[3].built = false;
        const StableFigures f = stableFigures(v);
        QCOMPARE(f.fnHz, (std::vector<double>{1.0, 3.0}));
        QCOMPARE(f.peakT, (std::vector<double>{5.0}));
    }

    void distributions_parseAndPrint() {
        const Distribution n = parseDistribution("normal:3%");
        QCOMPARE(n.kind, Distribution::Kind::Normal);
        QCOMPARE(n.a, 3.0);
        const Distribution u = parseDistribution("uniform:0.09:0.11");
        QCOMPARE(u.kind, Distribution::Kind::Uniform);
        QCOMPARE(u.a, 0.09);
        QCOMPARE(u.b, 0.11);
        const Distribution r1 = parseDistribution("uniform:\u00b12.5%");
        const Distribution r2 = parseDistribution("uniform:+-2.5%");
        QCOMPARE(r1.kind, Distribution::Kind::UniformRelative);
        QCOMPARE(r1.a, 2.5);
        QVERIFY(r1 == r2);
        for (const Distribution& d : {n, u, r1})
            QVERIFY(parseDistribution(distributionText(d)) == d);
    }

    void distributions_badTextNamesThePath() {
        for (const char* bad :
             {"normal:3", "normal:%", "normal:-1%", "gauss:3%", "uniform:1", "uniform:2:1",
              "uniform:a:b", "uniform:\u00b1x%", "uniform:+-3", "normal:3%x", ""}) {
            try {
                (void)parseDistribution(bad, "added[0].stiffness");
                QFAIL(qPrintable(QString("accepted \"%1\"").arg(bad)));
            } catch (const DesignError& e) {
                QCOMPARE(e.path(), std::string("added[0].stiffness"));
                QVERIFY2(QString::fromStdString(e.message()).contains(bad), e.what());
            }
        }
    }

    void stream_dependsOnSeedAndIndexOnly() {
        QCOMPARE(toleranceUniform(1, 5, 0), toleranceUniform(1, 5, 0));
        QVERIFY(toleranceUniform(1, 5, 0) != toleranceUniform(2, 5, 0));
        QVERIFY(toleranceUniform(1, 5, 0) != toleranceUniform(1, 6, 0));
        QVERIFY(toleranceUniform(1, 5, 0) != toleranceUniform(1, 5, 1));
        // Uniform in (0, 1): mean 1/2 and variance 1/12 within 5 standard errors.
        const int n = 200000;
        double s = 0, s2 = 0;
        for (int i = 0; i < n; ++i) {
            const double u = toleranceUniform(3, i, 0);
            QVERIFY(u > 0 && u < 1);
            s += u;
            s2 += u * u;
        }
        const double mean = s / n, var = s2 / n - mean * mean;
        QVERIFY2(std::abs(mean - 0.5) < 5 * std::sqrt(1.0 / 12 / n),
                 qPrintable(QString::number(mean)));
        QVERIFY2(std::abs(var - 1.0 / 12) < 5 * std::sqrt(1.0 / 180 / n),
                 qPrintable(QString::number(var)));
    }

    void stream_normalIsTheInverseCdf() {
        // Φ(z) computed here from erfc must give back the uniform draw.
        for (int i = 0; i < 2000; ++i) {
            const double u = toleranceUniform(11, i, 2), z = toleranceNormal(11, i, 2);
            QVERIFY2(std::abs(Phi(z) - u) < 1e-13 + 1e-12 * std::min(u, 1 - u),
                     qPrintable(QString("u %1 z %2").arg(u, 0, 'g', 17).arg(z, 0, 'g', 17)));
        }
    }

    void values_followTheDistributions() {
        const Design d = test::driverSeat();
        ToleranceOptions o;
        o.vary = {{"added[0].stiffness", parseDistribution("normal:3%")},
                  {"added[0].span", parseDistribution("uniform:0.06:0.061")},
                  {"original[0].stiffness", parseDistribution("uniform:+-1%")}};
        o.samples = 100;
        o.seed = 42;
        for (std::int64_t i = 0; i < 100; ++i) {
            const std::vector<double> v = toleranceValues(d, o, i);
            QCOMPARE(v.size(), std::size_t(3));
            QCOMPARE(v[0], 2000 * (1 + 0.03 * toleranceNormal(42, i, 0)));
            QCOMPARE(v[1], 0.06 + 0.001 * toleranceUniform(42, i, 1));
            QCOMPARE(v[2], 9128 * (1 + 0.01 * (2 * toleranceUniform(42, i, 2) - 1)));
            const Design di = toleranceDesign(d, o, i);
            QCOMPARE(getParameter(di, "added[0].span"), v[1]);
        }
    }

    void sameSeed_sameSamples_anyShardsOrThreads() {
        const Design d = test::driverSeat(2000, 60);
        ToleranceOptions o = stiffnessStudy(3, 40);
        o.vary.push_back({"added[0].stiffness", parseDistribution("normal:10%")});
        o.threads = 1;
        const ToleranceResult whole = runTolerance(d, o);
        QCOMPARE(whole.samples.size(), std::size_t(40));
        o.threads = 2;
        QVERIFY(runTolerance(d, o).samples == whole.samples);
        std::vector<ToleranceSample> merged;
        o.shardCount = 4;
        for (std::int64_t k = 3; k >= 0; --k) { // any order
            o.shardIndex = k;
            const ToleranceResult part = runTolerance(d, o);
            QCOMPARE(part.samples.size(), std::size_t(10));
            for (const auto& s : part.samples) {
                QCOMPARE(s.index % 4, k);
                merged.push_back(s);
            }
        }
        QVERIFY(summarizeTolerance(merged) == summarizeTolerance(whole.samples));
        std::sort(merged.begin(), merged.end(),
                  [](const auto& a, const auto& b) { return a.index < b.index; });
        QVERIFY(merged == whole.samples);
        o.shardCount = 1;
        o.shardIndex = 0;
        o.seed = 8;
        QVERIFY(!(runTolerance(d, o).samples == whole.samples));
    }

    void stableFraction_matchesTheNormalCdf() {
        const double mp = 10, l = 1, k0 = 100, sdPercent = 2;
        const double kc = mp * g0 / l; // K(0) = k − mp g/l = 0
        const double sigma = k0 * sdPercent / 100;
        const std::int64_t n = 4000;
        const Design d = pendulumEdge(k0, mp, l);
        const ToleranceResult r = runTolerance(d, stiffnessStudy(sdPercent, n));
        QCOMPARE(r.samples.size(), std::size_t(n));
        for (const auto& s : r.samples) {
            QVERIFY(s.built);
            QCOMPARE(s.stable, s.values[0] > kc); // each sample, against K(0) = k − mp g/l
            QCOMPARE(s.fnHz.has_value(), s.stable);
            if (s.stable) // fn = √(K(0)/A)/2π, A = payload + pendulum inertia mp
                QVERIFY(std::abs(*s.fnHz - std::sqrt((s.values[0] - kc) / (10 + mp)) / (2 * M_PI)) <
                        1e-9);
        }
        const ToleranceSummary sum = summarizeTolerance(r.samples);
        const double p = Phi((k0 - kc) / sigma);
        const double band = 3 * std::sqrt(p * (1 - p) / double(n));
        QVERIFY2(
            std::abs(sum.stableFraction - p) < band,
            qPrintable(
                QString("stable fraction %1, Φ %2 ± %3").arg(sum.stableFraction).arg(p).arg(band)));
        QCOMPARE(sum.count, n);
        const auto stable = std::count_if(r.samples.begin(), r.samples.end(),
                                          [](const auto& s) { return s.stable; });
        QCOMPARE(sum.stableCount, std::int64_t(stable));
        QCOMPARE(sum.stableFraction, double(stable) / double(n));
        // The worst samples are the unstable ones first, in index order.
        std::vector<std::int64_t> unstable;
        for (const auto& s : r.samples)
            if (!s.stable && unstable.size() < kWorstCount)
                unstable.push_back(s.index);
        QVERIFY(sum.worst == unstable);
    }

    void summary_statisticsOfTheStableSamples() {
        const Design d = test::driverSeat(2000, 60);
        ToleranceOptions o = stiffnessStudy(5, 200, 3);
        o.vary = {{"added[0].stiffness", parseDistribution("uniform:1000:5000")}};
        const ToleranceResult r = runTolerance(d, o);
        std::vector<double> fn;
        for (const auto& s : r.samples)
            if (s.stable)
                fn.push_back(*s.fnHz);
        QVERIFY(fn.size() > 20);
        const ToleranceSummary sum = summarizeTolerance(r.samples);
        double mean = 0;
        for (double x : fn)
            mean += x / double(fn.size());
        double var = 0;
        for (double x : fn)
            var += (x - mean) * (x - mean) / double(fn.size() - 1);
        std::vector<double> s = fn;
        std::sort(s.begin(), s.end());
        auto pct = [&](double p) { // numpy "linear": (1 − g) x[j] + g x[j+1]
            const double h = p * double(s.size() - 1);
            const std::size_t j = std::size_t(h);
            const double gfrac = h - double(j);
            return j + 1 < s.size() ? (1 - gfrac) * s[j] + gfrac * s[j + 1] : s[j];
        };
        QVERIFY(std::abs(*sum.fnHz.mean - mean) < 1e-12 * mean);
        QVERIFY(std::abs(*sum.fnHz.std - std::sqrt(var)) < 1e-10 * std::sqrt(var));
        QVERIFY(std::abs(*sum.fnHz.p5 - pct(0.05)) < 1e-12 * mean);
        QVERIFY(std::abs(*sum.fnHz.p50 - pct(0.5)) < 1e-12 * mean);
        QVERIFY(std::abs(*sum.fnHz.p95 - pct(0.95)) < 1e-12 * mean);
        QCOMPARE(sum.fnHz.count, std::int64_t(fn.size()));
        QVERIFY(!sum.peakT.mean); // not computed
        // Worst without peak_t: the unstable ones, then the highest fn.
        std::size_t unstable = 0;
        for (const auto& x : r.samples)
            unstable += !x.stable;
        const std::size_t firstStable = std::min(unstable, kWorstCount);
        if (firstStable < sum.worst.size())
            QCOMPARE(*r.samples[std::size_t(sum.worst[firstStable])].fnHz, s.back());
    }

    void badSample_isRecordedNotThrown() {
        // A span beyond the range's validity or a negative stiffness: the sample says why.
        const Design d = test::driverSeat();
        ToleranceOptions o;
        o.vary = {{"added[0].stiffness", parseDistribution("uniform:-3000:-1000")}};
        o.samples = 5;
        o.metrics.harmonicBalance = false;
        const ToleranceResult r = runTolerance(d, o);
        QCOMPARE(r.samples.size(), std::size_t(5));
        for (const auto& s : r.samples) {
            QVERIFY(!s.built && !s.stable && !s.fnHz);
            QVERIFY2(QString::fromStdString(s.reason).contains("added[0].stiffness"),
                     s.reason.c_str());
        }
        const ToleranceSummary sum = summarizeTolerance(r.samples);
        QCOMPARE(sum.failedCount, std::int64_t(5));
        QCOMPARE(sum.stableFraction, 0.0);
        QVERIFY(!sum.fnHz.mean);
    }

    void validate_namesTheProblem() {
        const Design d = test::driverSeat();
        auto expectError = [&](ToleranceOptions o, const std::string& path) {
            try {
                validateTolerance(d, o);
                QFAIL(("accepted, expected an error at " + path).c_str());
            } catch (const DesignError& e) {
                QCOMPARE(e.path(), path);
            }
        };
        ToleranceOptions o = stiffnessStudy(3, 10);
        o.shardIndex = 4;
        o.shardCount = 4;
        expectError(o, "--shard");
        o = stiffnessStudy(3, 0);
        expectError(o, "--samples");
        o = stiffnessStudy(3, 10);
        o.vary[0].path = "added[3].stiffness";
        expectError(o, "added[3].stiffness");
        o = stiffnessStudy(3, 10);
        o.vary.push_back(o.vary[0]);
        expectError(o, "original[0].stiffness");
        o = stiffnessStudy(3, 10);
        o.vary[0].path = "operating_point"; // 0: a percentage of it varies nothing
        expectError(o, "operating_point");
        o = stiffnessStudy(3, 10);
        o.vary[0].path = "added[0].count"; // 2 springs drawn as 1.99 is no design (the monkey)
        expectError(o, "added[0].count");
        o.vary[0].path = "excitation.points";
        expectError(o, "excitation.points");
    }

    void continuousPaths_leaveOutWholeNumbers() {
        const Design d = test::driverSeat();
        const std::vector<std::string> all = parameterPaths(d), cont = continuousParameterPaths(d);
        auto has = [](const std::vector<std::string>& v, const char* p) {
            return std::find(v.begin(), v.end(), p) != v.end();
        };
        QVERIFY(has(all, "added[0].count"));
        QVERIFY(!has(cont, "added[0].count"));
        QVERIFY(has(cont, "added[0].stiffness"));
        std::size_t whole = 0;
        for (const auto& p : all)
            whole += describeParameter(d, p).wholeNumber ? 1 : 0;
        QCOMPARE(cont.size() + whole, all.size());
    }

    void harmonicBalance_givesPeakAndJump() {
        // Carrella's QZS isolator (the bundled carrella-qzs): a hardening Duffing well with a
        // jump; every stable sample has a peak T above 1.
        const Design d = test::carrellaQzs();
        ToleranceOptions o;
        o.vary = {{"added[0].stiffness", parseDistribution("uniform:4800:4940")}}; // K(0) > 0
        o.samples = 3;
        const ToleranceResult r = runTolerance(d, o);
        for (const auto& s : r.samples) {
            QVERIFY(s.stable);
            QVERIFY2(s.peakT && *s.peakT > 1, s.reason.c_str());
            // The branch `isolab frf --method hb` traces for that sample's design.
            const Model m = Model::build(toleranceDesign(d, o, s.index));
            const StaticResult st = analyzeStatics(m);
            FrfOptions fo;
            fo.method = FrfMethod::HarmonicBalance;
            const FrfResult f = harmonicBalanceFrf(m, st, fo);
            QCOMPARE(*s.peakT, *f.summary.peakTransmissibility);
            QVERIFY(s.jumpDownHz && f.summary.jumpDownHz);
            QCOMPARE(*s.jumpDownHz, *f.summary.jumpDownHz);
            QCOMPARE(*s.fnHz, st.operatingPoint->fnHz);
        }
        const ToleranceSummary sum = summarizeTolerance(r.samples);
        QCOMPARE(sum.peakT.count, std::int64_t(3));
        QVERIFY(r.samples[std::size_t(sum.worst[0])].peakT ==
                std::max({r.samples[0].peakT, r.samples[1].peakT, r.samples[2].peakT}));
    }

    void cancel_stopsSoon() {
        const Design d = test::driverSeat(2000, 60);
        std::atomic<bool> cancel{true};
        Progress p;
        p.cancel = &cancel;
        const ToleranceResult r = runTolerance(d, stiffnessStudy(3, 1000), p);
        QCOMPARE(r.status, Status::Cancelled);
        QVERIFY(r.samples.size() < 1000);
    }
};

QTEST_APPLESS_MAIN(TestTolerance)
#include "test_tolerance.moc"
