#pragma once
/// @file DynamicsInternal.hpp
/// Shared by the time-domain analyses (SteppedSine.cpp, FreeResponse.cpp); not public API.

#include "analysis/Statics.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace isolab::detail {

/// Where a trajectory counts as escaped: the design range, the elements' domain and the
/// unstable equilibria (saddles) that bound the potential well around the operating point.
struct WellBounds {
    double lo = 0, hi = 0;
    bool loIsSaddle = false, hiIsSaddle = false;

    bool inside(double q) const { return q > lo && q < hi; }
    /// "escaped the well" or "left the design range", for a trajectory that went past q.
    std::string what(double q) const {
        const bool saddle = q <= lo ? loIsSaddle : hiIsSaddle;
        return saddle ? "escaped the well" : "left the design range";
    }
};

inline WellBounds wellBounds(const Model& model, const StaticResult& statics) {
    const double qOp = statics.operatingPoint ? statics.operatingPoint->q : 0.0;
    WellBounds b;
    b.lo = model.design().range[0];
    b.hi = model.design().range[1];
    const auto [dlo, dhi] = model.definedInterval();
    // Stay a hair inside an element's open domain (pendulum |q| < l): F is singular at its edge.
    if (dlo > b.lo)
        b.lo = dlo + 1e-9 * std::max(1.0, std::abs(dlo));
    if (dhi < b.hi)
        b.hi = dhi - 1e-9 * std::max(1.0, std::abs(dhi));
    for (const Equilibrium& e : statics.equilibria) {
        if (e.stable || e.q == qOp)
            continue;
        if (e.q < qOp && e.q > b.lo) {
            b.lo = e.q;
            b.loIsSaddle = true;
        }
        if (e.q > qOp && e.q < b.hi) {
            b.hi = e.q;
            b.hiIsSaddle = true;
        }
    }
    // The well's extent (nearest maxima of U): a hand-made StaticResult may leave it at 0.
    if (statics.well && statics.well->leftQ < qOp && statics.well->rightQ > qOp) {
        const double rangeLo = model.design().range[0], rangeHi = model.design().range[1];
        if (statics.well->leftQ > b.lo) {
            b.lo = statics.well->leftQ;
            b.loIsSaddle = statics.well->leftQ > rangeLo;
        }
        if (statics.well->rightQ < b.hi) {
            b.hi = statics.well->rightQ;
            b.hiIsSaddle = statics.well->rightQ < rangeHi;
        }
    }
    if (statics.well && !statics.well->barrierIsRangeEnd) {
        const double s = statics.well->barrierQ;
        if (s < qOp && s > b.lo) {
            b.lo = s;
            b.loIsSaddle = true;
        }
        if (s > qOp && s < b.hi) {
            b.hi = s;
            b.hiIsSaddle = true;
        }
    }
    return b;
}

/// F(q) that stays finite just outside the bounds (Runge–Kutta stages may probe there before
/// the accepted step is tested for escape): linear extension from the bound.
inline double forceExtended(const Model& model, const WellBounds& b, double q) {
    const double qc = std::clamp(q, b.lo, b.hi);
    const PointValue p = model.eval(Group::Total, qc);
    const double f = qc == q ? p.F : p.F + p.K * (q - qc);
    return std::isfinite(f) ? f : 0.0;
}

} // namespace isolab::detail
