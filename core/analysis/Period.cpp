// The period integral (thesis Eq. 2.15) between the two turning points.
//
// T = 2 ∫[q−, q+] sqrt(A(q) / (2(E − U(q)))) dq has inverse square-root singularities at both
// turning points. Each half of the interval is mapped to σ ∈ [0, π/2] by q = c ± h cos σ
// (c, h the midpoint and half-width), so that the distance to the turning point is
// δ = 2h sin²(σ/2), computed without cancellation. With P = (E − U)/δ the integrand becomes
//     √(h A / P) · cos(σ/2),
// smooth and bounded on the closed interval (P → |F| at the turning point), and Gauss–Kronrod
// converges exponentially. Near the turning point E − U is a small difference of large numbers,
// so there P comes from the Taylor series of U about the turning point (exact jet, order 6)
// as long as that series has converged to rounding; farther away, the plain difference.
#include "analysis/Period.hpp"

#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <boost/math/tools/roots.hpp>

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace isolab {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct PeriodOutcome {
    double period = kInf;
    double lowerTurningPoint = 0;
    bool escapes = true;
};

/// P = (E − U)/δ at distance δ from the turning point qt (direction: +1 when q = qt + δ).
double slope(const Model& model, const Jet6& jt, double qt, double dir, double E, double delta) {
    // Taylor: U(qt + dir·δ) − U(qt) = Σ c_k (dir·δ)^k, and E = U(qt).
    double p = 0, t = 1;
    double last = 0;
    for (int k = 1; k <= 6; ++k) {
        const double term =
            -jt.c[static_cast<std::size_t>(k)] * t * (dir > 0 ? 1.0 : (k % 2 ? -1.0 : 1.0));
        p += term;
        if (k >= 5)
            last += std::abs(term);
        t *= delta;
    }
    if (last <= 1e-15 * std::abs(p))
        return p;
    return (E - model.energy(Group::Total, qt + dir * delta)) / delta;
}

/// The period for turning points q+ = qOp + amplitude and q− in [lo, hi] (U(lo) ≥ E > U(hi)).
PeriodOutcome periodBetween(const Model& model, double qOp, double amplitude, double lo, double hi,
                            double relTol) {
    PeriodOutcome out;
    const double qp = qOp + amplitude;
    const double E = model.energy(Group::Total, qp);
    auto g = [&](double q) { return model.energy(Group::Total, q) - E; };
    double glo = g(lo), ghi = g(hi);
    if (!(glo >= 0) || !(ghi < 0)) {
        out.lowerTurningPoint = lo;
        return out; // does not turn before lo: escapes
    }
    // A tighter bracket first: the mirror image of q+ is close for a near-symmetric well.
    const double guess = qOp - amplitude;
    if (guess > lo && guess < hi) {
        const double gg = g(guess);
        if (gg >= 0) {
            lo = guess;
            glo = gg;
        } else {
            hi = guess;
            ghi = gg;
        }
    }
    double qm = lo;
    if (glo != 0) {
        boost::uintmax_t iters = 200;
        const auto r = boost::math::tools::toms748_solve(
            g, lo, hi, glo, ghi, boost::math::tools::eps_tolerance<double>(), iters);
        qm = 0.5 * (r.first + r.second);
    }
    out.lowerTurningPoint = qm;

    const double h = 0.5 * (qp - qm);
    const Jet6 jp = model.jet(Group::Total, qp);
    const Jet6 jm = model.jet(Group::Total, qm);
    // Where E − U ≤ 0 inside (q−, q+) the motion does not span them: there is no period. Stop
    // the quadrature at the first such point — an integrand that is 0 on a patch made it refine
    // to its deepest level on every amplitude (a series chain with attracting magnets held the
    // GUI thread for minutes).
    struct NotAWell {};
    // Right half (q from c to q+) and left half (q− to c), each σ ∈ [0, π/2].
    auto half = [&](const Jet6& jt, double qt, double dir) {
        auto f = [&](double s) {
            const double sh = std::sin(0.5 * s);
            const double delta = 2 * h * sh * sh;
            const double p = delta > 0 ? slope(model, jt, qt, dir, E, delta)
                                       : -dir * jt.c[1]; // the limit |F(qt)|
            if (!(p > 0))
                throw NotAWell{};
            const double a = model.inertia(qt + dir * delta);
            return std::sqrt(h * a / p) * std::cos(0.5 * s);
        };
        double err = 0;
        return boost::math::quadrature::gauss_kronrod<double, 31>::integrate(
            f, 0.0, 0.5 * std::numbers::pi, 15, relTol, &err);
    };
    double right = 0, left = 0;
    try {
        right = half(jp, qp, -1.0);
        left = half(jm, qm, +1.0);
    } catch (const NotAWell&) {
        return out;
    }
    if (!std::isfinite(right + left))
        return out;
    out.period = 2 * (right + left);
    out.escapes = false;
    return out;
}

} // namespace

