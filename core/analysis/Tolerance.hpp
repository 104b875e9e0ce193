#pragma once
/// @file Tolerance.hpp
/// Monte Carlo over manufacturing tolerances (SPEC §1.7): seeded samples whose i-th draw
/// depends only on (seed, i), shards K/N that together give exactly the unsharded study, and
/// summary statistics computed from the samples in index order however they were produced.

#include "analysis/Status.hpp"
#include "model/Design.hpp"
#include "numerics/Progress.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace isolab {

/// How one parameter scatters about its design value.
struct Distribution {
    enum class Kind {
        Normal,          ///< normal, standard deviation a % of the design value (normal:SD%)
        Uniform,         ///< uniform on the absolute interval [a, b] (uniform:LO:HI)
        UniformRelative, ///< uniform on design value × (1 ± a/100) (uniform:±P%)
    };
    Kind kind = Kind::Normal;
    double a = 0, b = 0;
    bool operator==(const Distribution&) const = default;
};

/// Parses `normal:SD%`, `uniform:LO:HI`, `uniform:±P%` (or `uniform:+-P%`). Throws
/// DesignError(path, …) naming the text and what is expected.
Distribution parseDistribution(const std::string& text, const std::string& path = {});
/// The distribution as parseDistribution reads it back ("normal:3%", "uniform:±2%", …).
std::string distributionText(const Distribution& d);

/// One varied parameter: its JSON path and distribution.
struct ToleranceParameter {
    std::string path;
    Distribution distribution;
    bool operator==(const ToleranceParameter&) const = default;
};

/// Which figures each sample gets besides fn and stability.
struct ToleranceMetrics {
    /// peak_t and jump_down_hz from the harmonic-balance branch (the cost of a sample).
    bool harmonicBalance = true;
    /// seat_percent (linear, SPEC §1.5) when the design has a random excitation.
    bool seat = true;
};

struct ToleranceOptions {
    std::vector<ToleranceParameter> vary;
    std::int64_t samples = 0; ///< the study's sample count N (samples 0 … N−1)
    std::uint64_t seed = 1;
    std::int64_t shardIndex = 0, shardCount = 1; ///< run the samples with i mod count = index
    ToleranceMetrics metrics;
    /// Worker threads inside this run (0: every core). The results do not depend on it.
    int threads = 0;
};

/// One sample. A sample whose design cannot be built has `built == false` and the reason;
/// one without a stable operating point has `stable == false` and no fn.
struct ToleranceSample {
    std::int64_t index = 0;
    std::vector<double> values; ///< in the order of ToleranceOptions::vary
    bool built = true;
    bool stable = false;
    std::optional<double> fnHz, peakT, jumpDownHz, seatPercent;
    std::string reason; ///< why not built / not stable / a figure is missing; else empty
    bool operator==(const ToleranceSample&) const = default;
};

/// Statistics of one figure over the stable samples that have it (null when none).
struct FigureStats {
    std::int64_t count = 0;
    std::optional<double> mean, std, p5, p50, p95; ///< std: sample SD (n − 1), null for n < 2
    bool operator==(const FigureStats&) const = default;
};

/// The summary of SPEC §1.7.
struct ToleranceSummary {
    std::int64_t count = 0;       ///< samples summarised
    std::int64_t stableCount = 0; ///< with a stable operating point
    std::int64_t failedCount = 0; ///< whose design could not be built
    double stableFraction = 0;    ///< stableCount / count (0 when count is 0)
    FigureStats fnHz, peakT;
    /// The worst samples, at most kWorstCount: first those without a stable operating point
    /// (index order), then the stable ones by descending peak_t (descending fn_hz when no
    /// sample has peak_t), ties by index.
    std::vector<std::int64_t> worst;
    bool operator==(const ToleranceSummary&) const = default;
};
inline constexpr std::size_t kWorstCount = 10;

struct ToleranceResult {
    std::vector<ToleranceSample> samples; ///< this shard's samples, index order
    Status status = Status::Ok;           ///< Ok or Cancelled (samples then partial)
    std::string reason;
};

/// A finished study as the GUI and the report keep it: what was run and what came out.
struct ToleranceStudy {
    ToleranceOptions options;
    std::vector<ToleranceSample> samples; ///< index order
    ToleranceSummary summary;
    Status status = Status::Ok; ///< Cancelled: `samples` holds those done
};

/// The uniform double in (0, 1) of draw `k` of sample `i`: a SplitMix64 hash of
/// (seed, i, k), the same on every platform and for any split into shards.
double toleranceUniform(std::uint64_t seed, std::int64_t i, std::uint64_t k);
/// The standard normal variate of that draw (inverse normal CDF of toleranceUniform).
double toleranceNormal(std::uint64_t seed, std::int64_t i, std::uint64_t k);

/// Checks the options against the design (paths name numbers, distributions are sensible,
/// samples ≥ 1, 0 ≤ shard index < shard count). Throws DesignError naming the path or option
/// ("--shard", "--samples").
void validateTolerance(const Design& design, const ToleranceOptions& options);

/// The parameter values of sample i (order of options.vary).
std::vector<double> toleranceValues(const Design& design, const ToleranceOptions& options,
                                    std::int64_t i);
/// The design of sample i (the varied parameters set; "balance" elsewhere still solved on
/// build). Throws DesignError when a path cannot be set.
Design toleranceDesign(const Design& design, const ToleranceOptions& options, std::int64_t i);

/// Analyses one sample: never throws for a design that cannot be built (recorded instead).
ToleranceSample evaluateToleranceSample(const Design& design, const ToleranceOptions& options,
                                        std::int64_t i);

/// Runs this shard's samples (on options.threads workers; results in index order, identical
/// for any thread count). Progress: the fraction of this shard's samples done.
ToleranceResult runTolerance(const Design& design, const ToleranceOptions& options,
                             const Progress& progress = {});

/// Summary of any collection of samples: sorted by index first, so shards given in any order
/// summarise exactly as the unsharded run.
ToleranceSummary summarizeTolerance(std::vector<ToleranceSample> samples);

/// fn and peak T of the stable samples that have them, in the samples' order: what the
/// histograms of the Tolerance page and of the report show.
struct StableFigures {
    std::vector<double> fnHz, peakT;
};
StableFigures stableFigures(const std::vector<ToleranceSample>& samples);

/// Linear-interpolation percentile (p in [0, 1]) of ascending values (numpy's default).
double percentileSorted(const std::vector<double>& sorted, double p);

} // namespace isolab
