// The stepped sine's summary (SPEC §1.2 `frf` summary keys): peak, isolation onset, and the
// last on-branch points of the jumps in the arrays.
#include "analysis/SteppedSineInternal.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace isolab::detail {

void insertPoint(FrfBranch& b, const Jump& j) {
    if (!j.converged)
        return;
    auto& f = b.frequencyHz;
    const auto at = std::lower_bound(f.begin(), f.end(), j.lastOnBranchHz);
    if (at != f.end() && *at == j.lastOnBranchHz)
        return;
    const auto i = at - f.begin();
    f.insert(at, j.lastOnBranchHz);
    b.transmissibility.insert(b.transmissibility.begin() + i, j.lastOnBranchT);
    b.responseAmplitude.insert(b.responseAmplitude.begin() + i, j.lastOnBranchZ);
    b.peakToPeak.insert(b.peakToPeak.begin() + i, j.lastOnBranchP2P);
    b.converged.insert(b.converged.begin() + i, j.converged);
}

FrfBranch ascending(FrfBranch b) {
    if (b.frequencyHz.size() > 1 && b.frequencyHz.front() > b.frequencyHz.back()) {
        std::reverse(b.frequencyHz.begin(), b.frequencyHz.end());
        std::reverse(b.transmissibility.begin(), b.transmissibility.end());
        std::reverse(b.responseAmplitude.begin(), b.responseAmplitude.end());
        std::reverse(b.peakToPeak.begin(), b.peakToPeak.end());
        std::reverse(b.converged.begin(), b.converged.end());
    }
    return b;
}

std::string hz(double f) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.4g Hz", f);
    return buf;
}

/// Peak and isolation onset from a branch (ascending frequency), with the jumps for a peak
/// that sits on a fold.
void summarize(FrfResult& r, const std::vector<Jump>& jumps) {
    const FrfBranch& b = r.hasUp && !r.up.frequencyHz.empty() ? r.up : r.down;
    const auto& f = b.frequencyHz;
    const auto& T = b.transmissibility;
    double pf = 0, pt = -1;
    std::size_t ip = 0;
    auto consider = [&](const FrfBranch& br) {
        for (std::size_t i = 0; i < br.frequencyHz.size(); ++i)
            if (br.transmissibility[i] > pt) {
                pt = br.transmissibility[i];
                pf = br.frequencyHz[i];
            }
    };
    if (r.hasUp)
        consider(r.up);
    if (r.hasDown)
        consider(r.down);
    if (pt < 0)
        return;
    bool onFold = false;
    for (const Jump& j : jumps) // (a bisection point still in its transient is no peak)
        if (j.down && j.converged && j.lastOnBranchT >= pt) {
            pt = j.lastOnBranchT;
            pf = j.lastOnBranchHz;
            onFold = true;
        }
    if (!onFold) {
        // Interpolate the maximum through the best grid point and its neighbours with a
        // parabola in (f², 1/T²): exact for a linear resonance's receptance and within a
        // fraction of a percent for its transmissibility, where a parabola in T overshoots a
        // sharp peak on a coarse grid.
        const FrfBranch& src = [&]() -> const FrfBranch& {
            for (const FrfBranch* br : {&r.up, &r.down})
                for (std::size_t i = 0; i < br->frequencyHz.size(); ++i)
                    if (br->frequencyHz[i] == pf && br->transmissibility[i] == pt)
                        return *br;
            return b;
        }();
        const auto& sf = src.frequencyHz;
        const auto& sT = src.transmissibility;
        std::size_t k = static_cast<std::size_t>(std::find(sf.begin(), sf.end(), pf) - sf.begin());
        // Not across a jump, nor over unevenly spaced points (a bisection point next to a
        // fold, where T has a vertical tangent and a parabola invents a higher peak); and only
        // where a fourth point confirms the parabola (within 15 % in 1/T²): a drop off a
        // softening fold that no sweep resolved looks like a sharp peak to three points.
        auto x = [&](std::size_t i) { return sf[i] * sf[i]; };
        auto y = [&](std::size_t i) { return 1 / (sT[i] * sT[i]); };
        bool smooth = k > 0 && k + 1 < sf.size();
        if (smooth) {
            const double ratio = (sf[k] - sf[k - 1]) / (sf[k + 1] - sf[k]);
            smooth = ratio > 0.25 && ratio < 4;
            const double lo = sf[k >= 2 ? k - 2 : k - 1], hi = sf[std::min(k + 2, sf.size() - 1)];
            for (const Jump& j : jumps)
                if (j.hz >= lo && j.hz <= hi)
                    smooth = false;
        }
        if (smooth) {
            const double x0 = x(k - 1), x1 = x(k), x2 = x(k + 1);
            const double y0 = y(k - 1), y1 = y(k), y2 = y(k + 1);
            const double d01 = (y1 - y0) / (x1 - x0), d12 = (y2 - y1) / (x2 - x1);
            const double a = (d12 - d01) / (x2 - x0);
            auto parabola = [&](double xv) { return y1 + d01 * (xv - x1) + a * (xv - x0) * (xv - x1); };
            int confirmed = 0, refuted = 0;
            for (const std::size_t c : {k - 2, k + 2})
                if (c < sf.size()) // k − 2 wraps around when k < 2
                    ++(std::abs(parabola(x(c)) / y(c) - 1) < 0.15 ? confirmed : refuted);
            if (a > 0 && confirmed > 0 && refuted == 0) {
                const double xv = 0.5 * (x0 + x1) - d01 / (2 * a);
                const double yv = parabola(xv);
                if (xv > x0 && xv < x2 && yv > 0) {
                    pf = std::sqrt(xv);
                    pt = std::max(1 / std::sqrt(yv), pt);
                }
            }
        }
    }
    r.summary.peakFrequencyHz = pf;
    r.summary.peakTransmissibility = pt;
    ip = static_cast<std::size_t>(std::lower_bound(f.begin(), f.end(), pf) - f.begin());
    for (std::size_t i = std::max<std::size_t>(ip, 1); i < f.size(); ++i) {
        if (T[i] < 1 && T[i - 1] >= 1) {
            // Linear in (ln f, ln T) between the two points around T = 1.
            const double u = std::log(T[i - 1]) / (std::log(T[i - 1]) - std::log(T[i]));
            double onset = std::exp(std::log(f[i - 1]) + u * (std::log(f[i]) - std::log(f[i - 1])));
            for (const Jump& j : jumps) // a jump from above 1 to below 1: the onset is the jump
                if (j.hz > f[i - 1] && j.hz < f[i])
                    onset = j.hz;
            r.summary.isolationOnsetHz = std::max(onset, pf);
            break;
        }
    }
}

} // namespace isolab::detail
