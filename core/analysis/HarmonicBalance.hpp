#pragma once
/// @file HarmonicBalance.hpp
/// Harmonic balance with pseudo-arc-length continuation and Floquet stability (SPEC §1.4).
/// `harmonicBalanceFrf` (Dynamics.hpp) returns the branch as an FrfResult; this header gives
/// the points with their Fourier coefficients and multipliers (tests, later the GUI).

#include "analysis/Dynamics.hpp"

#include <array>
#include <complex>
#include <vector>

namespace isolab {

/// One converged point of the branch.
struct HbPoint {
    double frequencyHz = 0;
    /// z(τ) = c[0] + Σ_k c[2k−1] cos kτ + c[2k] sin kτ, τ = ωt, q units; z = q − y (base) or
    /// q − q_op (force); the forcing is P sin ωt.
    std::vector<double> coefficients;
    double transmissibility = 0, responseAmplitude = 0;
    std::array<std::complex<double>, 2> multipliers{};
    bool stable = true;
    double arcLength = 0; ///< scaled arc length from the start of the branch
};

struct HbBranch {
    std::vector<HbPoint> points; ///< arc-length order
    std::vector<FrfFold> folds;
    std::vector<double> periodDoublingHz;
    int harmonics = 0;
    double truncation = 0; ///< max over the branch of |highest harmonic| / |fundamental|
    Status status = Status::Ok; ///< Ok, Unstable, Escaped, NotConverged, Cancelled, Timeout
    std::string reason;
};

/// Traces the branch from f_min to f_max (or the range of options.frequenciesHz).
HbBranch traceHarmonicBalance(const Model& model, const StaticResult& statics,
                              const FrfOptions& options, const Progress& progress = {});

/// z(t) and z'(t) of a point at time t (seconds), from its coefficients.
std::array<double, 2> hbState(const HbPoint& p, double t);

} // namespace isolab
