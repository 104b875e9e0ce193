// Harmonic balance with pseudo-arc-length continuation (SPEC §1.4).
//
// The branch is walked from both ends of the frequency range (HbWalk.cpp): one walk from the
// linear solution at f_max down to μ_split, where half of the linear response's arc length
// lies on either side, and one from f_min up until it crosses the end of the first walk. The
// first walk is deterministic and the second is the single walk of before up to the crossing,
// so the branch does not depend on whether the two ran on two threads (FrfOptions::parallel)
// or one after the other. Where the walk from f_max does not end on the branch that the one
// from f_min follows (it leaves the range, escapes, fails, or lands on another branch), the
// walk from f_min goes on alone to f_max, as a single walk would.
#include "analysis/HarmonicBalance.hpp"
#include "analysis/HbWalk.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <future>
#include <numbers>
#include <optional>
#include <system_error>

namespace isolab {
namespace {

using Vec = Eigen::VectorXd;
using Clock = std::chrono::steady_clock;
using detail::Walk;
using detail::WalkStep;

constexpr double kTwoPi = 2 * std::numbers::pi;
constexpr double kDsMax = 1.0;
/// Below this many grid steps the range is walked from f_min only.
constexpr double kMinTwoEndSteps = 16;

/// μ with half of the linear response's scaled arc length (x, μ) on either side: where the two
/// walks meet when the response is nearly linear, about where their work is equal otherwise.
double splitMu(const detail::HbSystem& sys, double muMin, double muMax) {
    constexpr int n = 64;
    const int N = sys.unknowns();
    std::array<double, n + 1> cum{};
    Vec prev(N + 1), cur(N + 1);
    for (int i = 0; i <= n; ++i) {
        const double mu = muMin + (muMax - muMin) * i / n;
        cur.head(N) = sys.linearSolution(sys.omega(mu));
        cur[N] = mu;
        if (i > 0)
            cum[static_cast<std::size_t>(i)] = cum[static_cast<std::size_t>(i - 1)] + (cur - prev).norm();
        prev = cur;
    }
    const double half = 0.5 * cum[n];
    for (int i = 1; i <= n; ++i) {
        const double a = cum[static_cast<std::size_t>(i - 1)], b = cum[static_cast<std::size_t>(i)];
        if (b >= half && b > a)
            return muMin + (muMax - muMin) * (i - 1 + (half - a) / (b - a)) / n;
    }
    return 0.5 * (muMin + muMax);
}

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
    const detail::ForceField* fit = field && field->approximated() ? &*field : nullptr;
    // One system and one corrector per thread: both keep the last orbit they sampled.
    const detail::HbSystem sys(model, statics, out.harmonics, force, drive, fRef, logStep, fit);
    detail::HbTracer tr(sys);
    const int N = sys.unknowns();
    const double muMin = sys.mu(kTwoPi * fMin), muMax = sys.mu(kTwoPi * fMax);

    detail::WalkSetup base;
    base.muStart = muMin;
    base.direction = 1;
    base.muMin = muMin;
    base.muMax = muMax;
    base.dsMax = kDsMax * std::clamp(options.hbStepScale, 0.1, 16.0);
    base.deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                       std::chrono::duration<double>(options.maxWallSeconds));
    detail::WalkSetup up = base;

    // The walk down from f_max, on its own thread when allowed.
    const bool twoEnds = options.hbTwoEnds && muMax - muMin >= kMinTwoEndSteps * up.dsMax;
    const double muSplit = twoEnds ? splitMu(sys, muMin, muMax) : muMax;
    std::atomic<bool> upEnded{false};
    std::atomic<double> downShare{0.0};
    auto walkDown = [&, base]() {
        const detail::HbSystem sysD(model, statics, out.harmonics, force, drive, fRef, logStep, fit);
        detail::HbTracer trD(sysD);
        detail::WalkSetup s = base;
        s.muStart = muMax;
        s.direction = -1;
        s.startName = "f_max";
        s.hook = [&](const Vec&, const Vec&, const Vec& y, const Vec&) {
            if (upEnded.load(std::memory_order_relaxed))
                return WalkStep::DropAndStop; // not needed any more
            return y[N] <= muSplit ? WalkStep::KeepAndStop : WalkStep::Continue;
        };
        s.kept = [&](double mu) { downShare.store((muMax - mu) / (muMax - muMin)); };
        Walk w = detail::walkBranch(sysD, trD, s, progress);
        // Usable only when it ended where it was told to, on the branch.
        if (!(w.stoppedByHook && w.status == Status::Ok && !w.points.empty() &&
              w.y.back()[N] <= muSplit))
            w.stoppedByHook = false;
        return w;
    };
    std::future<Walk> pending;
    std::optional<Walk> down;
    if (twoEnds) {
        if (options.parallel) {
            try {
                pending = std::async(std::launch::async, walkDown);
            } catch (const std::system_error&) {
                down = walkDown(); // no thread to be had: one after the other
            }
        } else {
            down = walkDown();
        }
    }
    auto downWalk = [&]() -> const Walk& {
        if (!down)
            down = pending.get();
        return *down;
    };

