// Stepped-sine time-domain transmissibility (SPEC §1.2 `frf`, method `time`).
//
// Each frequency is integrated whole period by whole period from the state the previous
// frequency ended in, until the fundamental of the absolute displacement stops changing. Every
// frequency starts at t = 0, where y = 0: the switch happens at a whole period, so the forcing
// is continuous in value and only its frequency changes.
//
// The state carried from one frequency to the next is the payload's *absolute* position and
// velocity (x, x'), as on a shaker that changes frequency at a zero crossing: the base velocity
// Yω jumps, the payload's does not. Carrying the relative velocity instead would start every
// high-frequency point with a free oscillation of about (Δω/ωn)·Y, many times the isolated
// response, and the light damping then takes hundreds of periods to remove it.
#include "analysis/Dynamics.hpp"
#include "analysis/DynamicsInternal.hpp"
#include "analysis/ForceField.hpp"
#include "analysis/Shooting.hpp"
#include "analysis/SteppedSineInternal.hpp"

#include <boost/numeric/odeint.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <complex>
#include <cstdio>
#include <future>
#include <limits>
#include <mutex>
#include <numbers>
#include <optional>

namespace isolab {
namespace {

namespace odeint = boost::numeric::odeint;
using State = std::array<double, 2>; // z, z' inside an integration; x, x' when carried
using Clock = std::chrono::steady_clock;

constexpr int kSamplesPerPeriod = 64; // trapezoid rule on a periodic signal: spectral accuracy
constexpr int kMinPeriods = 3;
constexpr int kCalmPeriodsNeeded = 2; // a beating transient can look still for one period
constexpr long kMaxStepsPerPeriod = 200000;
/// A shooting start is taken when the orbit lies within this fraction of its size from the
/// carried state.
constexpr double kShotReach = 0.3;

enum class Outcome { Converged, NotConverged, Escaped, Cancelled, Timeout, Failed };

struct PointResult {
    Outcome outcome = Outcome::Failed;
    double transmissibility = 0;
    double responseAmplitude = 0;
    double peakToPeak = 0;
    double escapeQ = 0;
    std::string failure;
    int periods = 0;
    long steps = 0;
};

/// A z'' + c z' + F(q_op + z) − F(q_op) = P sin ωt, P = A Y ω² (base) or F0 (force).
struct Forced {
    const detail::ForceField* field;
    double qOp, fOp, A, c, P, w;
    void operator()(const State& s, State& d, double t) const {
        const double f = field->force(qOp + s[0]) - fOp;
        d[0] = s[1];
        d[1] = (P * std::sin(w * t) - c * s[1] - f) / A;
    }
};

/// Refines a sampled extremum by the parabola through it and its two neighbours (periodic).
double refinedExtremum(const std::array<double, kSamplesPerPeriod>& x, int i) {
    const double a = x[(i + kSamplesPerPeriod - 1) % kSamplesPerPeriod], b = x[i],
                 c = x[(i + 1) % kSamplesPerPeriod];
    const double den = a - 2 * b + c;
    if (den == 0)
        return b;
    return b - 0.125 * (c - a) * (c - a) / den;
}

/// Everything one sweep or one refinement needs; copies are independent (one per thread).
class Integrator {
public:
    Integrator(const Model& model, const StaticResult& statics, const FrfOptions& options,
               const Progress& progress, Clock::time_point deadline)
        : m_bounds(detail::wellBounds(model, statics)),
          m_field(model, m_bounds, options.approximateForce),
          m_qOp(statics.operatingPoint->q), m_A(statics.operatingPoint->inertia),
          m_c(model.design().viscousDamping),
          m_force(model.design().excitation.kind == ExcitationKind::Force),
          m_Y(m_force ? 0.0
                      : options.amplitude > 0 ? options.amplitude
                                              : model.design().excitation.amplitude),
          m_F0(options.force > 0 ? options.force : model.design().excitation.force),
          m_options(options), m_progress(progress), m_deadline(deadline) {
        m_fOp = m_field.force(m_qOp); // f(0) = 0 exactly in the law the integrator reads
        // The length that scales tolerances: Y, or the static deflection F0/K of the force.
        m_L = m_force ? m_F0 / model.stiffnessScale() : m_Y;
        for (int j = 0; j < kSamplesPerPeriod; ++j) {
            const double ph = 2 * std::numbers::pi * j / kSamplesPerPeriod;
            m_cos[static_cast<std::size_t>(j)] = std::cos(ph);
            m_sin[static_cast<std::size_t>(j)] = std::sin(ph);
        }
    }

