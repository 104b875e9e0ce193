// Free response with the full nonlinear inertia and force (SPEC §1.2 `free_response`):
//     A(q) q'' + ½A'(q) q'² + c q' + F(q) = 0,  q(0) = q_op + initial, q'(0) = 0.
#include "analysis/Dynamics.hpp"
#include "numerics/Format.hpp"
#include "analysis/DynamicsInternal.hpp"

#include <boost/numeric/odeint.hpp>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace isolab {
namespace {

namespace odeint = boost::numeric::odeint;
using State = std::array<double, 2>; // q, q'

struct Free {
    const Model* model;
    const detail::WellBounds* bounds;
    double c, h; ///< damping; difference step for A'(q)
    void operator()(const State& s, State& d, double /*t*/) const {
        const double q = std::clamp(s[0], bounds->lo, bounds->hi);
        const double A = model->inertia(q);
        // A' by a central difference: Element exposes A(q) on doubles only. A is smooth and
        // its derivative only weighs in at order q'², so 1e-10-level accuracy is ample.
        const double lo = std::max(q - h, bounds->lo), hi = std::min(q + h, bounds->hi);
        const double dA = hi > lo ? (model->inertia(hi) - model->inertia(lo)) / (hi - lo) : 0.0;
        const double f = detail::forceExtended(*model, *bounds, s[0]);
        d[0] = s[1];
        d[1] = -(0.5 * dA * s[1] * s[1] + c * s[1] + f) / A;
    }
};

/// Root of g on [a, b] (g(a), g(b) of opposite signs) by the Illinois variant of regula falsi.
template <class G> double bracketRoot(G g, double a, double b, double ga, double gb) {
    for (int k = 0; k < 100 && b - a > 1e-15 * std::max(1.0, std::abs(b)); ++k) {
        const double m = (a * gb - b * ga) / (gb - ga);
        const double gm = g(m);
        if (gm == 0)
            return m;
        if ((gm > 0) == (gb > 0)) {
            b = m;
            gb = gm;
            ga *= 0.5;
        } else {
            a = m;
            ga = gm;
            gb *= 0.5;
        }
    }
    return 0.5 * (a + b);
}

std::string seconds(double t) { return formatNumber(t, 4) + " s"; }

} // namespace

