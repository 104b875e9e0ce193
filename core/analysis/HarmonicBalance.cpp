// Harmonic balance with pseudo-arc-length continuation (SPEC §1.4).
//
// The branch starts from the linear solution at f_min (corrected by Newton) and is followed in
// the scaled space (x, μ) of HbSystem: tangent predictor plus the last step's curvature, Newton
// corrector on the hyperplane normal to the tangent, step grown after easy corrections and
// halved after failures or sharp turns. One unit of μ is one step of the design's log frequency
// grid and one unit of x is the excitation's length scale, so the maximum step keeps the points
// about as dense as the grid (FrfOptions::hbStepScale multiplies it).
// A fold is a sign change of the tangent's μ component; it is refined by regula falsi on the
// arc length between the two points around it. Stability: the Floquet multipliers of every
// point by Hill's determinants (HbSystem::hill), the periodic one free from the tangent's LU.
#include "analysis/HarmonicBalance.hpp"
#include "analysis/HbSystem.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <optional>

namespace isolab {
namespace {

using Vec = Eigen::VectorXd;
using Mat = Eigen::MatrixXd;
using Clock = std::chrono::steady_clock;

constexpr double kTwoPi = 2 * std::numbers::pi;
constexpr int kMaxNewton = 12;
constexpr double kNewtonTol = 1e-8;   // last Newton step, relative to max(1, |x|∞)
constexpr double kNewtonFloor = 1e-6; // … or a step that no longer shrinks, below this
constexpr int kMaxUnchecked = 4;      // one-step corrections in a row, at most
constexpr double kDsMax = 1.0, kDsMin = 1e-7, kDsStart = 0.25;
constexpr double kMaxTurn = 0.25; // rad between consecutive tangents
constexpr int kMaxPoints = 20000;
constexpr double kStableTol = 1e-6; // |μ| ≤ 1 + this: stable (an undamped orbit sits on the circle)

std::string hz(double f) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.5g Hz", f);
    return buf;
}

class Tracer {
public:
    explicit Tracer(const detail::HbSystem& sys)
        : m_sys(sys), m_N(sys.unknowns()), m_aug(m_N + 1, m_N + 1), m_rhs(m_N + 1),
          m_d(m_N + 1) {}

    /// Newton on R(y) = 0 with t·(y − y0) = s; `its` the iterations used. On success `tn`
    /// (if given) is the unit tangent there, oriented like t, from the last factorization.
    /// Converged when the step is below kNewtonTol: Newton converges quadratically, so the
    /// point after that step is accurate to about its square, and the last Jacobian (one step
    /// away) serves the tangent and the stability without another evaluation. Also converged
    /// when the steps stop shrinking below kNewtonFloor: the rounding floor of f = F(q) − F(q_op)
    /// where F holds large cancelling parts (LaCoste: spring and weight moments ≈ 5 N·m against
    /// a residual scale of 2.5e-6 N·m leave steps of ~1e-10 whatever the iterate). And converged
    /// after one step below kNewtonFloor when the quadratic constant measured at an earlier
    /// point puts the error left below kNewtonTol / 100: far from resonance the predictor
    /// lands within ~1e-7 and the second step only confirmed it (about half of all points;
    /// the last Jacobian then lies within kNewtonFloor, as HbSystem::hill requires).
    bool correct(Vec& y, const Vec& t, const Vec& y0, double s, int& its, Vec* tn = nullptr) {
        double last = std::numeric_limits<double>::infinity();
        for (its = 1; its <= kMaxNewton; ++its) {
            if (!m_sys.residual(y, m_r, m_aug.data(), m_N + 1))
                return false;
            m_aug.row(m_N) = t.transpose();
            m_lu.compute(m_aug);
            m_rhs.head(m_N) = -m_r;
            m_rhs[m_N] = -(t.dot(y - y0) - s);
            m_lu.solve(m_rhs, m_d);
            if (!m_d.allFinite())
                return false;
            m_jacAt = y;
            y += m_d;
            const double size = std::max(1.0, y.head(m_N).lpNorm<Eigen::Infinity>());
            const double step = m_d.lpNorm<Eigen::Infinity>();
            // Quadratic convergence: e_{k+1} ≈ C e_k², C ≈ d_k / d_{k−1}², so the error left
            // after this step is about d_k³ / d_{k−1}²: accepted below kNewtonTol / 100.
            const bool quadratic = its > 1 && step < 0.1 * last &&
                                   step * step * step < 0.01 * kNewtonTol * size * last * last;
            if (its == 2)
                m_contraction = step / (last * last);
            // One step from a close predictor: its error C d² by the constant C of the last
            // point that took two (ten times, for safety), below the same kNewtonTol / 100.
            // Never more than kMaxUnchecked points in a row, so that C stays current.
            const bool predicted = its == 1 && m_contraction >= 0 &&
                                   m_unchecked < kMaxUnchecked && step < kNewtonFloor * size &&
                                   10 * m_contraction * step * step < 0.01 * kNewtonTol * size;
            if (step < kNewtonTol * size || quadratic || predicted ||
                (step < kNewtonFloor * size && step > 0.25 * last)) {
                m_unchecked = predicted ? m_unchecked + 1 : its > 1 ? 0 : m_unchecked;
                return !tn || tangentFromLu(t, *tn);
            }
            last = step;
        }
        return false;
    }

