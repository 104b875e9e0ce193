#pragma once
/// @file Period.hpp
/// Amplitude-dependent natural frequency from the period integral (thesis Eq. 2.15):
/// T(E) = 2 ∫[q−, q+] sqrt(A(q) / (2(E − U(q)))) dq between the two turning points.

#include "analysis/Statics.hpp"

#include <string>
#include <vector>

namespace isolab {

struct AmplitudePoint {
    double amplitude = 0;          ///< upper turning point − operating point
    double fnHz = 0;               ///< 1/T; 0 when the motion escapes the well
    double lowerTurningPoint = 0;  ///< q− (from energy)
    double periodS = 0;            ///< T; +inf when it escapes
    bool escapes = false;          ///< the energy level reaches the well's barrier
};

struct FrequencyCurve {
    std::vector<AmplitudePoint> points;
    Status status = Status::Ok; ///< Ok, Unstable (no operating point) or BadAmplitude
    std::string reason;
};

/// fn at each amplitude (distance from the operating point to the upper turning point).
/// Relative accuracy `relTol` on the period. Needs a stable operating point.
FrequencyCurve fnVsAmplitude(const Model& model, const StaticResult& statics,
                             const std::vector<double>& amplitudes, double relTol = 1e-9);

/// A sensible default grid: `n` amplitudes from small to just below the escape amplitude
/// (or to the range end).
std::vector<double> defaultAmplitudes(const Model& model, const StaticResult& statics, int n = 40);

/// The period for the motion between q_op and the upper turning point q_op + amplitude.
/// Returns +inf when it escapes; throws std::domain_error for an amplitude <= 0.
double periodAtAmplitude(const Model& model, double qOp, double amplitude, double relTol = 1e-9,
                         double* lowerTurningPoint = nullptr);

} // namespace isolab