    double amplitude() const { return m_Y; }
    /// The drive P of A z'' + c z' + f(z) = P sin ωt.
    double drive(double w) const { return m_force ? m_F0 : m_A * w * w * m_Y; }
    /// The amplitude the transmissibility is relative to: Y or F0.
    double reference() const { return m_force ? m_F0 : m_Y; }

    /// The linear steady state at f (relative coordinate, at t = 0): a start with little
    /// transient for the first frequency of a sweep.
    State linearStart(double f, double K) const {
        const double w = 2 * std::numbers::pi * f;
        const std::complex<double> Z =
            drive(w) / std::complex<double>(K - m_A * w * w, m_c * w);
        if (!std::isfinite(Z.real()) || !std::isfinite(Z.imag()))
            return {0.0, 0.0};
        State s{Z.imag(), w * Z.real()};
        if (!m_bounds.inside(m_qOp + s[0]))
            s = {0.0, 0.0};
        s[1] += m_Y * w; // absolute velocity: x' = z' + y'(0)
        return s;
    }

    /// Integrates at frequency f from the absolute state `s` = (x, x') at t = 0 until the
    /// fundamental is steady; on return `s` holds the absolute state at the end of the last
    /// whole period.
    PointResult solve(double f, State& carried) const {
        PointResult r;
        const double w = 2 * std::numbers::pi * f;
        State s{carried[0], carried[1] - m_Y * w}; // relative: z' = x' − Yω cos 0
        const double P = 1.0 / f;
        const Forced sys{&m_field, m_qOp, m_fOp, m_A, m_c, drive(w), w};
        auto stepper = odeint::make_dense_output(m_options.odeAbsTol * m_L, m_options.odeRelTol,
                                                 odeint::runge_kutta_dopri5<State>());
        stepper.initialize(s, 0.0, P / 50);
        const detail::ShootingProblem shooting{&m_field, m_qOp, m_fOp, m_A, m_c, drive(w), w,
                                               m_options.odeAbsTol * m_L, m_options.odeRelTol};
        // Shots at periods 0, 8, 24, 56, …: a rejected one (a jump under way, a fold near)
        // costs a few periods, and the transient gets its chance to come closer to an orbit.
        // Undamped, no transient ever dies out: nothing to shortcut (the points stay "not
        // converged" as before).
        int nextShot = m_options.shootingStart && m_c > 0 ? 0 : std::numeric_limits<int>::max();
        State periodStart = s; // relative state at the start of period k
        std::array<double, kSamplesPerPeriod> x{}, zs{};
        State tmp{};
        double prevAmp = -1;
        int calm = 0;
        long steps = 0;
        const int maxPeriods = std::max(kMinPeriods + 1, m_options.maxPeriods);
        try {
            for (int k = 0; k < maxPeriods; ++k) {
                if (k == nextShot) {
                    nextShot = 2 * nextShot + 8;
                    if (const auto orbit = steadyStart(shooting, periodStart, steps)) {
                        stepper.initialize(*orbit, P * k, stepper.current_time_step());
                        prevAmp = -1;
                        calm = 0;
                    }
                }
                long periodSteps = 0;
                for (int j = 0; j <= kSamplesPerPeriod; ++j) {
                    const double tj = P * (k + static_cast<double>(j) / kSamplesPerPeriod);
                    while (stepper.current_time() < tj) {
                        stepper.do_step(sys);
                        const double q = m_qOp + stepper.current_state()[0];
                        if (!m_bounds.inside(q) || !std::isfinite(q)) {
                            r.outcome = Outcome::Escaped;
                            r.escapeQ = std::isfinite(q) ? q : m_bounds.hi;
                            return r;
                        }
                        if (m_progress.cancelled()) {
                            r.outcome = Outcome::Cancelled;
                            return r;
                        }
                        if ((++steps & 63) == 0 && Clock::now() > m_deadline) {
                            r.outcome = Outcome::Timeout;
                            return r;
                        }
                        if (++periodSteps > kMaxStepsPerPeriod) {
                            r.outcome = Outcome::Failed;
                            r.failure = "the step size collapsed";
                            return r;
                        }
                    }
                    stepper.calc_state(tj, tmp);
                    if (j == kSamplesPerPeriod) { // the period's end: where the next f starts
                        carried = {tmp[0], tmp[1] + m_Y * w};
                        periodStart = tmp;
                    } else {
                        const auto u = static_cast<std::size_t>(j);
                        zs[u] = tmp[0];
                        // Base: absolute displacement x = z + y. Force: the force to the
                        // ground F(q) − F(q_op) + c z'.
                        x[u] = m_force ? m_field.force(m_qOp + tmp[0]) - m_fOp + m_c * tmp[1]
                                       : tmp[0] + m_Y * m_sin[u];
                    }
                }
                // Fourier coefficients of x = z + y over this whole period.
                double a = 0, b = 0, az = 0, bz = 0;
                int imax = 0, imin = 0;
                for (int j = 0; j < kSamplesPerPeriod; ++j) {
                    const auto u = static_cast<std::size_t>(j);
                    a += x[u] * m_cos[u];
                    b += x[u] * m_sin[u];
                    az += zs[u] * m_cos[u];
                    bz += zs[u] * m_sin[u];
                    if (x[u] > x[static_cast<std::size_t>(imax)])
                        imax = j;
                    if (x[u] < x[static_cast<std::size_t>(imin)])
                        imin = j;
                }
                const double amp = 2.0 / kSamplesPerPeriod * std::hypot(a, b);
                const double ref = reference();
                r.transmissibility = amp / ref;
                r.responseAmplitude = 2.0 / kSamplesPerPeriod * std::hypot(az, bz);
                r.peakToPeak = (refinedExtremum(x, imax) - refinedExtremum(x, imin)) / (2 * ref);
                const double floor = 1e-12 * ref; // an (almost) zero response is steady too
                if (k > 0 && std::abs(amp - prevAmp) <= m_options.steadyTol * amp + floor)
                    ++calm;
                else
                    calm = 0;
                prevAmp = amp;
                r.periods = k + 1;
                r.steps = steps;
                if (k + 1 >= kMinPeriods && calm >= kCalmPeriodsNeeded) {
                    r.outcome = Outcome::Converged;
                    return r;
                }
            }
        } catch (const std::exception& e) { // odeint: step-size adjustment failed
            r.outcome = Outcome::Failed;
            r.failure = e.what();
            return r;
        }
        r.outcome = Outcome::NotConverged;
        return r;
    }