    // The walk up stops where it crosses the end e of the walk down: e lies ahead of its last
    // point a and not ahead of the new one b, near the chord, with the opposite tangent, and
    // Newton from a on the hyperplane through e lands on e (the same branch).
    bool joined = false;
    double progressed = 0;
    up.kept = [&](double mu) {
        progressed = std::max(progressed, (mu - muMin) / (muMax - muMin));
        progress(std::clamp(progressed + downShare.load(), 0.0, 1.0));
    };
    if (twoEnds)
        up.hook = [&](const Vec& a, const Vec& ta, const Vec& b, const Vec& tb) {
            if (std::max(a[N], b[N]) < muSplit - 2 * up.dsMax)
                return WalkStep::Continue;
            const Walk& w = downWalk();
            if (!w.stoppedByHook)
                return WalkStep::Continue;
            const Vec& e = w.y.back();
            if (!(ta.dot(w.t.back()) < -0.5 && ta.dot(e - a) > 0 && tb.dot(e - b) <= 0))
                return WalkStep::Continue;
            const Vec chord = b - a;
            const double u = std::clamp(chord.dot(e - a) / chord.squaredNorm(), 0.0, 1.0);
            if ((a + u * chord - e).norm() > 0.5 * chord.norm())
                return WalkStep::Continue;
            Vec y = a + ta.dot(e - a) * ta;
            int its = 0;
            if (!tr.correct(y, ta, a, ta.dot(e - a), its) ||
                (y - e).lpNorm<Eigen::Infinity>() >
                    1e-6 * std::max(1.0, e.head(N).lpNorm<Eigen::Infinity>()))
                return WalkStep::Continue;
            joined = true;
            return WalkStep::DropAndStop;
        };
    Walk w = detail::walkBranch(sys, tr, up, progress);
    upEnded.store(true);
    if (pending.valid())
        downWalk(); // its result is dropped unless joined; it stops at its next point

    out.status = w.status;
    out.reason = w.reason;
    if (w.status == Status::Timeout)
        out.reason = "stopped after " + std::to_string(options.maxWallSeconds) + " s";
    if (joined) {
        // The walk down reversed after the walk up, tangents turned the same way; a fold
        // between the two ends is refined like any other.
        const Walk& dn = *down;
        const std::size_t nU = w.points.size(), nD = dn.points.size();
        const Vec a = w.y.back(), ta = w.t.back(), e = dn.y.back(), te = -dn.t.back();
        if ((ta[N] > 0) != (te[N] > 0)) {
            detail::FoldSeed f = detail::refineFold(sys, tr, a, ta, ta.dot(e - a), e, te);
            f.before = nU - 1;
            w.folds.push_back(std::move(f));
        }
        for (std::size_t k = nD; k-- > 0;) {
            w.points.push_back(dn.points[k]);
            w.y.push_back(dn.y[k]);
            w.t.push_back(-dn.t[k]);
            w.truncation.push_back(dn.truncation[k]);
        }
        for (const detail::FoldSeed& f : dn.folds) {
            detail::FoldSeed g = f;
            g.t = -f.t;
            g.before = nU + nD - 2 - f.before;
            w.folds.push_back(std::move(g));
        }
        std::sort(w.folds.begin(), w.folds.end(),
                  [](const detail::FoldSeed& x, const detail::FoldSeed& y) { return x.before < y.before; });
        progress(1.0); // the two shares add up to about 1, not exactly
    }
    out.points = std::move(w.points);
    double arc = 0;
    for (std::size_t i = 0; i < out.points.size(); ++i) {
        if (i > 0)
            arc += (w.y[i] - w.y[i - 1]).norm();
        out.points[i].arcLength = arc;
        out.truncation = std::max(out.truncation, w.truncation[i]);
    }
    if (out.status == Status::Cancelled || out.status == Status::Timeout)
        return out;

    // Period doubling: a real multiplier through −1, once per unstable stretch.
    for (std::size_t i = 1; i < out.points.size(); ++i) {
        const HbPoint& p = out.points[i];
        const bool pd = (p.multipliers[0].imag() == 0 && p.multipliers[0].real() < -1 - detail::kStableTol) ||
                        (p.multipliers[1].imag() == 0 && p.multipliers[1].real() < -1 - detail::kStableTol);
        if (pd && (out.periodDoublingHz.empty() || out.points[i - 1].stable))
            out.periodDoublingHz.push_back(p.frequencyHz);
    }

    // Fold kinds: the fold where the larger-amplitude stable side ends is a jump down.
    for (const detail::FoldSeed& f : w.folds) {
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

} // namespace isolab
