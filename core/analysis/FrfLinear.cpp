// Closed-form linear transmissibility at the operating point, the frequency grid and dispatch.
#include "analysis/Dynamics.hpp"
#include "numerics/Grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace isolab {

std::vector<double> frequencyGrid(const Design& design) {
    const Excitation& e = design.excitation;
    if (e.points <= 0 || !(e.fMin > 0) || !(e.fMax > 0))
        return {};
    if (e.fMax == e.fMin)
        return {e.fMin};
    return logspace(e.fMin, e.fMax, e.points);
}

FrfResult linearFrf(const Model& model, const StaticResult& statics, const FrfOptions& options) {
    FrfResult r;
    r.method = FrfMethod::Linear;
    r.hasUp = true;
    r.hasDown = false;
    r.up.frequencyHz =
        options.frequenciesHz.empty() ? frequencyGrid(model.design()) : options.frequenciesHz;
    if (!requireOperatingPoint(statics, r)) {
        r.up.frequencyHz.clear();
        return r;
    }
    const double K = statics.operatingPoint->stiffness;
    const double A = statics.operatingPoint->inertia;
    const double c = model.design().viscousDamping;
    const Excitation& ex = model.design().excitation;
    const bool force = ex.kind == ExcitationKind::Force;
    const double Y = options.amplitude > 0 ? options.amplitude : ex.amplitude;
    const double F0 = options.force > 0 ? options.force : ex.force;
    // The force transmissibility |K + icω|/|K − Aω² + icω| equals the base one; only the
    // stroke differs: |Z| = A ω² Y/|…| (base) or F0/|…| (force).
    // Dimensional form T² = (K² + (cω)²)/((K − Aω²)² + (cω)²): identical to the r, ζ form but
    // also defined for a quartic (K = 0) well, where ζ and r are infinite.
    for (double f : r.up.frequencyHz) {
        const double w = 2 * std::numbers::pi * f;
        const double cw = c * w;
        const double den = (K - A * w * w) * (K - A * w * w) + cw * cw;
        const double T = den > 0 ? std::sqrt((K * K + cw * cw) / den)
                                 : std::numeric_limits<double>::infinity();
        r.up.transmissibility.push_back(T);
        const double drive = force ? F0 : A * w * w * Y;
        r.up.responseAmplitude.push_back(den > 0 ? drive / std::sqrt(den)
                                                 : std::numeric_limits<double>::infinity());
        // A linear steady state is a pure sine: the peak-to-peak ratio equals T.
        r.up.peakToPeak.push_back(T);
        r.up.converged.push_back(true);
    }
    if (K > 0 && A > 0) {
        const double fn = std::sqrt(K / A) / (2 * std::numbers::pi);
        const double zeta = c / (2 * std::sqrt(K * A));
        r.summary.isolationOnsetHz = std::numbers::sqrt2 * fn;
        if (zeta > 0) {
            // dT²/dr = 0 ⇔ 2ζ²r⁴ + r² − 1 = 0 ⇒ r² = (√(1+8ζ²) − 1)/(4ζ²).
            const double rp = std::sqrt(std::sqrt(1 + 8 * zeta * zeta) - 1) / (2 * zeta);
            const double tz = 2 * zeta * rp;
            r.summary.peakFrequencyHz = fn * rp;
            r.summary.peakTransmissibility =
                std::sqrt((1 + tz * tz) / ((1 - rp * rp) * (1 - rp * rp) + tz * tz));
        } else {
            // Undamped: the peak is at fn and unbounded; no finite T to report.
            r.summary.peakFrequencyHz = fn;
        }
    } else {
        r.reason = "zero linear stiffness at the operating point: no linear resonance";
    }
    return r;
}

FrfResult computeFrf(const Model& model, const StaticResult& statics, const FrfOptions& options,
                     const Progress& progress) {
    switch (options.method) {
    case FrfMethod::Linear:
        return linearFrf(model, statics, options);
    case FrfMethod::Time:
        return timeFrf(model, statics, options, progress);
    case FrfMethod::HarmonicBalance:
        return harmonicBalanceFrf(model, statics, options, progress);
    }
    return linearFrf(model, statics, options);
}

const char* toString(FrfMethod m) {
    switch (m) {
    case FrfMethod::Linear:
        return "linear";
    case FrfMethod::Time:
        return "time";
    case FrfMethod::HarmonicBalance:
        return "hb";
    }
    return "linear";
}

} // namespace isolab