    const detail::WellBounds& bounds() const { return m_bounds; }

private:
    /// The periodic orbit through which the transient from `start` would settle, when that is
    /// clear: Newton on the period map converged, the orbit is stable, it is not close to a
    /// fold (where the basin of the orbit is thin and the carried state may lie outside it:
    /// the stepped sine must jump there as it would without the shortcut), and it is near the
    /// start compared with its size (far from it, another attractor may own the start).
    std::optional<State> steadyStart(const detail::ShootingProblem& p, const State& start,
                                     long& steps) const {
        const detail::ShootingResult o = detail::shootPeriodicOrbit(p, start);
        steps += o.steps;
        if (!o.converged)
            return std::nullopt;
        const double rho0 = std::hypot(start[0], start[1] / p.w);
        if (!(o.correction <= kShotReach * std::max(o.size, rho0)))
            return std::nullopt;
        for (const auto& mu : o.multipliers)
            if (!(std::abs(mu) < 1))
                return std::nullopt;
        // Real multipliers μ1 ≥ μ2 > 0 with μ1 μ2 = exp(−cT/A): μ1 → 1 at a fold. ρ = 1 where
        // the pair meets (a plain damped oscillation), ρ → 0 at the fold.
        const auto& m1 = o.multipliers[0];
        const double lnSqrtDet = -m_c * (2 * std::numbers::pi / p.w) / (2 * m_A);
        if (m1.imag() == 0 && m1.real() > 0 && lnSqrtDet < 0 &&
            std::log(std::max(m1.real(), std::abs(o.multipliers[1]))) / lnSqrtDet < 0.5)
            return std::nullopt;
        return State{o.state[0], o.state[1]};
    }