    /// Newton at fixed μ = y[N].
    bool correctAt(Vec& y, double mu) {
        Vec e = Vec::Zero(m_N + 1);
        e[m_N] = 1;
        y[m_N] = mu;
        int its = 0;
        return correct(y, e, y, 0.0, its);
    }

    /// Unit tangent of the branch at y, oriented like `prev`.
    bool tangent(const Vec& y, const Vec& prev, Vec& t) {
        if (!m_sys.residual(y, m_r, m_aug.data(), m_N + 1))
            return false;
        m_aug.row(m_N) = prev.transpose();
        m_lu.compute(m_aug);
        m_jacAt = y;
        return tangentFromLu(prev, t);
    }

    /// det(∂R/∂x) of the last tangent, when it was evaluated within 1e-6 of y (as HbSystem::hill
    /// requires), else null.
    const detail::LogDet* jacobianDet(const Vec& y) const {
        if (m_detAt.size() != y.size() ||
            (y - m_detAt).lpNorm<Eigen::Infinity>() >
                1e-6 * std::max(1.0, y.head(m_N).lpNorm<Eigen::Infinity>()))
            return nullptr;
        return &m_det;
    }

private:
    /// [J; prevᵀ] t = e_N with the current factorization, normalized and oriented.
    bool tangentFromLu(const Vec& prev, Vec& t) {
        m_rhs.setZero();
        m_rhs[m_N] = 1;
        m_lu.solve(m_rhs, t);
        const double n = t.norm();
        if (!(n > 0) || !t.allFinite())
            return false;
        // Cramer: t_N = det(∂R/∂x) / det([J; prevᵀ]), so the Hill determinant comes free.
        m_det = m_lu.logDet();
        m_det.sign *= t[m_N] < 0 ? -1 : 1;
        m_det.logAbs += std::log(std::abs(t[m_N]));
        m_detAt = m_jacAt;
        t /= n;
        if (t.dot(prev) < 0)
            t = -t;
        return true;
    }

    const detail::HbSystem& m_sys;
    int m_N;
    Vec m_r;
    Mat m_aug; ///< [∂R/∂x ∂R/∂μ; tangent row]
    Vec m_rhs, m_d;
    detail::SmallLu m_lu;
    Vec m_jacAt, m_detAt; ///< where the Jacobian in m_aug was evaluated; where m_det was
    detail::LogDet m_det;
    double m_contraction = -1; ///< C of e_{k+1} ≈ C e_k², from the last two-step correction
    int m_unchecked = 0;       ///< one-step corrections since then
};

struct FoldSeed {
    Vec y, t;
    std::size_t before = 0; ///< index of the point before the fold
};

} // namespace

std::array<double, 2> hbState(const HbPoint& p, double t) {
    const double w = kTwoPi * p.frequencyHz;
    const auto& c = p.coefficients;
    double z = c.empty() ? 0.0 : c[0], v = 0;
    for (std::size_t k = 1; 2 * k < c.size(); ++k) {
        const double kw = static_cast<double>(k) * w;
        z += c[2 * k - 1] * std::cos(kw * t) + c[2 * k] * std::sin(kw * t);
        v += kw * (-c[2 * k - 1] * std::sin(kw * t) + c[2 * k] * std::cos(kw * t));
    }
    return {z, v};
}

