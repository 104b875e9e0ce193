// Static analysis (SPEC §1.2): equilibria by dense sampling + TOMS 748, stability from the
// derivative jet, operating point, well, QZS band and Duffing coefficients.
#include "analysis/Statics.hpp"

#include <boost/math/tools/roots.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

namespace isolab {
namespace {

// Sample count of the equilibrium scan. Dense enough that two roots closer than a sample
// interval are still caught through the extremum test below (a pair of close roots means F has
// an extremum between them, i.e. K changes sign).
constexpr int kScanIntervals = 400;

std::string fmt(double v) {
    std::ostringstream s;
    s.precision(6);
    s << v;
    return s.str();
}

template <class Fn> double toms748(Fn f, double a, double b, double fa, double fb) {
    boost::uintmax_t iters = 200;
    auto tol = boost::math::tools::eps_tolerance<double>(std::numeric_limits<double>::digits - 2);
    const auto r = boost::math::tools::toms748_solve(f, a, b, fa, fb, tol, iters);
    return 0.5 * (r.first + r.second);
}

bool opposite(double a, double b) {
    return (a < 0 && b > 0) || (a > 0 && b < 0);
}

struct Scales {
    double lo = 0, hi = 0;
    double halfWidth = 1;
    double kTol = 0; ///< |K| below this is "zero" (1e-9 of the stiffness scale)
    double fTol = 0; ///< |F| below this is "zero" (tangent roots, indifferent intervals)
};

Scales scalesOf(const Model& model, const std::vector<double>& origF,
                const std::vector<double>& addedF) {
    Scales s;
    s.lo = model.design().range[0];
    s.hi = model.design().range[1];
    s.halfWidth = 0.5 * (s.hi - s.lo);
    s.kTol = 1e-9 * model.stiffnessScale();
    // Force scale: what the individual contributions reach over the range (the total may be
    // a small difference of large terms, e.g. weight against preload).
    double fmag = model.stiffnessScale() * s.halfWidth;
    for (std::size_t i = 0; i < origF.size(); ++i)
        fmag = std::max({fmag, std::abs(origF[i]), std::abs(addedF[i])});
    s.fTol = 1e-10 * fmag;
    return s;
}

/// Stability of an equilibrium from its derivative jet (SPEC §1.2).
Equilibrium classify(const Model& model, double q, const Scales& sc) {
    Equilibrium e;
    e.q = q;
    const Jet6 j = model.jet(Group::Total, q);
    e.stiffness = j.derivative(2);
    if (auto why = model.internalInstability(q)) {
        e.stable = false;
        e.neutral = std::abs(e.stiffness) <= sc.kTol;
        e.reason = *why;
        return e;
    }
    if (e.stiffness > sc.kTol) {
        e.stable = true;
        return e;
    }
    if (e.stiffness < -sc.kTol) {
        e.stable = false;
        return e;
    }
    e.neutral = true;
    // First non-vanishing higher derivative. A Taylor coefficient c_k counts as vanishing when
    // its contribution over the half range, relative to a quadratic one, stays below the same
    // 1e-9 of the stiffness scale: |c_k| L^(k-2) <= ½·1e-9·scale (k = 2 gives |K| <= 1e-9·scale).
    for (int k = 3; k <= 6; ++k) {
        const double ck = j.c[static_cast<std::size_t>(k)];
        if (std::abs(ck) * std::pow(sc.halfWidth, k - 2) <= 0.5 * sc.kTol)
            continue;
        if (k % 2 == 1) {
            e.stable = false;
            e.reason = "inflection point: K = 0 and the first non-vanishing derivative (order " +
                       std::to_string(k) + ") is odd";
        } else if (ck > 0) {
            e.stable = true;
            e.reason = "quasi-zero stiffness: K = 0, stable by the positive derivative of order " +
                       std::to_string(k);
        } else {
            e.stable = false;
            e.reason = "K = 0 and the derivative of order " + std::to_string(k) + " is negative";
        }
        return e;
    }
    e.stable = false;
    e.reason = "K = 0 and every derivative up to order 6 vanishes";
    return e;
}

/// Whether an equilibrium is a local maximum of U (a saddle that bounds a well).
bool isBarrier(const Equilibrium& e) {
    if (e.stable || e.interval)
        return false;
    if (!e.neutral)
        return e.stiffness < 0;
    return e.reason.rfind("K = 0 and the derivative", 0) == 0; // even order, negative
}

} // namespace

const char* toString(StabilityClass s) {
    switch (s) {
    case StabilityClass::Stable:
        return "stable";
    case StabilityClass::Neutral:
        return "neutral";
    case StabilityClass::Unstable:
        return "unstable";
    case StabilityClass::Bistable:
        return "bistable";
    }
    return "unstable";
}

Curves computeCurves(const Model& model, int points) {
    points = std::max(points, 2);
    const double lo = model.design().range[0], hi = model.design().range[1];
    Curves c;
    for (Curve* cv : {&c.original, &c.added, &c.total}) {
        cv->q.resize(static_cast<std::size_t>(points));
        cv->U.resize(cv->q.size());
        cv->F.resize(cv->q.size());
        cv->K.resize(cv->q.size());
    }
    for (int i = 0; i < points; ++i) {
        const auto k = static_cast<std::size_t>(i);
        const double q = i == points - 1 ? hi : lo + (hi - lo) * i / (points - 1);
        // Each element once per point: the total is the sum of the two groups.
        const PointValue o = model.eval(Group::Original, q);
        const PointValue a = model.eval(Group::Added, q);
        c.original.q[k] = c.added.q[k] = c.total.q[k] = q;
        c.original.U[k] = o.U;
        c.original.F[k] = o.F;
        c.original.K[k] = o.K;
        c.added.U[k] = a.U;
        c.added.F[k] = a.F;
        c.added.K[k] = a.K;
        c.total.U[k] = o.U + a.U;
        c.total.F[k] = o.F + a.F;
        c.total.K[k] = o.K + a.K;
    }
    return c;
}

namespace {

StaticResult analyzeSamples(const Model& model, const std::vector<double>& qs,
                            const std::vector<double>& origF, const std::vector<double>& addedF,
                            const std::vector<double>& totF, const std::vector<double>& totK,
                            const std::vector<double>& origK,
                            std::optional<double> follow = std::nullopt) {
    StaticResult r;
    const int n = static_cast<int>(qs.size()) - 1;
    const double lo = model.design().range[0], hi = model.design().range[1];
    const Scales sc = scalesOf(model, origF, addedF);
    const double q0 = model.design().operatingPoint;
    auto F = [&](double q) { return model.eval(Group::Total, q).F; };
    auto K = [&](double q) { return model.eval(Group::Total, q).K; };

    // Indifferent intervals: runs of at least three samples where F and K both vanish.
    std::vector<bool> flat(n + 1);
    for (std::size_t k = 0; k <= static_cast<std::size_t>(n); ++k)
        flat[k] = std::abs(totF[k]) <= sc.fTol && std::abs(totK[k]) <= sc.kTol;
    std::vector<bool> inRun(n + 1, false);
    std::vector<std::array<double, 2>> runs;
    for (std::size_t k = 0; k <= static_cast<std::size_t>(n);) {
        if (!flat[k]) {
            ++k;
            continue;
        }
        std::size_t e = k;
        while (e + 1 <= static_cast<std::size_t>(n) && flat[e + 1])
            ++e;
        if (e - k + 1 >= 3) {
            for (std::size_t m = k; m <= e; ++m)
                inRun[m] = true;
            runs.push_back({qs[k], qs[e]});
        }
        k = e + 1;
    }

    // Roots of F: sign changes, exact zeros, and extrema of F that touch or cross zero inside
    // one interval (tangent roots, close pairs).
    std::vector<double> roots;
    for (std::size_t k = 0; k <= static_cast<std::size_t>(n); ++k) {
        if (inRun[k])
            continue;
        if (totF[k] == 0) {
            roots.push_back(qs[k]);
            continue;
        }
        if (k == static_cast<std::size_t>(n) || inRun[k + 1] || totF[k + 1] == 0)
            continue;
        const double a = qs[k], b = qs[k + 1], fa = totF[k], fb = totF[k + 1];
        if (opposite(fa, fb)) {
            roots.push_back(toms748(F, a, b, fa, fb));
            continue;
        }
        if (!opposite(totK[k], totK[k + 1]))
            continue;
        const double qe = toms748(K, a, b, totK[k], totK[k + 1]);
        const double fe = F(qe);
        if (opposite(fe, fa)) {
            roots.push_back(toms748(F, a, qe, fa, fe));
            roots.push_back(toms748(F, qe, b, fe, fb));
        } else if (std::abs(fe) <= sc.fTol) {
            roots.push_back(qe);
        }
    }
    std::sort(roots.begin(), roots.end());
    const double dedupe = 1e-12 * (hi - lo);
    for (std::size_t k = 0; k < roots.size(); ++k) {
        if (k > 0 && roots[k] - roots[k - 1] <= dedupe)
            continue;
        r.equilibria.push_back(classify(model, roots[k], sc));
    }
    std::optional<Equilibrium> indifferent;
    for (const auto& run : runs) {
        Equilibrium e;
        e.q = std::clamp(q0, run[0], run[1]);
        e.stiffness = model.eval(Group::Total, e.q).K;
        e.neutral = true;
        e.stable = false;
        e.interval = run;
        e.reason = "indifferent equilibrium: F = 0 over [" + fmt(run[0]) + ", " + fmt(run[1]) +
                   "] (the period is infinite)";
        if (!indifferent || std::abs(e.q - q0) < std::abs(indifferent->q - q0))
            indifferent = e;
        r.equilibria.push_back(e);
    }
    std::sort(r.equilibria.begin(), r.equilibria.end(),
              [](const Equilibrium& x, const Equilibrium& y) { return x.q < y.q; });

    // Operating point: the stable equilibrium nearest the design's operating point, unless an
    // indifferent interval is nearer.
    const Equilibrium* op = nullptr;
    int stableCount = 0;
    const double ref = follow ? *follow : q0;
    // Whether a barrier lies strictly between the reference and q (the reference sitting on a
    // barrier within round-off does not count: the well is then chosen by distance).
    auto separated = [&](double q) {
        const double tol = 1e-9 * (hi - lo);
        for (const auto& b : r.equilibria)
            if (isBarrier(b) && std::min(ref, q) + tol < b.q && b.q < std::max(ref, q) - tol)
                return true;
        return false;
    };
    for (const auto& e : r.equilibria)
        if (e.stable)
            ++stableCount;
    for (int pass = 0; pass < 2 && !op; ++pass)
        for (const auto& e : r.equilibria)
            if (e.stable && (pass == 1 || !follow || !separated(e.q)) &&
                (!op || std::abs(e.q - ref) < std::abs(op->q - ref)))
                op = &e;
    if (indifferent && (!op || std::abs(indifferent->q - ref) <= std::abs(op->q - ref))) {
        r.operatingPointReason = indifferent->reason;
        r.stability = StabilityClass::Neutral;
        return r;
    }
    if (!op) {
        std::ostringstream why;
        why << "no stable equilibrium in the range [" << fmt(lo) << ", " << fmt(hi) << "]";
        if (r.equilibria.empty())
            why << ": the total force does not vanish anywhere in it";
        else {
            why << ": " << r.equilibria.size() << " unstable equilibri"
                << (r.equilibria.size() == 1 ? "um" : "a") << " at q =";
            for (std::size_t k = 0; k < r.equilibria.size() && k < 5; ++k)
                why << (k ? ", " : " ") << fmt(r.equilibria[k].q);
            const auto& first = r.equilibria.front();
            if (!first.reason.empty())
                why << " (" << first.reason << ")";
        }
        r.operatingPointReason = why.str();
        r.stability = StabilityClass::Unstable;
        return r;
    }

    OperatingPoint opv;
    opv.q = op->q;
    opv.stiffness = op->stiffness;
    opv.inertia = model.inertia(op->q);
    opv.fnHz = std::sqrt(std::max(op->stiffness, 0.0) / opv.inertia) / (2 * std::numbers::pi);
    r.operatingPoint = opv;
    r.stability = stableCount >= 2 ? StabilityClass::Bistable
                  : op->neutral    ? StabilityClass::Neutral
                                   : StabilityClass::Stable;

    // Well: the nearest local maximum of U on each side, or the range end.
    const double uOp = model.energy(Group::Total, op->q);
    double leftQ = lo, rightQ = hi;
    bool leftEnd = true, rightEnd = true;
    for (const auto& e : r.equilibria) {
        if (!isBarrier(e))
            continue;
        if (e.q < op->q && (leftEnd || e.q > leftQ)) {
            leftQ = e.q;
            leftEnd = false;
        }
        if (e.q > op->q && (rightEnd || e.q < rightQ)) {
            rightQ = e.q;
            rightEnd = false;
        }
    }
    const double uLeft = model.energy(Group::Total, leftQ);
    const double uRight = model.energy(Group::Total, rightQ);
    Well w;
    const bool leftLimits = uLeft < uRight;
    w.barrierQ = leftLimits ? leftQ : rightQ;
    w.barrierIsRangeEnd = leftLimits ? leftEnd : rightEnd;
    w.leftQ = leftQ;
    w.rightQ = rightQ;
    w.depthJ = std::max(0.0, std::min(uLeft, uRight) - uOp);
    if (!leftLimits || op->q >= hi) {
        w.escapeAmplitude = rightQ - op->q;
    } else {
        // The upper turning point whose energy equals the left barrier's.
        const double eLim = uLeft;
        auto g = [&](double q) { return model.energy(Group::Total, q) - eLim; };
        const double ga = g(op->q), gb = g(rightQ);
        w.escapeAmplitude =
            (ga < 0 && gb > 0) ? toms748(g, op->q, rightQ, ga, gb) - op->q : rightQ - op->q;
    }
    r.well = w;

    // QZS band: where K_total < 10 % of the original system's K, walking out from the op on
    // the scan grid (its samples: no evaluation), then bisecting each edge.
    auto inBand = [&](double q) {
        const PointValue o = model.eval(Group::Original, q), a = model.eval(Group::Added, q);
        return o.K + a.K < 0.1 * o.K;
    };
    auto inBandAt = [&](std::size_t i) { return totK[i] < 0.1 * origK[i]; };
    if (inBand(op->q)) {
        auto edge = [&](double inside, double outside) {
            for (int it = 0; it < 60; ++it) {
                const double mid = 0.5 * (inside + outside);
                if (mid == inside || mid == outside)
                    break;
                (inBand(mid) ? inside : outside) = mid;
            }
            return inside;
        };
        // From the op out to the first grid point outside the band (its edge bisected from the
        // last point inside, or the op), or to the range end.
        auto walkOut = [&](std::ptrdiff_t k, std::ptrdiff_t dir, double rangeEnd) {
            double q = op->q;
            for (; k >= 0 && k <= n; k += dir) {
                const auto i = static_cast<std::size_t>(k);
                const double qk = qs[i];
                if (!inBandAt(i))
                    return edge(q, qk);
                q = qk;
            }
            return rangeEnd;
        };
        // The nearest grid points strictly above and strictly below the op.
        const std::ptrdiff_t above = std::upper_bound(qs.begin(), qs.end(), op->q) - qs.begin();
        const std::ptrdiff_t below = std::lower_bound(qs.begin(), qs.end(), op->q) - qs.begin() - 1;
        r.qzsBand = QzsBand{walkOut(below, -1, lo), walkOut(above, 1, hi)};
    }

    // Duffing coefficients: F = U' = Σ k c_k z^(k-1).
    const Jet6 j = model.jet(Group::Total, op->q);
    r.taylor = TaylorCoefficients{2 * j.c[2], 3 * j.c[3], 4 * j.c[4]};
    return r;
}

} // namespace

StaticResult analyzeStatics(const Model& model) {
    return analyzeStatics(model, computeCurves(model, kScanIntervals + 1), std::nullopt);
}

StaticResult analyzeStatics(const Model& model, const Curves& curves) {
    return analyzeStatics(model, curves, std::nullopt);
}

StaticResult analyzeStatics(const Model& model, const Curves& curves, std::optional<double> follow) {
    const std::size_t m = curves.total.q.size();
    const auto sized = [m](const Curve& c) {
        return c.q.size() == m && c.F.size() == m && c.K.size() == m;
    };
    if (m < static_cast<std::size_t>(kScanIntervals) + 1 || !sized(curves.original) ||
        !sized(curves.added) || !sized(curves.total) ||
        curves.total.q.front() != model.design().range[0] ||
        curves.total.q.back() != model.design().range[1]) {
        // Too coarse or not this model's grid: scan afresh.
        const Curves c = computeCurves(model, kScanIntervals + 1);
        return analyzeSamples(model, c.total.q, c.original.F, c.added.F, c.total.F, c.total.K,
                              c.original.K, follow);
    }
    return analyzeSamples(model, curves.total.q, curves.original.F, curves.added.F, curves.total.F,
                          curves.total.K, curves.original.K, follow);
}

std::optional<OperatingPoint> originalAlone(const Design& design, std::string* reason) {
    Design d = design;
    d.added.clear();
    try {
        const Model m = Model::build(d);
        StaticResult s = analyzeStatics(m);
        if (!s.operatingPoint && reason)
            *reason = s.operatingPointReason;
        return s.operatingPoint;
    } catch (const DesignError& e) {
        if (reason)
            *reason = std::string("the original system alone: ") + e.what();
        return std::nullopt;
    }
}

} // namespace isolab