    detail::WellBounds m_bounds;
    detail::ForceField m_field; ///< after m_bounds: built from it
    double m_qOp, m_fOp = 0, m_A, m_c;
    bool m_force;
    double m_Y, m_F0, m_L = 1;
    FrfOptions m_options;
    Progress m_progress;
    Clock::time_point m_deadline;
    std::array<double, kSamplesPerPeriod> m_cos{}, m_sin{};
};

struct Sweep {
    FrfBranch branch; ///< in sweep order
    std::vector<State> states;
    Outcome stop = Outcome::Converged; ///< why it ended early, or Converged
    double stopHz = 0;
    double escapeQ = 0;
    std::string failure;
};

/// Thread-safe progress over both sweeps.
class SharedProgress {
public:
    SharedProgress(const Progress& p, std::size_t total) : m_p(p), m_total(total) {}
    void step() {
        std::lock_guard lock(m_mutex);
        ++m_done;
        if (m_total > 0)
            m_p(std::min(1.0, static_cast<double>(m_done) / static_cast<double>(m_total)));
    }

private:
    const Progress& m_p;
    std::size_t m_total, m_done = 0;
    std::mutex m_mutex;
};

Sweep runSweep(const Integrator& integ, const std::vector<double>& f, double K,
               SharedProgress& progress) {
    Sweep sw;
    if (f.empty())
        return sw;
    State s = integ.linearStart(f.front(), K);
    for (double fi : f) {
        const PointResult p = integ.solve(fi, s);
        if (p.outcome != Outcome::Converged && p.outcome != Outcome::NotConverged) {
            sw.stop = p.outcome;
            sw.stopHz = fi;
            sw.escapeQ = p.escapeQ;
            sw.failure = p.failure;
            return sw;
        }
        sw.branch.frequencyHz.push_back(fi);
        sw.branch.transmissibility.push_back(p.transmissibility);
        sw.branch.responseAmplitude.push_back(p.responseAmplitude);
        sw.branch.peakToPeak.push_back(p.peakToPeak);
        sw.branch.converged.push_back(p.outcome == Outcome::Converged);
        sw.states.push_back(s);
        progress.step();
    }
    return sw;
}

using detail::ascending;
using detail::hz;
using detail::insertPoint;
using detail::Jump;
using detail::summarize;

/// Bisection on frequency between sweep points i and i+1, continuing from the state before
/// the jump. Returns nothing when the gap closes as the bracket shrinks (a steep but continuous
/// curve, not a jump) or when the computation stopped.
std::optional<Jump> refineJump(const Integrator& integ, const Sweep& sw, std::size_t i) {
    double from = sw.branch.frequencyHz[i], to = sw.branch.frequencyHz[i + 1];
    double tFrom = sw.branch.transmissibility[i], tTo = sw.branch.transmissibility[i + 1];
    const double gap0 = std::abs(std::log(tTo / tFrom));
    State s = sw.states[i];
    double zFrom = sw.branch.responseAmplitude[i], pFrom = sw.branch.peakToPeak[i];
    bool cFrom = sw.branch.converged[i];
    while (std::abs(to / from - 1) > 1e-3) {
        const double mid = std::sqrt(from * to);
        State trial = s;
        const PointResult p = integ.solve(mid, trial);
        if (p.outcome == Outcome::Cancelled || p.outcome == Outcome::Timeout)
            return std::nullopt;
        const bool escaped = p.outcome == Outcome::Escaped || p.outcome == Outcome::Failed;
        const double tm = p.transmissibility;
        if (!escaped && std::abs(std::log(tm / tFrom)) < std::abs(std::log(tm / tTo))) {
            from = mid; // still on the branch the sweep came along
            tFrom = tm;
            zFrom = p.responseAmplitude;
            pFrom = p.peakToPeak;
            cFrom = p.outcome == Outcome::Converged;
            s = trial;
        } else {
            to = mid;
            if (!escaped)
                tTo = tm;
        }
    }
    const double gap = std::abs(std::log(tTo / tFrom));
    if (!(gap > 0.3 * gap0 && gap > 0.03))
        return std::nullopt;
    Jump j;
    j.hz = std::sqrt(from * to);
    j.down = tTo < tFrom;
    j.lastOnBranchT = tFrom;
    j.lastOnBranchHz = from;
    j.lastOnBranchZ = zFrom;
    j.lastOnBranchP2P = pFrom;
    j.converged = cFrom;
    return j;
}

/// Grid intervals that look like jumps: the neighbouring-point change in log T well above the
/// neighbours' changes. When the other sweep is known, only where the two disagree (hysteresis)
/// or the drop is steep.
std::vector<std::size_t> jumpCandidates(const FrfBranch& b, const FrfBranch* other) {
    const auto& T = b.transmissibility;
    const std::size_t n = T.size();
    std::vector<std::pair<double, std::size_t>> c;
    if (n < 2)
        return {};
    std::vector<double> d(n - 1);
    for (std::size_t i = 0; i + 1 < n; ++i)
        d[i] = std::abs(std::log(T[i + 1] / T[i]));
    auto differs = [&](double f, double t) {
        if (!other)
            return true;
        const auto& of = other->frequencyHz;
        for (std::size_t k = 0; k < of.size(); ++k)
            if (of[k] == f)
                return std::abs(std::log(other->transmissibility[k] / t)) > 1e-3;
        return true; // the other sweep stopped before f: no evidence against
    };
    for (std::size_t i = 0; i + 1 < n; ++i) {
        const double left = i > 0 ? d[i - 1] : 0.0, right = i + 2 < n ? d[i + 1] : 0.0;
        // A drop by more than a factor 1.6 is bisected even where both sweeps agree: a
        // hysteresis narrower than the grid step leaves them on the same branch at every grid
        // point (series-negative-stiffness, 2 % wide). A steep continuous curve is told apart
        // by the bisection itself (its gap closes).
        const bool steep = d[i] > 0.5 && d[i] > 4 * std::min(left, right);
        if (d[i] > 0.05 && d[i] > 2 * std::min(left, right) &&
            (steep || differs(b.frequencyHz[i], T[i]) || differs(b.frequencyHz[i + 1], T[i + 1])))
            c.emplace_back(d[i], i);
    }
    std::sort(c.begin(), c.end(), [](auto& x, auto& y) { return x.first > y.first; });
    std::vector<std::size_t> out;
    for (std::size_t k = 0; k < c.size() && k < 3; ++k)
        out.push_back(c[k].second);
    return out;
}

std::vector<Jump> refineAll(const Integrator& integ, const Sweep& sw, const FrfBranch* other) {
    std::vector<Jump> out;
    for (std::size_t i : jumpCandidates(sw.branch, other))
        if (auto j = refineJump(integ, sw, i))
            out.push_back(*j);
    return out;
}

} // namespace

FrfResult timeFrf(const Model& model, const StaticResult& statics, const FrfOptions& options,
                  const Progress& progress) {
    FrfResult r;
    r.method = FrfMethod::Time;
    r.hasUp = options.direction != SweepDirection::Down;
    r.hasDown = options.direction != SweepDirection::Up;
    if (!statics.operatingPoint) {
        r.status = Status::Unstable;
        r.reason = statics.operatingPointReason.empty() ? "no stable operating point"
                                                        : statics.operatingPointReason;
        return r;
    }
    std::vector<double> f =
        options.frequenciesHz.empty() ? frequencyGrid(model.design()) : options.frequenciesHz;
    f.erase(std::remove_if(f.begin(), f.end(), [](double x) { return !(x > 0) || !std::isfinite(x); }),
            f.end());
    std::sort(f.begin(), f.end());
    f.erase(std::unique(f.begin(), f.end()), f.end());
    std::vector<double> fDown(f.rbegin(), f.rend());

    const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                             std::chrono::duration<double>(options.maxWallSeconds));
    const Integrator integ(model, statics, options, progress, deadline);
    const double K = statics.operatingPoint->stiffness;
    SharedProgress shared(progress, (r.hasUp ? f.size() : 0) + (r.hasDown ? f.size() : 0));

