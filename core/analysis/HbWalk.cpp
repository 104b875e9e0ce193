// One walk of the harmonic-balance continuation (HbWalk.hpp).
//
// The branch is followed in the scaled space (x, μ) of HbSystem: tangent predictor plus the
// last step's curvature, Newton corrector on the hyperplane normal to the tangent, step grown
// after easy corrections and halved after failures or sharp turns. One unit of μ is one step
// of the design's log frequency grid and one unit of x is the excitation's length scale, so
// the maximum step keeps the points about as dense as the grid. A fold is a sign change of the
// tangent's μ component, refined by regula falsi on the arc length between the two points
// around it. Stability: the Floquet multipliers of every point by Hill's determinants
// (HbSystem::hill), the periodic one free from the tangent's LU.
#include "analysis/HbWalk.hpp"

#include <cstdio>

namespace isolab::detail {
namespace {

using Vec = Eigen::VectorXd;
using Clock = std::chrono::steady_clock;

constexpr double kTwoPi = 2 * std::numbers::pi;
constexpr double kDsMin = 1e-7, kDsStart = 0.25;
constexpr double kMaxTurn = 0.25; // rad between consecutive tangents

} // namespace

std::string hzText(double f) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.5g Hz", f);
    return buf;
}

FoldSeed refineFold(const HbSystem& sys, HbTracer& tr, const Vec& y0, const Vec& t0, double s1,
                    const Vec& y1, const Vec& t1) {
    const int N = sys.unknowns();
    double a = 0, b = s1, ga = t0[N], gb = t1[N];
    Vec ya = y0, yb = y1, ta = t0, tb = t1;
    int side = 0;
    for (int it = 0; it < 80 && b - a > 1e-12 * s1; ++it) {
        const double s = (a * gb - b * ga) / (gb - ga);
        Vec ys = ya + (yb - ya) * ((s - a) / (b - a));
        Vec ts;
        int its = 0;
        if (!tr.correct(ys, t0, y0, s, its, &ts))
            break;
        const double gs = ts[N];
        if ((gs > 0) == (gb > 0)) {
            b = s;
            gb = gs;
            yb = ys;
            tb = ts;
            if (side == -1)
                ga /= 2;
            side = -1;
        } else {
            a = s;
            ga = gs;
            ya = ys;
            ta = ts;
            if (side == 1)
                gb /= 2;
            side = 1;
        }
        if (std::abs(gs) < 1e-13)
            break;
    }
    FoldSeed f;
    const bool useA = std::abs(ta[N]) < std::abs(tb[N]);
    f.y = useA ? ya : yb;
    f.t = useA ? ta : tb;
    return f;
}

