// Stepped-sine FRF (issue 17).
// * A Carrella quasi-zero-stiffness isolator: 200 frequencies from 0.1 to 10 fn, up + down, ODE
//   relative tolerance 1e-8; parallel (two threads) against serial.
// * Every bundled example, up + down on its default grid, as `isolab frf example:NAME --method
//   time --direction both` runs it (statics included), and its harmonic-balance branch as
//   `--method hb` runs it; `/exact` is the time domain's path of before (the elements evaluated
//   on every right-hand-side call, every transient integrated in full).
// * The base-excited Duffing isolator of tests/bench/duffing_scipy.py (120 frequencies, both
//   directions): the peer of the scipy solve_ivp DOP853 script.
#include "analysis/Dynamics.hpp"
#include "analysis/ForceField.hpp"
#include "ProjectFile.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>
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

/// The bundled examples, from the folder they are bundled from (no list kept here).
std::vector<std::string> exampleNames() {
    std::vector<std::string> names;
    for (const auto& e : std::filesystem::directory_iterator(ISOLAB_EXAMPLES_DIR))
        if (e.path().extension() == ".isolab")
            names.push_back(e.path().stem().string());
    std::sort(names.begin(), names.end());
    return names;
}

/// `exact`: the path of before issue 17 (the elements evaluated on every right-hand-side call,
/// every transient integrated in full).
void exampleSteppedSine(benchmark::State& state, const std::string& name, bool exact) {
    state.SetLabel(name);
    const Model m = Model::build(
        ProjectFile::read(QString::fromStdString(ISOLAB_EXAMPLES_DIR "/" + name + ".isolab")).design);
    FrfOptions o;
    o.method = FrfMethod::Time;
    o.approximateForce = o.shootingStart = !exact;
    for (auto _ : state) {
        const StaticResult st = analyzeStatics(m);
        const FrfResult r = timeFrf(m, st, o);
        if (r.status != Status::Ok)
            state.SkipWithError(statusText(r.status));
        benchmark::DoNotOptimize(r);
    }
}

/// The harmonic-balance branch with the stability of every point, as `isolab frf example:NAME
/// --method hb` computes it (statics included): the other half of the hb/time ratio.
void exampleHarmonicBalance(benchmark::State& state, const std::string& name) {
    state.SetLabel(name);
    const Model m = Model::build(
        ProjectFile::read(QString::fromStdString(ISOLAB_EXAMPLES_DIR "/" + name + ".isolab")).design);
    FrfOptions o;
    o.method = FrfMethod::HarmonicBalance;
    std::size_t points = 0;
    for (auto _ : state) {
        const StaticResult st = analyzeStatics(m);
        const FrfResult r = harmonicBalanceFrf(m, st, o);
        if (r.status != Status::Ok)
            state.SkipWithError(statusText(r.status));
        points = r.up.frequencyHz.size();
        benchmark::DoNotOptimize(r);
    }
    state.counters["points"] = static_cast<double>(points);
}

/// The fixed costs inside both: the statics, and the checked force fit (ForceField) that both
/// methods build once per run.
void exampleStatics(benchmark::State& state, const std::string& name) {
    state.SetLabel(name);
    const Model m = Model::build(
        ProjectFile::read(QString::fromStdString(ISOLAB_EXAMPLES_DIR "/" + name + ".isolab")).design);
    for (auto _ : state)
        benchmark::DoNotOptimize(analyzeStatics(m));
}
void exampleForceField(benchmark::State& state, const std::string& name) {
    state.SetLabel(name);
    const Model m = Model::build(
        ProjectFile::read(QString::fromStdString(ISOLAB_EXAMPLES_DIR "/" + name + ".isolab")).design);
    const StaticResult st = analyzeStatics(m);
    for (auto _ : state) {
        const detail::ForceField field(m, detail::wellBounds(m, st));
        benchmark::DoNotOptimize(field.approximated());
    }
}

// BM_ExampleSteppedSine/NAME and BM_ExampleHarmonicBalance/NAME for every example; the path of
// before on the slowest ones only (tens of seconds each): --benchmark_filter=exact.
const bool kRegistered = [] {
    for (const std::string& name : exampleNames()) {
        benchmark::RegisterBenchmark(("BM_ExampleSteppedSine/" + name).c_str(), exampleSteppedSine,
                                     name, false)
            ->Unit(benchmark::kMillisecond)
            ->UseRealTime()
            ->MeasureProcessCPUTime();
        benchmark::RegisterBenchmark(("BM_ExampleHarmonicBalance/" + name).c_str(),
                                     exampleHarmonicBalance, name)
            ->Unit(benchmark::kMillisecond)
            ->UseRealTime() // the branch is walked from both ends on two threads
            ->MeasureProcessCPUTime();
        benchmark::RegisterBenchmark(("BM_ExampleStatics/" + name).c_str(), exampleStatics, name)
            ->Unit(benchmark::kMicrosecond);
        benchmark::RegisterBenchmark(("BM_ExampleForceField/" + name).c_str(), exampleForceField,
                                     name)
            ->Unit(benchmark::kMicrosecond);
        if (name == "euler-spring" || name == "lacoste" || name == "series-negative-stiffness")
            benchmark::RegisterBenchmark(("BM_ExampleSteppedSine/" + name + "/exact").c_str(),
                                         exampleSteppedSine, name, true)
                ->Unit(benchmark::kMillisecond)
                ->UseRealTime()
                ->Iterations(1);
    }
    return true;
}();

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
