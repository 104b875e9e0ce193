// ISO 2631-1 weightings, continuous and digital (bilinear transform with pre-warping).
#include "analysis/IsoWeighting.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace isolab {
namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;
const double kButterworthQ = 1 / std::numbers::sqrt2;

/// An analog section (B2 s² + B1 s + B0)/(A2 s² + A1 s + A0) and the angular frequency at
/// which its digital version is made exact.
struct Analog {
    double B2, B1, B0, A2, A1, A0, warpAt;
    std::complex<double> at(std::complex<double> s) const {
        return (B2 * s * s + B1 * s + B0) / (A2 * s * s + A1 * s + A0);
    }
};

std::vector<Analog> analogSections(Weighting w) {
    const WeightingParameters p = weightingParameters(w);
    const double w1 = kTwoPi * p.f1, w2 = kTwoPi * p.f2, w3 = kTwoPi * p.f3, w4 = kTwoPi * p.f4;
    std::vector<Analog> a{
        {1, 0, 0, 1, w1 / kButterworthQ, w1 * w1, w1},               // high-pass
        {0, 0, w2 * w2, 1, w2 / kButterworthQ, w2 * w2, w2},         // low-pass
        {0, 1 / w3, 1, 1 / (w4 * w4), 1 / (p.q4 * w4), 1, w4},       // a–v transition
    };
    if (p.hasStep) {
        const double w5 = kTwoPi * p.f5, w6 = kTwoPi * p.f6;
        a.push_back({1, w5 / p.q5, w5 * w5, 1, w6 / p.q6, w6 * w6, std::sqrt(w5 * w6)});
    }
    return a;
}

} // namespace

const char* toString(Weighting w) { return w == Weighting::Wk ? "wk" : "wd"; }

WeightingParameters weightingParameters(Weighting w) {
    if (w == Weighting::Wk)
        return {0.4, 100, 12.5, 12.5, 0.63, true, 2.37, 0.91, 3.35, 0.91};
    return {0.4, 100, 2.0, 2.0, 0.63, false, 0, 0, 0, 0};
}

std::complex<double> weightingResponse(Weighting w, double fHz) {
    const std::complex<double> s(0, kTwoPi * fHz);
    std::complex<double> h = 1;
    for (const Analog& a : analogSections(w))
        h *= a.at(s);
    return h;
}

double weightingMagnitude(Weighting w, double fHz) { return std::abs(weightingResponse(w, fHz)); }

DigitalWeighting::DigitalWeighting(Weighting w, double fs) : m_fs(fs) {
    const WeightingParameters p = weightingParameters(w);
    if (!(fs >= 2.5 * p.f2))
        throw std::invalid_argument("DigitalWeighting: the sample rate must be at least 2.5 f2");
    for (const Analog& a : analogSections(w)) {
        // s = c (1 − z⁻¹)/(1 + z⁻¹), c = ω0 / tan(ω0 T/2): the section is exact at ω0.
        const double c = a.warpAt / std::tan(a.warpAt / (2 * fs));
        const double c2 = c * c;
        const double n0 = a.B2 * c2 + a.B1 * c + a.B0, n1 = 2 * (a.B0 - a.B2 * c2),
                     n2 = a.B2 * c2 - a.B1 * c + a.B0;
        const double d0 = a.A2 * c2 + a.A1 * c + a.A0, d1 = 2 * (a.A0 - a.A2 * c2),
                     d2 = a.A2 * c2 - a.A1 * c + a.A0;
        m_sections.push_back({n0 / d0, n1 / d0, n2 / d0, d1 / d0, d2 / d0});
    }
    m_state.assign(m_sections.size(), {0.0, 0.0});
}

double DigitalWeighting::process(double x) {
    for (std::size_t i = 0; i < m_sections.size(); ++i) {
        const Biquad& b = m_sections[i];
        auto& z = m_state[i];
        const double y = b.b0 * x + z[0];
        z[0] = b.b1 * x - b.a1 * y + z[1];
        z[1] = b.b2 * x - b.a2 * y;
        x = y;
    }
    return x;
}

void DigitalWeighting::reset() { m_state.assign(m_sections.size(), {0.0, 0.0}); }

double DigitalWeighting::magnitude(double fHz) const {
    const std::complex<double> zi = std::polar(1.0, -kTwoPi * fHz / m_fs); // z⁻¹
    std::complex<double> h = 1;
    for (const Biquad& b : m_sections)
        h *= (b.b0 + b.b1 * zi + b.b2 * zi * zi) / (1.0 + b.a1 * zi + b.a2 * zi * zi);
    return std::abs(h);
}

} // namespace isolab
