#pragma once
/// @file IsoWeighting.hpp
/// ISO 2631-1 frequency weightings Wk (vertical) and Wd (horizontal) built from their filter
/// definitions (SPEC §1.5): the continuous response for spectra and a digital cascade of
/// biquads (bilinear transform, each section pre-warped at its own corner) for time series.

#include <array>
#include <complex>
#include <vector>

namespace isolab {

enum class Weighting { Wk, Wd };

/// "wk" / "wd".
const char* toString(Weighting w);

/// The corner frequencies (Hz) and quality factors of a weighting (ISO 2631-1 Table 3).
struct WeightingParameters {
    double f1, f2, f3, f4, q4;
    bool hasStep;
    double f5, q5, f6, q6;
};
WeightingParameters weightingParameters(Weighting w);

/// Continuous weighting W(2πi f): band limiting (high-pass f1, low-pass f2, Q = 1/√2) times the
/// acceleration–velocity transition times the upward step (Wk only).
std::complex<double> weightingResponse(Weighting w, double fHz);
/// |W(f)|.
double weightingMagnitude(Weighting w, double fHz);

/// One second-order section y = (b0 + b1 z⁻¹ + b2 z⁻²)/(1 + a1 z⁻¹ + a2 z⁻²) x.
struct Biquad {
    double b0 = 1, b1 = 0, b2 = 0, a1 = 0, a2 = 0;
};

/// The weighting as a digital filter at sample rate `fs` (Hz, at least 2.5 f2 = 250 Hz).
class DigitalWeighting {
public:
    DigitalWeighting(Weighting w, double fs);
    /// Filters one sample (direct form II transposed, state kept between calls).
    double process(double x);
    void reset();
    /// |H(e^{iωT})| of the cascade at f (Hz).
    double magnitude(double fHz) const;
    const std::vector<Biquad>& sections() const { return m_sections; }

private:
    std::vector<Biquad> m_sections;
    std::vector<std::array<double, 2>> m_state;
    double m_fs;
};

} // namespace isolab
