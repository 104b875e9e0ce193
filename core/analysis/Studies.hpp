#pragma once
/// @file Studies.hpp
/// Parameter studies: sweep, solve for a target fn, load sensitivity (SPEC §1.2).

#include "analysis/Statics.hpp"
#include "numerics/Progress.hpp"

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace isolab {

struct SweepPoint {
    double value = 0;
    bool ok = false;      ///< the design could be built and has a stable operating point
    std::string reason;   ///< why not
    double fnHz = 0;      ///< linear fn at the operating point (0 when !ok)
    double stiffness = 0; ///< K at the operating point (or at the nearest equilibrium)
    bool stable = false;
    std::optional<double> peakTransmissibility; ///< linear FRF peak, when asked for
    std::optional<double> peakFrequencyHz;
};

struct SweepResult {
    std::string param;
    std::vector<SweepPoint> points;
    Status status = Status::Ok; ///< Ok, Cancelled or Invalid
    std::string reason;         ///< why, when not Ok
};

/// Sets the parameter at `path` to `steps` equally spaced values from `from` to `to`.
/// Throws DesignError for a path that names nothing or steps < 1.
SweepResult sweepParameter(const Design& design, const std::string& path, double from, double to,
                           int steps, bool withFrf = false, const Progress& progress = {});

/// Signed linear frequency: +fn where the operating point is stable, −√(|K|/A)/2π at the
/// equilibrium nearest the design's operating point where it is not, so that a root search
/// or an optimiser can cross the stability limit. NaN when there is no equilibrium at all.
double signedFnHz(const Model& model, const StaticResult& statics);

struct SolveResult {
    bool ok = false;
    double value = 0;
    double fnHz = 0;
    std::string reason; ///< e.g. "no value in [a, b] gives fn = 0.5 Hz (fn spans 0.9 … 1.7 Hz)"
};

/// The parameter value giving linear fn = target at the operating point: bracketed root
/// (TOMS 748) of a signed frequency (negative where unstable, so the root crosses stability
/// smoothly). Default bracket: [value/10, value·10] (or [value−1, value+1] for value 0).
SolveResult solveForFn(const Design& design, const std::string& path, double targetFnHz,
                       std::optional<std::pair<double, double>> bracket = {});

struct LoadPoint {
    double mass = 0;
    /// fn (Hz) for each recenter mode: none, continuous, ratchet; nullopt where unstable.
    std::optional<double> fnNone, fnContinuous, fnRatchet;
    /// static equilibrium (q) for each mode, nullopt where unstable
    std::optional<double> qNone, qContinuous, qRatchet;
};

struct LoadSensitivity {
    std::vector<LoadPoint> points;
    double ratchetStep = 0;
    Status status = Status::Ok; ///< Ok, Cancelled or Invalid
    std::string reason;         ///< why, when not Ok
};

/// fn against payload mass from m1 to m2 (`steps` values). "balance" is solved at the design
/// mass and then frozen; the added system's center follows the original system's static
/// equilibrium exactly (continuous) or to the nearest ratchet tooth (ratchet).
LoadSensitivity loadSensitivity(const Design& design, double m1, double m2, int steps,
                                const Progress& progress = {});

} // namespace isolab
