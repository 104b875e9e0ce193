#pragma once
/// @file Dynamics.hpp
/// Transmissibility and free response (SPEC §1.2–1.4).
/// Base excitation: relative coordinate z = q − y, harmonic base y = Y sin ωt:
///     A z'' + c z' + F(z) = −A y''   (A taken at the operating point), T = |X|/|Y|.
/// Force excitation: base fixed, z = q − q_op, A z'' + c z' + F(q) − F(q_op) = F0 sin ωt,
///     T = |F_T|/F0 of the fundamental, F_T = F(q) − F(q_op) + c z' (force to the ground).

#include "analysis/Statics.hpp"
#include "numerics/Progress.hpp"

#include <optional>
#include <string>
#include <vector>

namespace isolab {

enum class FrfMethod { Linear, Time, HarmonicBalance };
enum class SweepDirection { Up, Down, Both };

struct FrfOptions {
    FrfMethod method = FrfMethod::Linear;
    SweepDirection direction = SweepDirection::Both;
    std::vector<double> frequenciesHz; ///< empty: excitation.points log-spaced f_min … f_max
    double amplitude = 0;              ///< base amplitude Y; 0: the design's excitation.amplitude
    double force = 0;                  ///< force amplitude F0; 0: the design's excitation.force
    int harmonics = 7;                 ///< HB: harmonics above the mean
    /// HB: multiplies the continuation's largest step (about one grid step). Above 1 the
    /// branch has up to that many times fewer points, for interactive use (a drag); the folds
    /// stay refined to 1e-6 and the stability is that of each point. Clamped to [0.1, 16].
    double hbStepScale = 1;
    double steadyTol = 1e-6; ///< relative change of the fundamental between consecutive periods
    double odeRelTol = 1e-8;
    double odeAbsTol = 1e-12; ///< scaled by the amplitude
    int maxPeriods = 4000;    ///< per frequency, then the point is flagged "not converged"
    /// Time method: the up and down sweeps on two threads. HB: the two walks (below) at once;
    /// the branch is the same either way.
    bool parallel = true;
    /// HB: walk the branch from both ends, from f_max down to about the middle of the linear
    /// response's arc length and from f_min up until it meets that walk (false: from f_min
    /// only, the reference of the tests). The points beyond the meeting differ between the two
    /// settings, not the folds (1e-6) nor the summary.
    bool hbTwoEnds = true;
    /// Time and HB methods: read an all-analytic force law from a piecewise Chebyshev fit built
    /// once per sweep or branch (checked error below 1e-12 of the force scale); false: the
    /// elements themselves on every evaluation (the reference path of the tests).
    bool approximateForce = true;
    /// Time method: start each frequency on the stable periodic orbit that the carried state
    /// settles to, found by shooting (Newton on the period map), where that orbit is clear
    /// (stable, near the carried state, not near a fold); the steady-state test then runs as
    /// usual from there. False: every frequency integrates its whole transient.
    bool shootingStart = true;
    /// Wall-clock guard for the whole computation; then Status::Timeout (never a hang).
    double maxWallSeconds = 120;
};

struct FrfBranch {
    std::vector<double> frequencyHz;
    std::vector<double> transmissibility; ///< |X|/|Y| (base) or |F_T|/F0 (force), fundamental
    std::vector<double> responseAmplitude; ///< fundamental amplitude of z (stroke), q units
    std::vector<double> peakToPeak;       ///< peak-to-peak ratio of q over y (base)
    std::vector<bool> converged;
    std::vector<bool> stable;             ///< HB: every Floquet multiplier inside the unit circle
};

/// A fold (turning point) of a harmonic-balance branch.
struct FrfFold {
    double frequencyHz = 0, transmissibility = 0, responseAmplitude = 0;
    bool jumpDown = false; ///< where the resonant stable branch ends; else the jump back up
    std::size_t before = 0; ///< the fold lies between branch points `before` and `before + 1`
};

struct FrfSummary {
    std::optional<double> peakFrequencyHz, peakTransmissibility, isolationOnsetHz;
    std::optional<double> jumpUpHz, jumpDownHz;
};

struct FrfResult {
    FrfMethod method = FrfMethod::Linear;
    /// Linear/HB: `up` only. Time: `up` and/or `down` per the direction.
    FrfBranch up, down;
    bool hasUp = true, hasDown = false;
    FrfSummary summary;
    std::vector<FrfFold> folds;     ///< HB, in branch order
    int harmonics = 0;              ///< HB
    std::optional<double> truncation; ///< HB: max over the branch of |highest harmonic|/|fundamental|
    std::vector<double> periodDoublingHz; ///< HB: where a multiplier passes through −1
    Status status = Status::Ok; ///< Ok, Cancelled, Escaped, Unstable, Timeout, Unbounded, …
    std::string reason;        ///< e.g. "escaped the well at 3.4 Hz"
};

/// The frequency grid of a design (excitation.points, log-spaced f_min … f_max).
std::vector<double> frequencyGrid(const Design& design);

/// Closed-form linear transmissibility at the operating point:
/// T = √((1+(2ζr)²)/((1−r²)²+(2ζr)²)). Summary values exact.
FrfResult linearFrf(const Model& model, const StaticResult& statics, const FrfOptions& options);

/// Stepped-sine time-domain transmissibility (Boost.Odeint, dopri5 dense output), sweeping up
/// and/or down carrying the state; jumps refined by bisection to 0.1 %.
FrfResult timeFrf(const Model& model, const StaticResult& statics, const FrfOptions& options,
                  const Progress& progress = {});

/// Harmonic balance with pseudo-arc-length continuation from f_min to f_max and the stability
/// of every point (HarmonicBalance.cpp; SPEC §1.4). The branch is in arc-length order.
FrfResult harmonicBalanceFrf(const Model& model, const StaticResult& statics,
                             const FrfOptions& options, const Progress& progress = {});

/// Dispatches on options.method.
FrfResult computeFrf(const Model& model, const StaticResult& statics, const FrfOptions& options,
                     const Progress& progress = {});

struct FreeResponse {
    std::vector<double> t, q, v;
    std::optional<double> periodS;      ///< from zero crossings about the operating point
    std::optional<double> logDecrement; ///< from successive peaks
    Status status = Status::Ok; ///< Ok, Unstable, Escaped, Cancelled, Timeout, Failed
    std::string reason;
};

/// Free response from q(0) = q_op + initial, q'(0) = 0, over `duration` seconds (0: about ten
/// periods at this amplitude), sampled at `samples` points. Uses the full nonlinear A(q) and
/// F(q). It stops with Status::Timeout after `maxSteps` integration steps (the GUI computes it
/// while the user waits) or a minute.
FreeResponse freeResponse(const Model& model, const StaticResult& statics, double initial,
                          double duration = 0, int samples = 2000, const Progress& progress = {},
                          long maxSteps = 50'000'000);

const char* toString(FrfMethod m);

} // namespace isolab
