// The summary of a harmonic-balance branch (SPEC §1.4): jumps from the folds, the peak over the
// stable points, the isolation onset on the path an upward sweep follows, the status.
#include "analysis/HarmonicBalance.hpp"
#include "analysis/HbWalk.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

namespace isolab {

FrfResult harmonicBalanceFrf(const Model& model, const StaticResult& statics,
                             const FrfOptions& options, const Progress& progress) {
    const HbBranch b = traceHarmonicBalance(model, statics, options, progress);
    FrfResult r;
    r.method = FrfMethod::HarmonicBalance;
    r.hasUp = true;
    r.hasDown = false;
    r.harmonics = b.harmonics;
    r.status = b.status;
    r.reason = b.reason;
    r.folds = b.folds;
    r.periodDoublingHz = b.periodDoublingHz;
    const auto& P = b.points;
    for (const HbPoint& p : P) {
        r.up.frequencyHz.push_back(p.frequencyHz);
        r.up.transmissibility.push_back(p.transmissibility);
        r.up.responseAmplitude.push_back(p.responseAmplitude);
        r.up.converged.push_back(true);
        r.up.stable.push_back(p.stable);
    }
    if (P.empty() || r.status == Status::Cancelled || r.status == Status::Timeout)
        return r;
    r.truncation = b.truncation;
    FrfSummary& s = r.summary;

    // Jumps: the jump-down fold of largest amplitude, and the jump-up fold next to it.
    std::optional<std::size_t> down, up;
    for (std::size_t i = 0; i < b.folds.size(); ++i)
        if (b.folds[i].jumpDown &&
            (!down || b.folds[i].responseAmplitude > b.folds[*down].responseAmplitude))
            down = i;
    for (std::size_t i = 0; i < b.folds.size(); ++i) {
        if (b.folds[i].jumpDown)
            continue;
        const bool adjacent = down && (i + 1 == *down || i == *down + 1);
        if (!up || adjacent)
            up = i;
        if (adjacent)
            break;
    }
    if (down)
        s.jumpDownHz = b.folds[*down].frequencyHz;
    if (up)
        s.jumpUpHz = b.folds[*up].frequencyHz;

    // Peak over the stable points, the jump-down folds included (their limit).
    std::optional<std::size_t> best;
    for (std::size_t i = 0; i < P.size(); ++i)
        if (P[i].stable && (!best || P[i].transmissibility > P[*best].transmissibility))
            best = i;
    double pf = 0, pt = -1;
    if (best) {
        pf = P[*best].frequencyHz;
        pt = P[*best].transmissibility;
        const std::size_t i = *best;
        if (i > 0 && i + 1 < P.size() && P[i - 1].stable && P[i + 1].stable) {
            // Parabola through the three points in arc length: the peak between them.
            const double s0 = P[i - 1].arcLength, s1 = P[i].arcLength, s2 = P[i + 1].arcLength;
            const double y0 = P[i - 1].transmissibility, y1 = pt, y2 = P[i + 1].transmissibility;
            const double d01 = (y1 - y0) / (s1 - s0), d12 = (y2 - y1) / (s2 - s1);
            const double a = (d12 - d01) / (s2 - s0);
            if (a < 0) {
                const double sv = 0.5 * (s0 + s1) - d01 / (2 * a);
                if (sv > s0 && sv < s2) {
                    pt = std::max(y1, y1 + d01 * (sv - s1) + a * (sv - s0) * (sv - s1));
                    const double f0 = P[i - 1].frequencyHz, f2 = P[i + 1].frequencyHz;
                    const double g01 = (pf - f0) / (s1 - s0), g12 = (f2 - pf) / (s2 - s1);
                    const double ga = (g12 - g01) / (s2 - s0);
                    pf = pf + g01 * (sv - s1) + ga * (sv - s0) * (sv - s1);
                }
            }
        }
    }
    for (const FrfFold& f : b.folds)
        if (f.jumpDown && f.transmissibility > pt) {
            pt = f.transmissibility;
            pf = f.frequencyHz;
        }
    if (pt >= 0) {
        s.peakFrequencyHz = pf;
        s.peakTransmissibility = pt;
    }
    // A resonant branch still climbing at f_max never turned back inside the range.
    if (best && *best + 1 == P.size() && P.size() > 1 && !down &&
        P[P.size() - 2].transmissibility < P.back().transmissibility && r.status == Status::Ok &&
        P.back().transmissibility > 1) {
        r.status = Status::Unbounded;
        r.reason = "the resonant branch does not turn back below f_max = " +
                   detail::hzText(P.back().frequencyHz);
    }

    // Isolation onset on the path an upward sweep follows: after a fold at the highest
    // frequency of its side, the response continues on the stable branch beyond that frequency.
    struct PathPoint {
        double f, T;
        bool afterJump;
    };
    std::vector<PathPoint> path;
    double skipTo = -1;
    bool jumped = false;
    for (std::size_t i = 0; i < P.size(); ++i) {
        for (const FrfFold& f : b.folds)
            if (f.before + 1 == i && f.frequencyHz > skipTo && P[f.before].frequencyHz <= f.frequencyHz) {
                skipTo = f.frequencyHz;
                jumped = true;
            }
        if (!P[i].stable || P[i].frequencyHz <= skipTo)
            continue;
        path.push_back({P[i].frequencyHz, P[i].transmissibility, jumped});
        jumped = false;
    }
    if (pt >= 0)
        for (std::size_t j = 1; j < path.size(); ++j) {
            if (path[j].f <= pf || !(path[j].T < 1 && path[j - 1].T >= 1))
                continue;
            double onset;
            if (path[j].afterJump) {
                onset = skipTo; // the jump: the largest fold frequency passed so far
                for (const FrfFold& f : b.folds)
                    if (f.frequencyHz > path[j - 1].f && f.frequencyHz < path[j].f)
                        onset = f.frequencyHz;
            } else {
                // log T against log f through a third point of the same continuous stretch
                // (quadratic: the error of a chord across a branch step was ~1e-3), the root
                // between the two points by bisection.
                std::size_t k = j + 1;
                if (k >= path.size() || path[k].afterJump || !(path[k].f > path[j].f))
                    k = j >= 2 && !path[j - 1].afterJump && path[j - 2].f < path[j - 1].f ? j - 2 : j;
                const double x0 = std::log(path[j - 1].f), x1 = std::log(path[j].f), x2 = std::log(path[k].f);
                const double y0 = std::log(path[j - 1].T), y1 = std::log(path[j].T), y2 = std::log(path[k].T);
                auto logT = [&](double x) {
                    if (k == j) // no third point: the chord
                        return y0 + (y1 - y0) * (x - x0) / (x1 - x0);
                    return y0 * (x - x1) * (x - x2) / ((x0 - x1) * (x0 - x2)) +
                           y1 * (x - x0) * (x - x2) / ((x1 - x0) * (x1 - x2)) +
                           y2 * (x - x0) * (x - x1) / ((x2 - x0) * (x2 - x1));
                };
                double lo = x0, hi = x1;
                for (int it = 0; it < 60; ++it) {
                    const double mid = 0.5 * (lo + hi);
                    (logT(mid) >= 0 ? lo : hi) = mid;
                }
                onset = std::exp(0.5 * (lo + hi));
            }
            s.isolationOnsetHz = std::max(onset, pf);
            break;
        }
    if (r.status == Status::Ok && b.truncation > 1e-3)
        r.reason = "truncation " + std::to_string(b.truncation) +
                   " above 1e-3: more harmonics (--harmonics) would change the result";
    if (r.status == Status::Ok && !r.periodDoublingHz.empty() && r.reason.empty())
        r.reason = "period doubling at " + detail::hzText(r.periodDoublingHz.front());
    return r;
}


} // namespace isolab