    Sweep up, down;
    if (r.hasUp && r.hasDown && options.parallel) {
        auto fut = std::async(std::launch::async, [&] { return runSweep(integ, fDown, K, shared); });
        up = runSweep(integ, f, K, shared);
        down = fut.get();
    } else {
        if (r.hasUp)
            up = runSweep(integ, f, K, shared);
        if (r.hasDown)
            down = runSweep(integ, fDown, K, shared);
    }

    auto stopped = [](const Sweep& s, Outcome o) { return s.stop == o; };
    if (stopped(up, Outcome::Cancelled) || stopped(down, Outcome::Cancelled)) {
        r.status = Status::Cancelled;
        r.reason = "cancelled";
    } else if (stopped(up, Outcome::Timeout) || stopped(down, Outcome::Timeout)) {
        r.status = Status::Timeout;
        r.reason = "stopped after " + std::to_string(options.maxWallSeconds) + " s";
    } else if (stopped(up, Outcome::Escaped) || stopped(down, Outcome::Escaped)) {
        const Sweep& s = stopped(up, Outcome::Escaped) ? up : down;
        r.status = Status::Escaped;
        r.reason = integ.bounds().what(s.escapeQ) + " at " + hz(s.stopHz);
    } else if (stopped(up, Outcome::Failed) || stopped(down, Outcome::Failed)) {
        const Sweep& s = stopped(up, Outcome::Failed) ? up : down;
        r.status = Status::Failed;
        r.reason = "integration failed at " + hz(s.stopHz) + ": " + s.failure;
    }

