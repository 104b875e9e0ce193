// The time-domain comfort check (SPEC §1.5): a seeded realisation of the base acceleration and
// the nonlinear relative motion A z'' + c z' + F(z) = −A ÿ, weighted by the digital filter.
#include "analysis/Comfort.hpp"
#include "numerics/Format.hpp"
#include "analysis/DynamicsInternal.hpp"

#include <boost/numeric/odeint.hpp>

#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace isolab {
namespace {

namespace odeint = boost::numeric::odeint;
using State = std::array<double, 2>; // u = z − z_op, u'

/// The relative motion with the base acceleration linear over the current step.
struct Relative {
    const Model* model;
    const detail::WellBounds* bounds;
    double qOp, A, c;
    double a0 = 0, slope = 0; ///< base acceleration at the step's start, and its rate
    double t0 = 0;
    void operator()(const State& s, State& d, double t) const {
        const double f = detail::forceExtended(*model, *bounds, qOp + s[0]);
        d[0] = s[1];
        d[1] = -(c * s[1] + f) / A - (a0 + slope * (t - t0));
    }
};

std::size_t nextPowerOfTwo(double x) {
    std::size_t n = 1;
    while (double(n) < x)
        n <<= 1;
    return n;
}

std::string seconds(double t) { return formatNumber(t, 4) + " s"; }

} // namespace

ComfortTime timeComfort(const Model& model, const StaticResult& statics, Weighting weighting,
                        const Progress& progress) {
    ComfortTime r;
    const Design& d = model.design();
    if (!detail::requireComfortInputs(d, statics, r))
        return r;
    const RandomExcitation& rx = *d.excitation.random;
    const OperatingPoint& op = *statics.operatingPoint;
    const double K = op.stiffness, A = op.inertia, c = d.viscousDamping;
    const double fn = K > 0 && A > 0 ? std::sqrt(K / A) / (2 * std::numbers::pi) : 0.0;

    // Sampling: 16 samples per period of the highest excitation frequency (the bilinear
    // weighting is then within ~1 % of the continuous one there), 40 per natural period, and at
    // least 256 Hz (the weighting's 100 Hz low-pass needs 2.5 × that); a power-of-two count
    // spanning exactly the duration, so the periodic series has no seam.
    const double fsMin = std::max({16 * rx.psd.back()[0], 40 * fn, 256.0});
    const std::size_t n = nextPowerOfTwo(rx.duration * fsMin);
    const double fs = double(n) / rx.duration, dt = 1 / fs;
    r.duration = rx.duration;
    r.sampleRate = fs;
    const std::vector<double> base = synthesizeSeries(rx.psd, fs, n, rx.seed);

    // Warm-up on the series' tail (it is periodic): the response and the filters start the
    // measured period in their stationary state. Several decay times of the isolator and of the
    // weighting's 0.4 Hz high-pass, at most one period.
    const double zeta = K > 0 && A > 0 ? c / (2 * std::sqrt(K * A)) : 0.0;
    double warm = 20.0;
    if (zeta > 0 && fn > 0)
        warm = std::max(warm, 8 / (zeta * 2 * std::numbers::pi * fn));
    else
        warm = rx.duration;
    const std::size_t nWarm = std::min(n, std::size_t(std::ceil(std::min(warm, rx.duration) * fs)));

    const detail::WellBounds bounds = detail::wellBounds(model, statics);
    Relative sys{&model, &bounds, op.q, A, c};
    odeint::runge_kutta4<State> stepper;
    DigitalWeighting wPayload(weighting, fs), wBase(weighting, fs);
    State x{0.0, 0.0};
    double sum2 = 0, sum4 = 0, peak = 0, base2 = 0, stroke = 0;
    const std::size_t total = nWarm + n;
    for (std::size_t k = 0; k < total; ++k) {
        const std::size_t j = (k + n - nWarm) % n; // sample at the step's start
        const double b0 = base[j], b1 = base[(j + 1) % n];
        sys.a0 = b0;
        sys.slope = (b1 - b0) * fs;
        sys.t0 = 0;
        stepper.do_step(sys, x, 0.0, dt);
        const double q = op.q + x[0];
        if (!std::isfinite(x[0]) || !bounds.inside(q)) {
            r.escaped = true;
            r.status = Status::Escaped;
            const double t = (double(k + 1) - double(nWarm)) * dt;
            r.reason = bounds.what(q) + " at t = " + seconds(t) +
                       (k < nWarm ? " (during the warm-up)" : "");
            break;
        }
        const double accel = -(c * x[1] + detail::forceExtended(model, bounds, q)) / A;
        const double aw = wPayload.process(accel);
        const double bw = wBase.process(b1);
        if (k >= nWarm) {
            sum2 += aw * aw;
            sum4 += aw * aw * aw * aw;
            peak = std::max(peak, std::abs(aw));
            base2 += bw * bw;
            stroke = std::max(stroke, std::abs(x[0]));
        }
        if ((k & 4095) == 0) {
            if (progress.cancelled()) {
                r.status = Status::Cancelled;
                r.reason = "cancelled";
                return r;
            }
            progress(double(k) / double(total));
        }
    }
    if (!r.escaped) { // an escaped run has no stationary figures
        r.payloadWeightedRms = std::sqrt(sum2 / double(n));
        r.baseWeightedRms = std::sqrt(base2 / double(n));
        r.seatPercent = r.baseWeightedRms > 0 ? 100 * r.payloadWeightedRms / r.baseWeightedRms : 0;
        r.vdv = std::pow(sum4 * dt, 0.25);
        r.crestFactor = r.payloadWeightedRms > 0 ? peak / r.payloadWeightedRms : 0;
    }
    r.strokeMax = stroke;
    progress(1.0);
    return r;
}

} // namespace isolab
