// Parameter studies (SPEC §1.2): sweep, solve for a target fn, load sensitivity.
#include "analysis/Studies.hpp"

#include "analysis/Dynamics.hpp"
#include "model/ParamPath.hpp"
#include "numerics/Grid.hpp"

#include <boost/math/tools/roots.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

namespace isolab {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The studies' cancellation point: marks the result cancelled when the user asked for it.
template <class Result> bool cancelled(const Progress& progress, Result& r) {
    if (!progress.cancelled())
        return false;
    r.status = Status::Cancelled;
    r.reason = "cancelled";
    return true;
}

std::string fmt(double v) {
    std::ostringstream s;
    s.precision(6);
    s << v;
    return s.str();
}

/// The equilibrium nearest the design's operating point (for K when none is stable).
const Equilibrium* nearestEquilibrium(const StaticResult& s, double q0) {
    const Equilibrium* best = nullptr;
    for (const auto& e : s.equilibria)
        if (!best || std::abs(e.q - q0) < std::abs(best->q - q0))
            best = &e;
    return best;
}

/// signedFnHz at `path` = value; NaN where the design cannot be built.
double signedFn(const Design& design, const std::string& path, double value) {
    Design d = design;
    try {
        setParameter(d, path, value);
        const Model m = Model::build(d);
        return signedFnHz(m, analyzeStatics(m));
    } catch (const DesignError&) {
        return kNaN;
    }
}

struct ModeResult {
    std::optional<double> fn, q;
};

ModeResult operatingAt(const Design& d) {
    try {
        const Model m = Model::buildResolved(d);
        const StaticResult s = analyzeStatics(m);
        if (!s.operatingPoint)
            return {};
        return {s.operatingPoint->fnHz, s.operatingPoint->q};
    } catch (const DesignError&) {
        return {};
    }
}

} // namespace

double signedFnHz(const Model& m, const StaticResult& s) {
    if (s.operatingPoint)
        return s.operatingPoint->fnHz;
    const Equilibrium* e = nearestEquilibrium(s, m.design().operatingPoint);
    if (!e)
        return kNaN;
    const double w = std::sqrt(std::abs(e->stiffness) / m.inertia(e->q)) / (2 * std::numbers::pi);
    // Inside the neutral zone (|K| below 1e-9 of the scale, no higher derivative deciding)
    // follow the sign of K itself, so the signed fn stays continuous through it.
    if (e->neutral && e->stiffness > 0 && !m.internalInstability(e->q))
        return w;
    return -w;
}

SweepResult sweepParameter(const Design& design, const std::string& path, double from, double to,
                           int steps, bool withFrf, const Progress& progress) {
    if (steps < 1)
        throw DesignError(path, "a sweep needs at least 1 step, got " + std::to_string(steps));
    (void)getParameter(design, path); // throws DesignError for a path that names nothing
    SweepResult r;
    r.param = path;
    const std::vector<double> values = linspace(from, to, steps);
    r.points.reserve(values.size());
    for (std::size_t i = 0; i < values.size(); ++i) {
        if (cancelled(progress, r))
            return r;
        SweepPoint p;
        p.value = values[i];
        Design d = design;
        try {
            setParameter(d, path, p.value);
            const Model m = Model::build(d);
            const StaticResult s = analyzeStatics(m);
            if (s.operatingPoint) {
                p.ok = true;
                p.stable = true;
                p.fnHz = s.operatingPoint->fnHz;
                p.stiffness = s.operatingPoint->stiffness;
                if (withFrf) {
                    const FrfResult f = linearFrf(m, s, FrfOptions{});
                    if (f.status == Status::Ok) {
                        p.peakTransmissibility = f.summary.peakTransmissibility;
                        p.peakFrequencyHz = f.summary.peakFrequencyHz;
                    }
                }
            } else {
                p.reason = s.operatingPointReason;
                if (const Equilibrium* e = nearestEquilibrium(s, m.design().operatingPoint))
                    p.stiffness = e->stiffness;
            }
        } catch (const DesignError& e) {
            p.reason = e.what();
        }
        r.points.push_back(std::move(p));
        progress(double(i + 1) / steps);
    }
    return r;
}

