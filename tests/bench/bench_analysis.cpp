// Analysis speed: what the GUI recomputes on every mouse move.
// Run: build/tests/bench/isolab_bench --benchmark_filter=Analysis
#include "analysis/Period.hpp"
#include "analysis/Statics.hpp"
#include "support/Designs.h"

#include <benchmark/benchmark.h>

using namespace isolab;

namespace {
/// Driver seat plus magnets: three elements, one "balance".
Design analysisDesign() { return test::driverSeatWithMagnets(); }
} // namespace

// Curves at 1001 points + equilibria + linear fn (+ well, QZS band, Taylor).
static void BM_AnalysisCurvesAndStatics(benchmark::State& st) {
    const Model m = Model::build(analysisDesign());
    for (auto _ : st) {
        Curves c = computeCurves(m, 1001);
        StaticResult s = analyzeStatics(m, c); // the scan reuses the curves
        benchmark::DoNotOptimize(c);
        benchmark::DoNotOptimize(s);
    }
}
BENCHMARK(BM_AnalysisCurvesAndStatics)->Unit(benchmark::kMicrosecond);

static void BM_AnalysisStaticsOnly(benchmark::State& st) {
    const Model m = Model::build(analysisDesign());
    for (auto _ : st) {
        StaticResult s = analyzeStatics(m);
        benchmark::DoNotOptimize(s);
    }
}
BENCHMARK(BM_AnalysisStaticsOnly)->Unit(benchmark::kMicrosecond);

// fn vs amplitude at 40 amplitudes to 1e-9 relative.
static void BM_AnalysisFnVsAmplitude40(benchmark::State& st) {
    const Model m = Model::build(analysisDesign());
    const StaticResult s = analyzeStatics(m);
    const std::vector<double> a = defaultAmplitudes(m, s, 40);
    for (auto _ : st) {
        FrequencyCurve c = fnVsAmplitude(m, s, a, 1e-9);
        benchmark::DoNotOptimize(c);
    }
}
BENCHMARK(BM_AnalysisFnVsAmplitude40)->Unit(benchmark::kMicrosecond);

static void BM_AnalysisCurvesOnly(benchmark::State& st) {
    const Model m = Model::build(analysisDesign());
    for (auto _ : st) {
        Curves c = computeCurves(m, 1001);
        benchmark::DoNotOptimize(c);
    }
}
BENCHMARK(BM_AnalysisCurvesOnly)->Unit(benchmark::kMicrosecond);

static void BM_AnalysisStaticsOnCurves(benchmark::State& st) {
    const Model m = Model::build(analysisDesign());
    const Curves c = computeCurves(m, 1001);
    for (auto _ : st) {
        StaticResult s = analyzeStatics(m, c);
        benchmark::DoNotOptimize(s);
    }
}
BENCHMARK(BM_AnalysisStaticsOnCurves)->Unit(benchmark::kMicrosecond);