double periodAtAmplitude(const Model& model, double qOp, double amplitude, double relTol,
                         double* lowerTurningPoint) {
    if (!(amplitude > 0))
        throw std::domain_error("periodAtAmplitude: the amplitude must be positive");
    const double lo = model.design().range[0], hi = model.design().range[1];
    const double qp = qOp + amplitude;
    if (lowerTurningPoint)
        *lowerTurningPoint = lo;
    if (qp > hi)
        return kInf;
    // U must rise all the way from qOp to q+, or q+ is not a turning point of a motion about qOp.
    for (int i = 1; i <= 16; ++i)
        if (!(model.eval(Group::Total, qOp + amplitude * i / 16).F > 0))
            return kInf;
    // March left until U reaches E, or U turns down (a saddle: escape), or the range ends.
    const double E = model.energy(Group::Total, qp);
    double prev = qOp, step = 0.25 * amplitude;
    double found = std::numeric_limits<double>::quiet_NaN();
    while (prev > lo) {
        const double q = std::max(prev - step, lo);
        const PointValue v = model.eval(Group::Total, q);
        if (v.U >= E) {
            found = q;
            break;
        }
        if (!(v.F < 0))
            return kInf;
        prev = q;
        step *= 1.5;
    }
    if (!std::isfinite(found))
        return kInf;
    const PeriodOutcome o = periodBetween(model, qOp, amplitude, found, prev, relTol);
    if (lowerTurningPoint)
        *lowerTurningPoint = o.lowerTurningPoint;
    return o.period;
}

FrequencyCurve fnVsAmplitude(const Model& model, const StaticResult& statics,
                             const std::vector<double>& amplitudes, double relTol) {
    FrequencyCurve c;
    if (!statics.operatingPoint || !statics.well) {
        c.status = Status::Unstable;
        c.reason = statics.operatingPointReason.empty() ? "no stable operating point"
                                                        : statics.operatingPointReason;
        return c;
    }
    for (double a : amplitudes)
        if (!(a >= 0) || !std::isfinite(a)) {
            c.status = Status::BadAmplitude;
            c.reason = "amplitudes must be finite and not negative";
            return c;
        }
    const OperatingPoint& op = *statics.operatingPoint;
    const Well& w = *statics.well;
    c.points.reserve(amplitudes.size());
    for (double a : amplitudes) {
        AmplitudePoint p;
        p.amplitude = a;
        if (a == 0) {
            // The small-amplitude limit is the linear frequency.
            p.fnHz = op.fnHz;
            p.periodS = op.fnHz > 0 ? 1 / op.fnHz : kInf;
            p.lowerTurningPoint = op.q;
        } else if (a >= w.escapeAmplitude) {
            p.escapes = true;
            p.periodS = kInf;
            p.lowerTurningPoint = w.leftQ;
        } else {
            const PeriodOutcome o = periodBetween(model, op.q, a, w.leftQ, op.q, relTol);
            p.escapes = o.escapes;
            p.periodS = o.period;
            p.lowerTurningPoint = o.lowerTurningPoint;
            p.fnHz = o.escapes ? 0.0 : 1.0 / o.period;
        }
        c.points.push_back(p);
    }
    return c;
}

std::vector<double> defaultAmplitudes(const Model& model, const StaticResult& statics, int n) {
    std::vector<double> a;
    if (!statics.operatingPoint || !statics.well || n < 1)
        return a;
    const Well& w = *statics.well;
    double top = w.escapeAmplitude * (w.barrierIsRangeEnd ? 0.999 : 0.98);
    if (!(top > 0))
        top = 0.5 * (model.design().range[1] - statics.operatingPoint->q);
    for (int i = 1; i <= n; ++i)
        a.push_back(top * i / n);
    return a;
}

} // namespace isolab
