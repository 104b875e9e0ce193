// Core speed: what makes dragging feel instant. Run: build/tests/bench/isolab_bench
#include "model/Model.hpp"
#include "support/Designs.h"

#include <benchmark/benchmark.h>

using namespace isolab;

static Design threeElementDesign() { return test::driverSeatWithMagnets(); }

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