FreeResponse freeResponse(const Model& model, const StaticResult& statics, double initial,
                          double duration, int samples, const Progress& progress,
                          long maxSteps) {
    FreeResponse r;
    if (!requireOperatingPoint(statics, r))
        return r;
    const OperatingPoint& op = *statics.operatingPoint;
    const detail::WellBounds bounds = detail::wellBounds(model, statics);
    const double q0 = op.q + initial;
    if (!std::isfinite(initial) || !bounds.inside(q0)) {
        r.status = Status::Escaped;
        r.reason = "the initial displacement is outside the well";
        return r;
    }
    samples = std::max(samples, 2);
    if (!(duration > 0)) {
        // About ten periods at this amplitude: the linear stiffness, or the secant stiffness to
        // q0 when that is stiffer. A nearly flat well (K → 0) with a hardening term oscillates
        // far faster than its linear period: ten of those were 10⁵ s and a GUI that froze
        // (the monkey, seed 15).
        double K = op.stiffness;
        if (initial != 0) {
            const double secant =
                2 * (model.energy(Group::Total, q0) - model.energy(Group::Total, op.q)) /
                (initial * initial);
            if (std::isfinite(secant) && !(secant <= K))
                K = secant;
        }
        duration = K > 0 ? 10 * 2 * std::numbers::pi * std::sqrt(op.inertia / K) : 10.0;
    }
    // An amplitude far below the force's round-off (a typed 1e-303) would drive the step size to
    // nothing: the tolerance never scales below a millionth of the range.
    const double scale = std::max(std::abs(initial), 1e-6 * (bounds.hi - bounds.lo));
    const Free sys{&model, &bounds, model.design().viscousDamping,
                   1e-6 * std::max(std::abs(q0), bounds.hi - bounds.lo)};
    auto stepper =
        odeint::make_dense_output(1e-13 * scale, 1e-11, odeint::runge_kutta_dopri5<State>());
    const double dt0 = duration / samples;
    stepper.initialize(State{q0, 0.0}, 0.0, dt0);

    r.t.reserve(static_cast<std::size_t>(samples));
    r.q.reserve(static_cast<std::size_t>(samples));
    r.v.reserve(static_cast<std::size_t>(samples));
    std::vector<double> crossings;
    // Peaks on the side of the initial displacement; t = 0 (at rest) is the first.
    const double side = initial >= 0 ? 1.0 : -1.0;
    std::vector<double> peaks{std::abs(initial)};
    // The first sample is the initial state itself (dense output interpolates only after a step).
    r.t.push_back(0.0);
    r.q.push_back(q0);
    r.v.push_back(0.0);
    int next = 1;
    long steps = 0;
    State tmp{};
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    try {
        while (next < samples) {
            const double tn = duration * next / (samples - 1);
            if (stepper.current_time() >= tn) {
                stepper.calc_state(tn, tmp);
                r.t.push_back(tn);
                r.q.push_back(tmp[0]);
                r.v.push_back(tmp[1]);
                ++next;
                continue;
            }
            const State before = stepper.current_state();
            const auto [ta, tb] = stepper.do_step(sys);
            const State after = stepper.current_state();
            if (!bounds.inside(after[0]) || !std::isfinite(after[0])) {
                r.status = Status::Escaped;
                r.reason = bounds.what(std::isfinite(after[0]) ? after[0] : bounds.hi) + " at t = " +
                           seconds(tb);
                break;
            }
            const double za = before[0] - op.q, zb = after[0] - op.q;
            if (za != 0 && (za > 0) != (zb > 0)) {
                auto g = [&](double t) {
                    stepper.calc_state(t, tmp);
                    return tmp[0] - op.q;
                };
                crossings.push_back(zb == 0 ? tb : bracketRoot(g, ta, tb, za, zb));
            }
            // A peak on the initial side: q' changes sign from (towards the side) to (away).
            const double va = side * before[1], vb = side * after[1];
            if (va > 0 && vb <= 0 && ta > 0) {
                auto g = [&](double t) {
                    stepper.calc_state(t, tmp);
                    return side * tmp[1];
                };
                const double tp = vb == 0 ? tb : bracketRoot(g, ta, tb, va, vb);
                stepper.calc_state(tp, tmp);
                if (side * (tmp[0] - op.q) > 0)
                    peaks.push_back(side * (tmp[0] - op.q));
            }
            if (progress.cancelled()) {
                r.status = Status::Cancelled;
                r.reason = "cancelled";
                break;
            }
            if ((++steps & 255) == 0) {
                progress(std::min(1.0, tb / duration));
                if (std::chrono::steady_clock::now() > deadline) {
                    r.status = Status::Timeout;
                    r.reason = "stopped at t = " + seconds(tb);
                    break;
                }
            }
            if (steps >= maxSteps) {
                r.status = Status::Timeout;
                r.reason = "stopped after " + std::to_string(steps) + " steps at t = " +
                           seconds(tb);
                break;
            }
        }
    } catch (const std::exception& e) {
        r.status = Status::Failed;
        r.reason = e.what();
    }
    // Period: first to third crossing of the operating point (one whole oscillation).
    if (crossings.size() >= 3)
        r.periodS = crossings[2] - crossings[0];
    // Log decrement: mean over successive peaks, ignoring those lost in round-off.
    std::size_t n = 1;
    while (n < peaks.size() && peaks[n] > 1e-6 * peaks[0])
        ++n;
    if (n >= 2)
        r.logDecrement = std::log(peaks[0] / peaks[n - 1]) / static_cast<double>(n - 1);
    if (r.status == Status::Ok)
        progress(1.0);
    return r;
}

} // namespace isolab