SolveResult solveForFn(const Design& design, const std::string& path, double targetFnHz,
                       std::optional<std::pair<double, double>> bracket) {
    SolveResult r;
    if (!std::isfinite(targetFnHz) || targetFnHz < 0) {
        r.reason = "the target frequency must be a finite number >= 0, got " + fmt(targetFnHz);
        return r;
    }
    const double v0 = getParameter(design, path); // throws DesignError for a bad path
    double a, b;
    if (bracket) {
        a = std::min(bracket->first, bracket->second);
        b = std::max(bracket->first, bracket->second);
    } else if (v0 != 0) {
        a = std::min(v0 / 10, v0 * 10);
        b = std::max(v0 / 10, v0 * 10);
    } else {
        a = v0 - 1;
        b = v0 + 1;
    }
    if (!(a < b) || !std::isfinite(a) || !std::isfinite(b)) {
        r.reason = "the bracket [" + fmt(a) + ", " + fmt(b) + "] is empty";
        return r;
    }
    auto h = [&](double v) { return signedFn(design, path, v) - targetFnHz; };

    // Scan the bracket (geometrically when it spans a decade or more of positive values), and
    // take the sign change nearest the current value.
    const int n = 48;
    const bool geometric = a > 0 && b / a >= 10;
    const std::vector<double> vs = geometric ? logspace(a, b, n + 1) : linspace(a, b, n + 1);
    std::vector<double> hs(vs.size());
    for (std::size_t i = 0; i < vs.size(); ++i)
        hs[i] = h(vs[i]);
    int best = -1;
    for (int i = 0; i < n; ++i) {
        if (!std::isfinite(hs[i]) || !std::isfinite(hs[i + 1]))
            continue;
        if (hs[i] == 0 || (hs[i] < 0) != (hs[i + 1] < 0)) {
            const double mid = 0.5 * (vs[i] + vs[i + 1]);
            if (best < 0 || std::abs(mid - v0) < std::abs(0.5 * (vs[best] + vs[best + 1]) - v0))
                best = i;
        }
    }
    if (best < 0) {
        double lo = std::numeric_limits<double>::infinity(), hi = -lo;
        for (double x : hs)
            if (std::isfinite(x)) {
                lo = std::min(lo, x + targetFnHz);
                hi = std::max(hi, x + targetFnHz);
            }
        std::ostringstream why;
        why << "no value in [" << fmt(a) << ", " << fmt(b) << "] gives fn = " << fmt(targetFnHz)
            << " Hz";
        if (std::isfinite(lo))
            why << " (fn spans " << fmt(lo) << " … " << fmt(hi)
                << " Hz; negative values: unstable, −√(|K|/A)/2π)";
        else
            why << " (no value in it gives a design with an equilibrium)";
        r.reason = why.str();
        return r;
    }
    double root;
    if (hs[best] == 0) {
        root = vs[best];
    } else {
        boost::uintmax_t iters = 100;
        try {
            const auto rr = boost::math::tools::toms748_solve(
                h, vs[best], vs[best + 1], hs[best], hs[best + 1],
                boost::math::tools::eps_tolerance<double>(45), iters);
            root = 0.5 * (rr.first + rr.second);
        } catch (const std::exception& e) {
            r.reason = std::string("root search failed: ") + e.what();
            return r;
        }
    }
    const double fn = signedFn(design, path, root);
    // A jump of the operating point between branches also changes sign: check we landed on
    // a true solution. The tolerance is loose on purpose: across the stability limit the
    // signed fn behaves like ±√|v − v*|, so a root exact in v leaves a residual of order
    // √eps of the frequency scale.
    double fnScale = targetFnHz;
    for (double x : hs)
        if (std::isfinite(x))
            fnScale = std::max(fnScale, std::abs(x + targetFnHz));
    if (!(std::abs(fn - targetFnHz) <= 1e-5 * fnScale)) {
        r.reason = "fn jumps across " + fmt(targetFnHz) + " Hz near " + path + " = " + fmt(root) +
                   " (the operating point changes branch or leaves the range there)";
        r.value = root;
        return r;
    }
    r.ok = true;
    r.value = root;
    r.fnHz = std::max(fn, 0.0);
    return r;
}

LoadSensitivity loadSensitivity(const Design& design, double m1, double m2, int steps,
                                const Progress& progress) {
    LoadSensitivity r;
    if (steps < 1)
        throw DesignError("",
                          "load sensitivity needs at least 1 step, got " + std::to_string(steps));
    if (!(m1 > 0) || !(m2 > 0) || !std::isfinite(m1) || !std::isfinite(m2))
        throw DesignError("payload.mass",
                          "the masses must be positive, got " + fmt(m1) + " … " + fmt(m2));
    // "balance" is solved at the design mass, then frozen for every other mass.
    const Design base = Model::build(design).design();
    const double step = base.recenter.step > 0 ? base.recenter.step : 0.005;
    r.ratchetStep = step;

    // The original system's static equilibrium at a given mass (the reference the added
    // system's center follows).
    auto originalEquilibrium = [&](double mass) -> std::optional<double> {
        Design o = base;
        o.added.clear();
        o.payload.mass = mass;
        return operatingAt(o).q;
    };
    const std::optional<double> qRef = originalEquilibrium(base.payload.mass);

    const std::vector<double> masses = linspace(m1, m2, steps);
    r.points.reserve(masses.size());
    for (std::size_t i = 0; i < masses.size(); ++i) {
        if (cancelled(progress, r))
            return r;
        LoadPoint p;
        p.mass = masses[i];
        Design d = base;
        d.payload.mass = p.mass;
        const ModeResult none = operatingAt(d);
        p.fnNone = none.fn;
        p.qNone = none.q;
        const std::optional<double> qo = qRef ? originalEquilibrium(p.mass) : std::nullopt;
        if (qo) {
            const double shift = *qo - *qRef;
            auto recentred = [&](double s) {
                Design dc = d;
                for (auto& e : dc.added)
                    e.center += s;
                dc.operatingPoint += s; // look for the operating point where it moved to
                return operatingAt(dc);
            };
            const ModeResult cont = recentred(shift);
            p.fnContinuous = cont.fn;
            p.qContinuous = cont.q;
            const ModeResult rat = recentred(step * std::round(shift / step));
            p.fnRatchet = rat.fn;
            p.qRatchet = rat.q;
        }
        r.points.push_back(p);
        progress(double(i + 1) / steps);
    }
    return r;
}

} // namespace isolab
