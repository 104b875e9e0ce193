#pragma once
/// @file Comfort.hpp
/// Random base excitation: linear response spectra, ISO 2631-1 weighted figures (a_w, SEAT %),
/// a time-domain check with the nonlinear model (VDV, crest factor, stroke, escape) and the
/// vibration criteria (VC-A … VC-G) of one-third-octave band velocities (SPEC §1.5).

#include "analysis/IsoWeighting.hpp"
#include "analysis/RandomSignal.hpp"
#include "analysis/Statics.hpp"
#include "numerics/Progress.hpp"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace isolab {

/// Wk for a vertical payload, Wd for a horizontal one.
Weighting defaultWeighting(const Design& design);

/// Spectra on a log-spaced grid over the excitation's PSD: one-sided PSDs of acceleration
/// ((m/s²)²/Hz) and of the stroke z (m²/Hz).
struct ComfortSpectra {
    std::vector<double> frequencyHz, base, payload, baseWeighted, payloadWeighted, stroke;
};

/// One-third-octave band rms velocities against the VC curves.
struct VcResult {
    std::vector<double> bandsHz;            ///< centres 10^(n/10), n = 0 … 19
    std::vector<double> payloadVelocityRms; ///< m/s per band
    std::vector<double> baseVelocityRms;    ///< m/s per band
    std::optional<int> payloadClass;        ///< index into vcClassNames(), strictest met
    std::optional<int> baseClass;
};

/// "VC-A" … "VC-G".
const std::vector<std::string>& vcClassNames();
/// The limit (m/s rms per band) of class `index` (0 = VC-A) at band centre f.
double vcLimit(int index, double fHz);
/// The strictest class whose limit every band meets, or none.
std::optional<int> vcClassMet(const std::vector<double>& bandsHz,
                              const std::vector<double>& velocityRms);
/// Band centres 10^(n/10) Hz, n = 0 … 19 (edges centre·10^(±1/20)).
std::vector<double> vcBands();
/// One-third-octave band rms values √∫ S_v df of a velocity PSD (zero outside [lo, hi]).
std::vector<double> bandRms(const std::function<double(double)>& velocityPsd, double lo,
                            double hi, const std::vector<double>& breaks);

struct ComfortTime {
    double payloadWeightedRms = 0, baseWeightedRms = 0, seatPercent = 0;
    double vdv = 0;         ///< (∫ a_w⁴ dt)^¼ of the payload, m/s^1.75
    double crestFactor = 0; ///< max |a_w| / a_w rms of the payload
    double strokeMax = 0;   ///< largest |z − z_op|
    bool escaped = false;
    double duration = 0, sampleRate = 0; ///< as run (s, Hz)
    Status status = Status::Ok; ///< Ok, Escaped, Cancelled, Unstable, NoRandomExcitation
    std::string reason;
};

struct ComfortResult {
    Weighting weighting = Weighting::Wk;
    double baseRms = 0, payloadRms = 0, baseWeightedRms = 0, payloadWeightedRms = 0;
    double seatPercent = 0, strokeRms = 0;
    ComfortSpectra spectra;
    VcResult vc;
    std::optional<ComfortTime> time;
    Status status = Status::Ok; ///< Ok, NoRandomExcitation, Unstable
    std::string reason;
};

namespace detail {
/// Comfort needs excitation.random and a stable operating point: true when both are there,
/// otherwise sets `result.status` (NoRandomExcitation, Unstable) and `result.reason`.
template <class Result>
bool requireComfortInputs(const Design& design, const StaticResult& statics, Result& result) {
    if (!design.excitation.random) {
        result.status = Status::NoRandomExcitation;
        result.reason = "the design has no random excitation (excitation.random)";
        return false;
    }
    return requireOperatingPoint(statics, result);
}
} // namespace detail

/// |H|² of the payload's absolute acceleration over the base acceleration at the operating
/// point: (K² + (cω)²)/((K − Aω²)² + (cω)²).
double accelerationTransmissibility2(double K, double A, double c, double fHz);
/// |Z/Ÿ|² of the stroke over the base acceleration: A²/((K − Aω²)² + (cω)²).
double strokeReceptance2(double K, double A, double c, double fHz);

/// The linear (spectral) figures and the VC bands: cheap, for every mouse move.
ComfortResult linearComfort(const Model& model, const StaticResult& statics, Weighting weighting,
                            int spectrumPoints = 300);

/// The time-domain check: a seeded realisation of the base acceleration over
/// `excitation.random.duration`, the nonlinear relative motion A z'' + c z' + F(z) = −A ÿ
/// integrated with Boost.Odeint (RK4 at the sample step, input linear between samples, after a
/// warm-up on the series' periodic tail so the figures are stationary), the weighting applied as
/// the digital filter.
ComfortTime timeComfort(const Model& model, const StaticResult& statics, Weighting weighting,
                        const Progress& progress = {});

/// linearComfort, then timeComfort when `timeDomain`.
ComfortResult computeComfort(const Model& model, const StaticResult& statics, Weighting weighting,
                             bool timeDomain, const Progress& progress = {});

/// ∫ g(f) df over [a, b] (adaptive Gauss–Kronrod in ln f, split at `breaks`).
double integrateLog(const std::function<double(double)>& g, double a, double b,
                    const std::vector<double>& breaks);

} // namespace isolab
