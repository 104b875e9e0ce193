// Stepped-sine FRF (issue 17).
// * A Carrella quasi-zero-stiffness isolator: 200 frequencies from 0.1 to 10 fn, up + down, ODE
//   relative tolerance 1e-8; parallel (two threads) against serial.
// * Every bundled example, up + down on its default grid, as `isolab frf example:NAME --method
//   time --direction both` runs it (statics included); `exact` 1 is the path of before (the
//   elements evaluated on every right-hand-side call, every transient integrated in full).
// * The base-excited Duffing isolator of tests/bench/duffing_scipy.py (120 frequencies, both
//   directions): the peer of the scipy solve_ivp DOP853 script.
#include "analysis/Dynamics.hpp"
#include "ProjectFile.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>

using namespace isolab;

namespace {

Design carrella() {
    Design d;
    d.payload.mass = 10;
    ElementData v = defaultElement("linear_spring"); // preload "balance": carries the weight
    v.numbers["stiffness"] = 10000;
    d.original.push_back(v);
    // Two oblique springs cancelling 90 % of the vertical stiffness at q = 0.
    ElementData o = defaultElement("oblique_springs");
    const double L0 = 0.1, k = 5000, a = L0 / (1 + 0.9 * 10000 / (2 * k));
    o.numbers = {{"count", 2}, {"stiffness", k}, {"free_length", L0}, {"span", a}};
    d.added.push_back(o);
    d.range = {-0.04, 0.04};
    d.viscousDamping = 2 * 0.05 * std::sqrt(1000.0 * 10); // ζ = 0.05 at K(0) = 1000 N/m
    d.excitation.amplitude = 0.0005;
    return d;
}

StaticResult statics(const Model& m) {
    StaticResult s;
    OperatingPoint op;
    op.stiffness = m.eval(Group::Total, 0).K;
    op.inertia = m.inertia(0);
    op.fnHz = std::sqrt(op.stiffness / op.inertia) / (2 * std::numbers::pi);
    s.operatingPoint = op;
    return s;
}

void BM_CarrellaSteppedSine(benchmark::State& state) {
    const Model m = Model::build(carrella());
    const StaticResult st = statics(m);
    const double fn = st.operatingPoint->fnHz;
    FrfOptions o;
    o.method = FrfMethod::Time;
    o.odeRelTol = 1e-8;
    o.parallel = state.range(0) != 0;
    for (int i = 0; i < 200; ++i)
        o.frequenciesHz.push_back(fn * std::pow(10.0, -1 + 2.0 * i / 199));
    std::size_t jumps = 0;
    for (auto _ : state) {
        const FrfResult r = timeFrf(m, st, o);
        if (r.status != Status::Ok)
            state.SkipWithError(statusText(r.status));
        jumps = (r.summary.jumpUpHz ? 1 : 0) + (r.summary.jumpDownHz ? 1 : 0);
        benchmark::DoNotOptimize(r);
    }
    state.counters["jumps"] = static_cast<double>(jumps);
}
BENCHMARK(BM_CarrellaSteppedSine)->Arg(1)->Arg(0)->ArgName("parallel")->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime();

const char* const kExamples[] = {"driver-seat",         "negative-stiffness-vertical",
                                 "anti-vibration-table", "series-negative-stiffness",
                                 "horizontal-pendulum",  "horizontal-zero-length",
                                 "lacoste",              "air-spring",
                                 "euler-spring",         "carrella-qzs",
                                 "machine-mount"};

/// range(0): the example; range(1): 1 for the exact path of before.
void BM_ExampleSteppedSine(benchmark::State& state) {
    const char* name = kExamples[state.range(0)];
    state.SetLabel(name);
    const Model m = Model::build(
        ProjectFile::read(QString(ISOLAB_EXAMPLES_DIR "/") + name + ".isolab").design);
    FrfOptions o;
    o.method = FrfMethod::Time;
    o.approximateForce = o.shootingStart = state.range(1) == 0;
    for (auto _ : state) {
        const StaticResult st = analyzeStatics(m);
        const FrfResult r = timeFrf(m, st, o);
        if (r.status != Status::Ok)
            state.SkipWithError(statusText(r.status));
        benchmark::DoNotOptimize(r);
    }
}
BENCHMARK(BM_ExampleSteppedSine)
    ->ArgsProduct({benchmark::CreateDenseRange(0, 10, 1), {0}})
    ->ArgNames({"example", "exact"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime();
// The path of before, on the slowest examples only (tens of seconds each): run with
// --benchmark_filter=exact:1.
BENCHMARK(BM_ExampleSteppedSine)
    ->Args({8, 1})->Args({6, 1})->Args({3, 1})
    ->ArgNames({"example", "exact"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);

/// The Duffing isolator of test_dynamics.cpp and duffing_scipy.py: 1 kg, fn = 1 Hz, k3 = 150 k1,
/// ζ = 0.02, base amplitude 2 mm, 120 frequencies 0.6 … 1.8 Hz, up and down.
void BM_DuffingScipyPeer(benchmark::State& state) {
    Design d;
    d.payload.mass = 1;
    d.payload.orientation = Orientation::Horizontal;
    const double k1 = 4 * std::numbers::pi * std::numbers::pi;
    ElementData p = defaultElement("polynomial");
    p.numbers = {{"k1", k1}, {"k2", 0}, {"k3", 150 * k1}, {"k5", 0}};
    d.original.push_back(p);
    d.viscousDamping = 2 * 0.02 * std::sqrt(k1);
    d.range = {-0.5, 0.5};
    d.excitation = {0.002, 0.6, 1.8, 120};
    const Model m = Model::build(d);
    const StaticResult st = statics(m);
    FrfOptions o;
    o.method = FrfMethod::Time;
    o.parallel = state.range(0) != 0;
    for (auto _ : state) {
        const FrfResult r = timeFrf(m, st, o);
        if (r.status != Status::Ok)
            state.SkipWithError(statusText(r.status));
        benchmark::DoNotOptimize(r);
    }
}
BENCHMARK(BM_DuffingScipyPeer)->Arg(1)->Arg(0)->ArgName("parallel")->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime();

} // namespace