Walk walkBranch(const HbSystem& sys, HbTracer& tr, const WalkSetup& setup,
                const Progress& progress) {
    Walk out;
    const int N = sys.unknowns();
    const double L = sys.length();
    const double muMin = setup.muMin, muMax = setup.muMax;

    auto push = [&](const Vec& y, const Vec& t) {
        HbPoint p;
        p.frequencyHz = sys.omega(y[N]) / kTwoPi;
        p.coefficients.resize(static_cast<std::size_t>(N));
        for (int i = 0; i < N; ++i)
            p.coefficients[static_cast<std::size_t>(i)] = L * y[i];
        sys.outputs(y, p.transmissibility, p.responseAmplitude);
        p.multipliers = sys.hill(y, tr.jacobianDet(y));
        p.stable = std::abs(p.multipliers[0]) <= 1 + kStableTol &&
                   std::abs(p.multipliers[1]) <= 1 + kStableTol;
        out.points.push_back(std::move(p));
        out.truncation.push_back(sys.truncation(y));
        out.y.push_back(y);
        out.t.push_back(t);
        if (setup.kept)
            setup.kept(y[N]);
    };
    auto escapedAt = [&](double q, double f) {
        out.status = Status::Escaped;
        out.reason = "the orbit " + std::string(sys.bounds().what(q) == "escaped the well"
                                                    ? "escaped the well"
                                                    : "left the design range") +
                     " at " + hzText(f);
    };

    const double fStart = sys.omega(setup.muStart) / kTwoPi;
    Vec y(N + 1);
    y.head(N) = sys.linearSolution(sys.omega(setup.muStart));
    if (!tr.correctAt(y, setup.muStart)) {
        out.status = Status::NotConverged;
        out.reason = "no harmonic-balance solution at " + std::string(setup.startName) + " = " +
                     hzText(fStart);
        return out;
    }
    double where = 0;
    if (!sys.inside(y, where)) {
        escapedAt(where, fStart);
        return out;
    }
    Vec t, e = Vec::Zero(N + 1);
    e[N] = setup.direction;
    if (!tr.tangent(y, e, t)) {
        out.status = Status::NotConverged;
        out.reason = "singular harmonic-balance equations at " + std::string(setup.startName);
        return out;
    }
    push(y, t);
    double ds = std::min(kDsStart, setup.dsMax);
    Vec curvature; // d²y/ds² estimated from the last step, empty before one

    Vec yn(N + 1), tn(N + 1); // the step's point and tangent, reused (no allocation a step)
    bool finished = false;
    while (!finished) {
        if (progress.cancelled()) {
            out.status = Status::Cancelled;
            out.reason = "cancelled";
            return out;
        }
        if (Clock::now() > setup.deadline) {
            out.status = Status::Timeout;
            out.reason = "timeout";
            return out;
        }
        if (out.points.size() >= kMaxPoints) {
            out.status = Status::NotConverged;
            out.reason = "the continuation took more than " + std::to_string(kMaxPoints) +
                         " steps (last at " + hzText(out.points.back().frequencyHz) + ")";
            break;
        }
        // Second-order predictor: the branch's curvature from the last two tangents (the
        // corrector then starts ~ds³ away instead of ~ds², usually one Newton step less).
        yn = y + ds * t;
        if (curvature.size() == y.size())
            yn += (0.5 * ds * ds) * curvature;
        int its = 0;
        bool ok = tr.correct(yn, t, y, ds, its, &tn) && t.dot(tn) > std::cos(kMaxTurn);
        if (ok && !sys.inside(yn, where)) {
            if (ds > 1e-3) {
                ds /= 2;
                continue;
            }
            escapedAt(where, sys.omega(yn[N]) / kTwoPi);
            break;
        }
        if (!ok) {
            ds /= 2;
            if (ds < kDsMin) {
                out.status = Status::NotConverged;
                out.reason = "the continuation stalled at " +
                             hzText(out.points.back().frequencyHz);
                break;
            }
            continue;
        }
        const WalkStep next = setup.hook ? setup.hook(y, t, yn, tn) : WalkStep::Continue;
        if (next == WalkStep::DropAndStop) {
            out.stoppedByHook = true;
            break;
        }
        if (next == WalkStep::KeepAndStop) {
            out.stoppedByHook = true;
            finished = true;
        } else {
            // Leaving the range: the last point exactly at f_max (or back at f_min).
            const bool past = yn[N] >= muMax, back = yn[N] < muMin;
            if (past || back) {
                const double target = past ? muMax : muMin;
                Vec ye = y + (yn - y) * ((target - y[N]) / (yn[N] - y[N]));
                if (tr.correctAt(ye, target) && sys.inside(ye, where)) {
                    yn = ye;
                    tr.tangent(yn, t, tn);
                }
                if (back && setup.direction > 0)
                    out.reason = "the branch turns back and leaves the range at f_min";
                finished = true;
            }
        }
        if ((t[N] > 0) != (tn[N] > 0)) {
            FoldSeed f = refineFold(sys, tr, y, t, t.dot(yn - y), yn, tn);
            f.before = out.points.size() - 1;
            out.folds.push_back(std::move(f));
        }
        const double step = t.dot(yn - y);
        if (step > 0 && !finished)
            curvature = (tn - t) / step;
        else
            curvature.resize(0);
        y.swap(yn);
        t.swap(tn);
        push(y, t);
        if (its <= 3)
            ds = std::min(ds * 1.5, setup.dsMax);
        else if (its >= 6)
            ds *= 0.7;
    }
    return out;
}

} // namespace isolab::detail
