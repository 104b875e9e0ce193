// Stepped-sine FRF of a Carrella quasi-zero-stiffness isolator: 200 frequencies from 0.1 to
// 10 fn, up + down, ODE relative tolerance 1e-8; parallel (two threads) against serial.
#include "analysis/Dynamics.hpp"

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

} // namespace
