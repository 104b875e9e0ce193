// Harmonic balance, whole branch with the stability of every point, H = 7, the examples'
// default grids: carrella-qzs (0.05–20 Hz) and driver-seat (0.2–20 Hz), 200 points each;
// each with the force read from its Chebyshev fit (exact:0, the default) and from the elements.
// The designs are those of resources/examples (the bench links the core only).
#include "analysis/Dynamics.hpp"
#include "analysis/SmallLu.hpp"

#include <benchmark/benchmark.h>

using namespace isolab;

namespace {

Design qzs(double mass, double c, double kv, double ko, double L0, double span,
           std::array<double, 2> range, double Y, double fMin, double fMax) {
    Design d;
    d.payload.mass = mass;
    ElementData v = defaultElement("linear_spring"); // preload "balance": carries the weight
    v.numbers["stiffness"] = kv;
    d.original.push_back(v);
    ElementData o = defaultElement("oblique_springs");
    o.numbers = {{"count", 2}, {"stiffness", ko}, {"free_length", L0}, {"span", span}};
    d.added.push_back(o);
    d.viscousDamping = c;
    d.range = range;
    d.excitation = {Y, fMin, fMax, 200};
    return d;
}

void run(benchmark::State& state, const Design& d, double stepScale = 1) {
    const Model m = Model::build(d);
    const StaticResult st = analyzeStatics(m);
    FrfOptions o;
    o.method = FrfMethod::HarmonicBalance;
    o.harmonics = 7;
    o.hbStepScale = stepScale;
    // exact:1 evaluates the elements on every sample; exact:0 reads the Chebyshev force fit
    // (the default) and includes building it in every iteration.
    o.approximateForce = state.range(0) == 0;
    std::size_t points = 0, folds = 0;
    for (auto _ : state) {
        const FrfResult r = harmonicBalanceFrf(m, st, o);
        if (r.status != Status::Ok)
            state.SkipWithError(statusText(r.status));
        points = r.up.frequencyHz.size();
        folds = r.folds.size();
        benchmark::DoNotOptimize(r);
    }
    state.counters["points"] = static_cast<double>(points);
    state.counters["folds"] = static_cast<double>(folds);
}

void BM_HbCarrellaQzs(benchmark::State& state) {
    run(state, qzs(20, 10, 10000, 4950, 0.1, 0.05, {-0.05, 0.05}, 0.001, 0.05, 20));
}
void BM_HbDriverSeat(benchmark::State& state) {
    run(state, qzs(80, 60, 9128, 2000, 0.15, 0.0602, {-0.06, 0.06}, 0.002, 0.2, 20));
}
// The interactive setting (FrfOptions::hbStepScale = 4: about a quarter of the points).
void BM_HbCarrellaQzsCoarse4(benchmark::State& state) {
    run(state, qzs(20, 10, 10000, 4950, 0.1, 0.05, {-0.05, 0.05}, 0.001, 0.05, 20), 4);
}
void BM_HbDriverSeatCoarse4(benchmark::State& state) {
    run(state, qzs(80, 60, 9128, 2000, 0.15, 0.0602, {-0.06, 0.06}, 0.002, 0.2, 20), 4);
}
BENCHMARK(BM_HbCarrellaQzs)->ArgName("exact")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_HbDriverSeat)->ArgName("exact")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_HbCarrellaQzsCoarse4)->ArgName("exact")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_HbDriverSeatCoarse4)->ArgName("exact")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

} // namespace

namespace {
/// The 16 × 16 LU of the Newton and Hill matrices (the largest item of the branch's profile)
/// and one solve, on a diagonally weighted random matrix (pivoting still swaps rows).
void BM_SmallLu16(benchmark::State& state) {
    Eigen::MatrixXd a = Eigen::MatrixXd::Random(16, 16);
    a.diagonal().array() += 0.5;
    const Eigen::VectorXd b = Eigen::VectorXd::Random(16);
    Eigen::VectorXd x;
    detail::SmallLu lu;
    for (auto _ : state) {
        lu.compute(a);
        lu.solve(b, x);
        benchmark::DoNotOptimize(x.data());
    }
}
BENCHMARK(BM_SmallLu16)->Unit(benchmark::kNanosecond);
} // namespace
