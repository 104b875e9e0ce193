// Core speed: what makes dragging feel instant. Run: build/tests/bench/isolab_bench
#include "model/Model.hpp"

#include <benchmark/benchmark.h>

using namespace isolab;

static Design threeElementDesign() {
    Design d;
    d.payload.mass = 80;
    d.original.push_back(defaultElement("linear_spring"));
    ElementData o = defaultElement("oblique_springs");
    d.added.push_back(o);
    ElementData m = defaultElement("magnets");
    m.numbers["moment_fixed"] = 0.1;
    m.numbers["gap"] = 0.2;
    d.added.push_back(m);
    d.range = {-0.06, 0.06};
    return d;
}

static void BM_CurvesTotal1001(benchmark::State& st) {
    const Model m = Model::build(threeElementDesign());
    for (auto _ : st) {
        double acc = 0;
        for (int i = 0; i <= 1000; ++i)
            acc += m.eval(Group::Total, -0.06 + 0.12 * i / 1000).K;
        benchmark::DoNotOptimize(acc);
    }
}
BENCHMARK(BM_CurvesTotal1001)->Unit(benchmark::kMicrosecond);
