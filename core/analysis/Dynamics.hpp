#pragma once
/// @file Dynamics.hpp
/// Base-excitation transmissibility and free response (SPEC §1.2).
/// Relative coordinate z = q − y, harmonic base y = Y sin ωt:
///     A z'' + c z' + F(z) = −A y''   (A taken at the operating point).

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
    double steadyTol = 1e-6; ///< relative change of the fundamental between consecutive periods
    double odeRelTol = 1e-8;
    double odeAbsTol = 1e-12; ///< scaled by the amplitude
    int maxPeriods = 4000;    ///< per frequency, then the point is flagged "not converged"
    bool parallel = true;     ///< up and down sweeps on two threads
    /// Wall-clock guard for the whole computation; then status "timeout" (never a hang).
    double maxWallSeconds = 120;
};

struct FrfBranch {
    std::vector<double> frequencyHz;
    std::vector<double> transmissibility; ///< |X|/|Y| of the fundamental of q = z + y
    std::vector<double> peakToPeak;       ///< peak-to-peak ratio of q over y
    std::vector<bool> converged;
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
    std::string status = "ok"; ///< "ok", "cancelled", "escaped", "unstable", …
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

/// Dispatches on options.method.
FrfResult computeFrf(const Model& model, const StaticResult& statics, const FrfOptions& options,
                     const Progress& progress = {});

struct FreeResponse {
    std::vector<double> t, q, v;
    std::optional<double> periodS;      ///< from zero crossings about the operating point
    std::optional<double> logDecrement; ///< from successive peaks
    std::string status = "ok";
    std::string reason;
};

/// Free response from q(0) = q_op + initial, q'(0) = 0, over `duration` seconds (0: ten linear
/// periods), sampled at `samples` points. Uses the full nonlinear A(q) and F(q).
FreeResponse freeResponse(const Model& model, const StaticResult& statics, double initial,
                          double duration = 0, int samples = 2000, const Progress& progress = {});

const char* toString(FrfMethod m);

} // namespace isolab
