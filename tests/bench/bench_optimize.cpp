// Design optimisation: evaluations per second of evaluateDesign (the work of one optimiser
// step) for the objective fn (statics only) and peak_t (a whole harmonic-balance branch, H = 7,
// 200 grid points) on the examples carrella-qzs and driver-seat, read through the app's
// project file; and one whole `optimize` run (min fn s.t. fn >= 0.8 Hz on the driver seat).
#include "ProjectFile.h"
#include "analysis/Optimize.hpp"
#include "model/ParamPath.hpp"

#include <benchmark/benchmark.h>

using namespace isolab;

namespace {

Design example(const char* name) {
    return ProjectFile::read(QStringLiteral(ISOLAB_EXAMPLES_DIR "/%1.isolab").arg(name)).design;
}

/// Evaluates the problem at alternating values of the varied parameter (as a search does: a
/// new design every time).
void evaluate(benchmark::State& state, const char* name, const char* objective) {
    const Design d = example(name);
    OptimizeProblem p;
    const double k = getParameter(d, "added[0].stiffness");
    p.parameters = {{"added[0].stiffness", 0.95 * k, 1.05 * k}};
    p.objective = parseObjective(objective);
    p.constraints = {parseConstraint("stable")};
    int i = 0;
    for (auto _ : state) {
        Design x = d;
        setParameter(x, "added[0].stiffness", k * (1 + 0.001 * (i++ % 7)));
        const OptEvaluation e = evaluateDesign(x, p);
        if (!e.evaluated)
            state.SkipWithError(e.reason.c_str());
        benchmark::DoNotOptimize(e.objective);
    }
    state.counters["evals/s"] =
        benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_OptimizeEval_Fn_CarrellaQzs(benchmark::State& s) {
    evaluate(s, "carrella-qzs", "fn");
}
void BM_OptimizeEval_Fn_DriverSeat(benchmark::State& s) {
    evaluate(s, "driver-seat", "fn");
}
void BM_OptimizeEval_PeakT_CarrellaQzs(benchmark::State& s) {
    evaluate(s, "carrella-qzs", "peak_t");
}
void BM_OptimizeEval_PeakT_DriverSeat(benchmark::State& s) {
    evaluate(s, "driver-seat", "peak_t");
}

void BM_Optimize_MinFn_DriverSeat(benchmark::State& state) {
    const Design d = example("driver-seat");
    OptimizeProblem p;
    p.parameters = {{"added[0].stiffness", 1000, 3000}};
    p.objective = parseObjective("fn");
    p.constraints = {parseConstraint("fn>=0.8")};
    int evals = 0;
    for (auto _ : state)
        evals = optimizeDesign(d, p).evaluations;
    state.counters["evaluations"] = evals;
}

} // namespace

BENCHMARK(BM_OptimizeEval_Fn_CarrellaQzs)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_OptimizeEval_Fn_DriverSeat)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_OptimizeEval_PeakT_CarrellaQzs)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_OptimizeEval_PeakT_DriverSeat)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Optimize_MinFn_DriverSeat)->Unit(benchmark::kMillisecond);
