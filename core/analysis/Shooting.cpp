#include "analysis/Shooting.hpp"

#include <boost/numeric/odeint.hpp>

#include <cmath>
#include <numbers>

namespace isolab::detail {
namespace {

namespace odeint = boost::numeric::odeint;
/// z, z', then the two columns (ξ, η) of the monodromy matrix in the scaled coordinates
/// (δz, δz'/ω), where both entries of a column are of order one.
using State6 = std::array<double, 6>;
using Dopri = odeint::runge_kutta_dopri5<State6>;

/// The sweep's error test on z, z'; a fixed 1e-7 on the variational part.
struct SplitErrorChecker {
    double absTol = 1e-12, relTol = 1e-8;
    template <class Algebra, class State, class Deriv, class Err, class Time>
    double error(Algebra&, const State& x, const Deriv& dxdt, Err& err, Time dt) const {
        double e = 0;
        for (std::size_t i = 0; i < 6; ++i) {
            const double a = i < 2 ? absTol : 1e-7, r = i < 2 ? relTol : 1e-7;
            const double scale = a + r * (std::abs(x[i]) + std::abs(dt) * std::abs(dxdt[i]));
            e = std::max(e, std::abs(err[i]) / scale);
        }
        return e;
    }
};

struct Variational {
    const ShootingProblem* p;
    void operator()(const State6& s, State6& d, double t) const {
        double f = 0, k = 0;
        p->field->forceStiffness(p->qOp + s[0], f, k);
        f -= p->fOp;
        d[0] = s[1];
        d[1] = (p->P * std::sin(p->w * t) - p->c * s[1] - f) / p->A;
        // ξ' = ω η,  η' = −(c ω η + K ξ) / (A ω)
        for (std::size_t j = 2; j < 6; j += 2) {
            d[j] = p->w * s[j + 1];
            d[j + 1] = -(p->c * p->w * s[j + 1] + k * s[j]) / (p->A * p->w);
        }
    }
};

} // namespace

ShootingResult shootPeriodicOrbit(const ShootingProblem& p, std::array<double, 2> start,
                                  int maxIterations) {
    ShootingResult r;
    const double T = 2 * std::numbers::pi / p.w;
    const Variational sys{&p};
    const std::array<double, 2> s0 = start;
    std::array<double, 2> s = start;
    double dt = T / 50;
    for (int it = 0; it < maxIterations; ++it) {
        r.iterations = it + 1;
        odeint::controlled_runge_kutta<Dopri, SplitErrorChecker> stepper(
            SplitErrorChecker{p.absTol, p.relTol});
        State6 y{s[0], s[1], 1, 0, 0, 1};
        double t = 0;
        long steps = 0;
        while (T - t > 1e-12 * T) {
            double h = std::min(dt, T - t);
            const bool clipped = h < dt; // cut to land on T: keep the stepper's own size
            const bool ok = stepper.try_step(sys, y, t, h) == odeint::success;
            if (ok) {
                const double q = p.qOp + y[0];
                if (!std::isfinite(q) || !p.field->bounds().inside(q))
                    return r;
            }
            if (!ok || !clipped)
                dt = h;
            if (++steps > 200000)
                return r;
        }
        r.steps += steps;
        // Residual of the period map and Newton on (M − I) d = −res, scaled coordinates.
        const double res0 = y[0] - s[0], res1 = (y[1] - s[1]) / p.w;
        const double m11 = y[2] - 1, m21 = y[3], m12 = y[4], m22 = y[5] - 1;
        const double det = m11 * m22 - m12 * m21;
        if (!(std::abs(det) > 0) || !std::isfinite(det))
            return r;
        const double d0 = -(m22 * res0 - m12 * res1) / det;
        const double d1 = -(-m21 * res0 + m11 * res1) / det;
        s[0] += d0;
        s[1] += p.w * d1;
        const double size = std::hypot(s[0], s[1] / p.w);
        // Multipliers of M (at the last iterate: as close as the Newton direction needs).
        const double tr = y[2] + y[5], dm = y[2] * y[5] - y[4] * y[3];
        const std::complex<double> disc = std::sqrt(std::complex<double>(tr * tr - 4 * dm));
        r.multipliers = {0.5 * (tr + disc), 0.5 * (tr - disc)};
        if (std::hypot(d0, d1) <= 1e-9 * size + 1e-12 * p.absTol) {
            r.converged = true;
            r.state = s;
            r.size = size;
            r.correction = std::hypot(s[0] - s0[0], (s[1] - s0[1]) / p.w);
            return r;
        }
    }
    return r;
}

} // namespace isolab::detail