    std::vector<Jump> jumps;
    std::size_t upJumps = 0; // jumps[0, upJumps) are the up sweep's
    if (r.status != Status::Cancelled && r.status != Status::Timeout) {
        const FrfBranch* upOther = r.hasDown ? &down.branch : nullptr;
        const FrfBranch* downOther = r.hasUp ? &up.branch : nullptr;
        std::vector<Jump> ju, jd;
        if (r.hasUp && r.hasDown && options.parallel) {
            auto fut = std::async(std::launch::async, [&] { return refineAll(integ, down, downOther); });
            ju = refineAll(integ, up, upOther);
            jd = fut.get();
        } else {
            ju = refineAll(integ, up, upOther);
            jd = refineAll(integ, down, downOther);
        }
        jumps = ju;
        upJumps = ju.size();
        jumps.insert(jumps.end(), jd.begin(), jd.end());
        if (progress.cancelled()) {
            r.status = Status::Cancelled;
            r.reason = "cancelled";
            jumps.clear();
        }
    }

    r.up = ascending(std::move(up.branch));
    r.down = ascending(std::move(down.branch));
    if (r.status == Status::Cancelled)
        return r;
    // The last point on the branch before each jump goes into the arrays: it is the summary's
    // peak when the peak sits on the fold, and the plot and the CLI arrays must show it too.
    for (std::size_t k = 0; k < jumps.size(); ++k)
        insertPoint(k < upJumps ? r.up : r.down, jumps[k]);

    // One jump of each kind: the largest one (by the gap it leaves) if several were found.
    for (const Jump& j : jumps) {
        auto& slot = j.down ? r.summary.jumpDownHz : r.summary.jumpUpHz;
        if (!slot)
            slot = j.hz;
    }
    summarize(r, jumps);
    std::size_t notConverged = 0;
    for (const FrfBranch* b : {&r.up, &r.down})
        notConverged += static_cast<std::size_t>(std::count(b->converged.begin(), b->converged.end(), false));
    if (notConverged > 0 && r.status == Status::Ok)
        r.reason = std::to_string(notConverged) + " point(s) did not reach a steady state within " +
                   std::to_string(options.maxPeriods) + " periods";
    return r;
}

} // namespace isolab