HbBranch traceHarmonicBalance(const Model& model, const StaticResult& statics,
                              const FrfOptions& options, const Progress& progress) {
    HbBranch out;
    out.harmonics = std::clamp(options.harmonics, 1, 64);
    if (!statics.operatingPoint) {
        out.status = Status::Unstable;
        out.reason = statics.operatingPointReason.empty() ? "no stable operating point"
                                                          : statics.operatingPointReason;
        return out;
    }
    const Design& d = model.design();
    double fMin = d.excitation.fMin, fMax = d.excitation.fMax;
    int points = d.excitation.points;
    if (!options.frequenciesHz.empty()) {
        const auto [lo, hi] =
            std::minmax_element(options.frequenciesHz.begin(), options.frequenciesHz.end());
        fMin = *lo;
        fMax = *hi;
        points = static_cast<int>(options.frequenciesHz.size());
    }
    if (!(fMin > 0) || !(fMax > fMin)) {
        out.status = Status::NotConverged;
        out.reason = "harmonic balance needs a frequency range f_min < f_max";
        return out;
    }
    const bool force = d.excitation.kind == ExcitationKind::Force;
    const double drive = force ? (options.force > 0 ? options.force : d.excitation.force)
                               : (options.amplitude > 0 ? options.amplitude : d.excitation.amplitude);
    const double logStep = std::log(fMax / fMin) / std::max(1, points - 1);
    const double fRef = statics.operatingPoint->fnHz > 0 ? statics.operatingPoint->fnHz
                                                         : std::sqrt(fMin * fMax);
    std::optional<detail::ForceField> field;
    if (options.approximateForce)
        field.emplace(model, detail::wellBounds(model, statics));
    const detail::HbSystem sys(model, statics, out.harmonics, force, drive, fRef, logStep,
                               field && field->approximated() ? &*field : nullptr);
    Tracer tr(sys);
    const int N = sys.unknowns();
    const double L = sys.length();
    const double muMin = sys.mu(kTwoPi * fMin), muMax = sys.mu(kTwoPi * fMax);
    const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                             std::chrono::duration<double>(options.maxWallSeconds));

    auto makePoint = [&](const Vec& y, double arc) {
        HbPoint p;
        p.frequencyHz = sys.omega(y[N]) / kTwoPi;
        p.coefficients.resize(static_cast<std::size_t>(N));
        for (int i = 0; i < N; ++i)
            p.coefficients[static_cast<std::size_t>(i)] = L * y[i];
        sys.outputs(y, p.transmissibility, p.responseAmplitude);
        p.multipliers = sys.hill(y, tr.jacobianDet(y));
        p.stable = std::abs(p.multipliers[0]) <= 1 + kStableTol &&
                   std::abs(p.multipliers[1]) <= 1 + kStableTol;
        p.arcLength = arc;
        out.truncation = std::max(out.truncation, sys.truncation(y));
        return p;
    };
    auto escapedAt = [&](double q, double f) {
        out.status = Status::Escaped;
        out.reason = "the orbit " + std::string(sys.bounds().what(q) == "escaped the well"
                                                    ? "escaped the well"
                                                    : "left the design range") +
                     " at " + hz(f);
    };

    Vec y(N + 1);
    y.head(N) = sys.linearSolution(kTwoPi * fMin);
    if (!tr.correctAt(y, muMin)) {
        out.status = Status::NotConverged;
        out.reason = "no harmonic-balance solution at f_min = " + hz(fMin);
        return out;
    }
    double where = 0;
    if (!sys.inside(y, where)) {
        escapedAt(where, fMin);
        return out;
    }
    Vec t, e = Vec::Zero(N + 1);
    e[N] = 1;
    if (!tr.tangent(y, e, t)) {
        out.status = Status::NotConverged;
        out.reason = "singular harmonic-balance equations at f_min";
        return out;
    }
    double arc = 0;
    out.points.push_back(makePoint(y, arc));
    std::vector<FoldSeed> folds;
    const double dsMax = kDsMax * std::clamp(options.hbStepScale, 0.1, 16.0);
    double ds = std::min(kDsStart, dsMax);
    double progressed = 0;
    Vec curvature; // d²y/ds² estimated from the last step, empty before one

    // Regula falsi (Illinois) on s ∈ (0, s1) for the zero of the tangent's μ component.
    auto refineFold = [&](const Vec& y0, const Vec& t0, double s1, const Vec& y1,
                          const Vec& t1) -> FoldSeed {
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
    };

    bool finished = false;
    while (!finished) {
        if (progress.cancelled()) {
            out.status = Status::Cancelled;
            out.reason = "cancelled";
            return out;
        }
        if (Clock::now() > deadline) {
            out.status = Status::Timeout;
            out.reason = "stopped after " + std::to_string(options.maxWallSeconds) + " s";
            return out;
        }
        if (out.points.size() >= kMaxPoints) {
            out.status = Status::NotConverged;
            out.reason = "the continuation took more than " + std::to_string(kMaxPoints) +
                         " steps (last at " + hz(out.points.back().frequencyHz) + ")";
            break;
        }
        // Second-order predictor: the branch's curvature from the last two tangents (the
        // corrector then starts ~ds³ away instead of ~ds², usually one Newton step less).
        Vec yn = y + ds * t, tn;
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
                out.reason = "the continuation stalled at " + hz(out.points.back().frequencyHz);
                break;
            }
            continue;
        }
        // Leaving the range: the last point exactly at f_max (or back at f_min).
        const bool past = yn[N] >= muMax, back = yn[N] < muMin;
        if (past || back) {
            const double target = past ? muMax : muMin;
            Vec ye = y + (yn - y) * ((target - y[N]) / (yn[N] - y[N]));
            if (tr.correctAt(ye, target) && sys.inside(ye, where)) {
                yn = ye;
                tr.tangent(yn, t, tn);
            }
            if (back)
                out.reason = "the branch turns back and leaves the range at f_min";
            finished = true;
        }
        if ((t[N] > 0) != (tn[N] > 0)) {
            FoldSeed f = refineFold(y, t, t.dot(yn - y), yn, tn);
            f.before = out.points.size() - 1;
            folds.push_back(std::move(f));
        }
        arc += (yn - y).norm();
        const double step = t.dot(yn - y);
        if (step > 0 && !finished)
            curvature = (tn - t) / step;
        else
            curvature.resize(0);
        y = yn;
        t = tn;
        out.points.push_back(makePoint(y, arc));
        const HbPoint& p = out.points.back();
        if ((p.multipliers[0].imag() == 0 && p.multipliers[0].real() < -1 - kStableTol) ||
            (p.multipliers[1].imag() == 0 && p.multipliers[1].real() < -1 - kStableTol)) {
            if (out.points.size() < 2 || out.periodDoublingHz.empty() ||
                out.points[out.points.size() - 2].stable)
                out.periodDoublingHz.push_back(p.frequencyHz);
        }
        progressed = std::max(progressed, (y[N] - muMin) / (muMax - muMin));
        progress(std::clamp(progressed, 0.0, 1.0));
        if (its <= 3)
            ds = std::min(ds * 1.5, dsMax);
        else if (its >= 6)
            ds *= 0.7;
    }

    // Fold kinds: the fold where the larger-amplitude stable side ends is a jump down.
    for (const FoldSeed& f : folds) {
        FrfFold k;
        k.frequencyHz = sys.omega(f.y[N]) / kTwoPi;
        sys.outputs(f.y, k.transmissibility, k.responseAmplitude);
        const double a1 = f.y[1], b1 = f.y[2];
        const double dAds = (a1 * f.t[1] + b1 * f.t[2]) / std::max(1e-300, std::hypot(a1, b1));
        const bool muMaxFold = out.points[f.before].frequencyHz <= k.frequencyHz;
        bool stableBefore = out.points[f.before].stable;
        const bool stableAfter =
            f.before + 1 < out.points.size() ? out.points[f.before + 1].stable : !stableBefore;
        if (stableBefore == stableAfter) // no evidence: the outer branches of an S are stable
            stableBefore = muMaxFold;
        k.jumpDown = stableBefore ? dAds < 0 : dAds > 0;
        k.before = f.before;
        out.folds.push_back(k);
    }
    return out;
}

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
                   hz(P.back().frequencyHz);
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
        r.reason = "period doubling at " + hz(r.periodDoublingHz.front());
    return r;
}

} // namespace isolab
