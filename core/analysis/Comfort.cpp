// Linear (spectral) comfort figures and vibration criteria (SPEC §1.5).
#include "analysis/Comfort.hpp"
#include "numerics/Grid.hpp"

#include <boost/math/quadrature/gauss_kronrod.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace isolab {
namespace {
constexpr double kTwoPi = 2 * std::numbers::pi;
} // namespace

Weighting defaultWeighting(const Design& design) {
    return design.payload.orientation == Orientation::Horizontal ? Weighting::Wd : Weighting::Wk;
}

const std::vector<std::string>& vcClassNames() {
    static const std::vector<std::string> names{"VC-A", "VC-B", "VC-C", "VC-D",
                                                "VC-E", "VC-F", "VC-G"};
    return names;
}

double vcLimit(int index, double fHz) {
    static constexpr double limitsUm[] = {50, 25, 12.5, 6.25, 3.12, 1.56, 0.78};
    const double v = limitsUm[std::clamp(index, 0, 6)] * 1e-6;
    // VC-A and VC-B allow constant acceleration below 8 Hz; the others stay constant.
    return index <= 1 && fHz < 8 ? v * 8 / fHz : v;
}

std::optional<int> vcClassMet(const std::vector<double>& bandsHz,
                              const std::vector<double>& velocityRms) {
    std::optional<int> met;
    for (int c = 0; c < int(vcClassNames().size()); ++c) {
        bool ok = true;
        for (std::size_t i = 0; i < bandsHz.size() && ok; ++i)
            ok = velocityRms[i] <= vcLimit(c, bandsHz[i]);
        if (!ok)
            break; // the classes are nested: failing one fails every stricter one
        met = c;
    }
    return met;
}

std::vector<double> vcBands() {
    std::vector<double> b;
    for (int n = 0; n <= 19; ++n)
        b.push_back(std::pow(10.0, n / 10.0));
    return b;
}

double integrateLog(const std::function<double(double)>& g, double a, double b,
                    const std::vector<double>& breaks) {
    if (!(b > a))
        return 0.0;
    std::vector<double> pts{a};
    for (double x : breaks)
        if (x > a && x < b)
            pts.push_back(x);
    pts.push_back(b);
    std::sort(pts.begin(), pts.end());
    double sum = 0;
    const auto inLog = [&](double u) {
        const double f = std::exp(u);
        return g(f) * f;
    };
    for (std::size_t i = 1; i < pts.size(); ++i) {
        const double u0 = std::log(pts[i - 1]), u1 = std::log(pts[i]);
        if (u1 > u0)
            sum += boost::math::quadrature::gauss_kronrod<double, 31>::integrate(inLog, u0, u1,
                                                                               12, 1e-9);
    }
    return sum;
}

std::vector<double> bandRms(const std::function<double(double)>& velocityPsd, double lo,
                            double hi, const std::vector<double>& breaks) {
    std::vector<double> out;
    const double h = std::pow(10.0, 1.0 / 20.0);
    for (double c : vcBands()) {
        const double a = std::max(c / h, lo), b = std::min(c * h, hi);
        out.push_back(std::sqrt(std::max(0.0, integrateLog(velocityPsd, a, b, breaks))));
    }
    return out;
}

double accelerationTransmissibility2(double K, double A, double c, double fHz) {
    const double w = kTwoPi * fHz, cw = c * w, d = K - A * w * w;
    return (K * K + cw * cw) / (d * d + cw * cw);
}

double strokeReceptance2(double K, double A, double c, double fHz) {
    const double w = kTwoPi * fHz, cw = c * w, d = K - A * w * w;
    return A * A / (d * d + cw * cw);
}

ComfortResult linearComfort(const Model& model, const StaticResult& statics, Weighting weighting,
                            int spectrumPoints) {
    ComfortResult r;
    r.weighting = weighting;
    const Design& d = model.design();
    if (!detail::requireComfortInputs(d, statics, r))
        return r;
    const PsdPoints& psd = d.excitation.random->psd;
    const double K = statics.operatingPoint->stiffness, A = statics.operatingPoint->inertia,
                 c = d.viscousDamping;
    const double lo = psd.front()[0], hi = psd.back()[0];
    // Quadrature breaks: the spectrum's corners and the resonance (narrow when lightly damped).
    std::vector<double> breaks;
    for (const auto& p : psd)
        breaks.push_back(p[0]);
    if (K > 0 && A > 0) {
        const double fn = std::sqrt(K / A) / kTwoPi, zeta = c / (2 * std::sqrt(K * A));
        for (double k : {-8.0, -3.0, -1.0, 0.0, 1.0, 3.0, 8.0})
            breaks.push_back(fn * (1 + k * std::max(zeta, 1e-4)));
        breaks.push_back(fn * 0.5);
        breaks.push_back(fn * 2);
    }
    const auto S = [&](double f) { return psdValue(psd, f); };
    const auto H2 = [&](double f) { return accelerationTransmissibility2(K, A, c, f); };
    const auto W2 = [&](double f) {
        const double w = weightingMagnitude(weighting, f);
        return w * w;
    };
    const auto Z2 = [&](double f) { return strokeReceptance2(K, A, c, f); };

    r.baseRms = std::sqrt(psdIntegral(psd));
    r.payloadRms = std::sqrt(integrateLog([&](double f) { return H2(f) * S(f); }, lo, hi, breaks));
    r.baseWeightedRms =
        std::sqrt(integrateLog([&](double f) { return W2(f) * S(f); }, lo, hi, breaks));
    r.payloadWeightedRms =
        std::sqrt(integrateLog([&](double f) { return W2(f) * H2(f) * S(f); }, lo, hi, breaks));
    r.seatPercent = r.baseWeightedRms > 0 ? 100 * r.payloadWeightedRms / r.baseWeightedRms : 0;
    r.strokeRms = std::sqrt(integrateLog([&](double f) { return Z2(f) * S(f); }, lo, hi, breaks));

    for (const double f : logspace(lo, hi, std::max(spectrumPoints, 2))) {
        const double s = S(f), h2 = H2(f), w2 = W2(f);
        r.spectra.frequencyHz.push_back(f);
        r.spectra.base.push_back(s);
        r.spectra.payload.push_back(h2 * s);
        r.spectra.baseWeighted.push_back(w2 * s);
        r.spectra.payloadWeighted.push_back(w2 * h2 * s);
        r.spectra.stroke.push_back(Z2(f) * s);
    }

    r.vc.bandsHz = vcBands();
    const auto toVelocity = [](double f) { return 1 / ((kTwoPi * f) * (kTwoPi * f)); };
    r.vc.baseVelocityRms =
        bandRms([&](double f) { return S(f) * toVelocity(f); }, lo, hi, breaks);
    r.vc.payloadVelocityRms =
        bandRms([&](double f) { return H2(f) * S(f) * toVelocity(f); }, lo, hi, breaks);
    r.vc.payloadClass = vcClassMet(r.vc.bandsHz, r.vc.payloadVelocityRms);
    r.vc.baseClass = vcClassMet(r.vc.bandsHz, r.vc.baseVelocityRms);
    return r;
}

ComfortResult computeComfort(const Model& model, const StaticResult& statics, Weighting weighting,
                             bool timeDomain, const Progress& progress) {
    ComfortResult r = linearComfort(model, statics, weighting);
    if (timeDomain && r.status == Status::Ok)
        r.time = timeComfort(model, statics, weighting, progress);
    return r;
}

} // namespace isolab
