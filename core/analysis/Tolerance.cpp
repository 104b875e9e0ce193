// Monte Carlo over manufacturing tolerances (SPEC §1.7).
#include "analysis/Tolerance.hpp"

#include "analysis/Comfort.hpp"
#include "analysis/Dynamics.hpp"
#include "model/Model.hpp"
#include "model/ParamPath.hpp"

#include <boost/math/distributions/normal.hpp>

#include <algorithm>
#include <atomic>
#include <charconv>
#include <cmath>
#include <limits>
#include <mutex>
#include <numeric>
#include <set>
#include <string_view>
#include <thread>

namespace isolab {
namespace {

std::uint64_t splitMix(std::uint64_t z) {
    z += 0x9e3779b97f4a7c15ULL;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

/// A whole-token number, locale independent; nullopt when the text is not exactly one.
std::optional<double> parseNumber(const std::string& t) {
    double v = 0;
    const char* end = t.data() + t.size();
    const auto r = std::from_chars(t.data(), end, v);
    if (t.empty() || r.ec != std::errc() || r.ptr != end || !std::isfinite(v))
        return std::nullopt;
    return v;
}

std::string numberText(double v) {
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
}

/// A percentage "P%" → P; nullopt when the text is not one.
std::optional<double> parsePercent(const std::string& t) {
    if (t.size() < 2 || t.back() != '%')
        return std::nullopt;
    return parseNumber(t.substr(0, t.size() - 1));
}

/// The design values the distributions scatter about ("balance" parameters: their solved
/// value), in the order of options.vary.
std::vector<double> nominalValues(const Design& design, const ToleranceOptions& options) {
    std::vector<double> v;
    std::optional<Design> resolved;
    for (const auto& p : options.vary) {
        if (isBalanced(design, p.path)) {
            if (!resolved)
                resolved = Model::build(design).design();
            v.push_back(getParameter(*resolved, p.path));
        } else {
            v.push_back(getParameter(design, p.path));
        }
    }
    return v;
}

std::vector<double> drawValues(const ToleranceOptions& options, const std::vector<double>& nominal,
                               std::int64_t i) {
    std::vector<double> v(options.vary.size());
    for (std::size_t k = 0; k < v.size(); ++k) {
        const Distribution& d = options.vary[k].distribution;
        switch (d.kind) {
        case Distribution::Kind::Normal:
            v[k] = nominal[k] * (1 + d.a / 100 * toleranceNormal(options.seed, i, k));
            break;
        case Distribution::Kind::Uniform:
            v[k] = d.a + (d.b - d.a) * toleranceUniform(options.seed, i, k);
            break;
        case Distribution::Kind::UniformRelative:
            v[k] = nominal[k] * (1 + d.a / 100 * (2 * toleranceUniform(options.seed, i, k) - 1));
            break;
        }
    }
    return v;
}

std::optional<double> finite(std::optional<double> v) {
    return v && std::isfinite(*v) ? v : std::nullopt;
}

void addReason(std::string& to, const std::string& why) {
    to += (to.empty() ? "" : "; ") + why;
}

ToleranceSample evaluate(const Design& design, const ToleranceOptions& options,
                         const std::vector<double>& nominal, std::int64_t i) {
    ToleranceSample s;
    s.index = i;
    s.values = drawValues(options, nominal, i);
    try {
        Design d = design;
        for (std::size_t k = 0; k < s.values.size(); ++k)
            setParameter(d, options.vary[k].path, s.values[k]);
        const Model m = Model::build(d);
        const StaticResult st = analyzeStatics(m);
        if (!st.operatingPoint) {
            s.reason = st.operatingPointReason.empty() ? "no stable operating point"
                                                       : st.operatingPointReason;
            return s;
        }
        s.stable = true;
        s.fnHz = finite(st.operatingPoint->fnHz);
        // A figure that fails leaves the sample stable with its fn, and says why.
        if (options.metrics.harmonicBalance) {
            try {
                FrfOptions fo;
                fo.method = FrfMethod::HarmonicBalance;
                fo.harmonics = m.design().excitation.harmonics;
                fo.parallel = false; // the samples already fill every core
                const FrfResult f = harmonicBalanceFrf(m, st, fo);
                s.peakT = finite(f.summary.peakTransmissibility);
                s.jumpDownHz = finite(f.summary.jumpDownHz);
                if (f.status != Status::Ok)
                    addReason(s.reason, std::string("harmonic balance: ") + statusText(f.status) +
                                            (f.reason.empty() ? "" : ": " + f.reason));
            } catch (const std::exception& e) {
                addReason(s.reason, std::string("harmonic balance failed: ") + e.what());
            }
        }
        if (options.metrics.seat && m.design().excitation.random) {
            try {
                const ComfortResult c = linearComfort(m, st, defaultWeighting(m.design()));
                if (c.status == Status::Ok)
                    s.seatPercent = finite(c.seatPercent);
                else
                    addReason(s.reason, "comfort: " + c.reason);
            } catch (const std::exception& e) {
                addReason(s.reason, std::string("comfort failed: ") + e.what());
            }
        }
    } catch (const DesignError& e) {
        s.built = false;
        s.stable = false;
        s.fnHz = s.peakT = s.jumpDownHz = s.seatPercent = std::nullopt;
        s.reason = e.what();
    } catch (const std::exception& e) {
        s.built = false;
        s.stable = false;
        s.fnHz = s.peakT = s.jumpDownHz = s.seatPercent = std::nullopt;
        s.reason = std::string("analysis failed: ") + e.what();
    }
    return s;
}

FigureStats stats(const std::vector<double>& inIndexOrder) {
    FigureStats f;
    f.count = static_cast<std::int64_t>(inIndexOrder.size());
    if (inIndexOrder.empty())
        return f;
    double sum = 0;
    for (double x : inIndexOrder)
        sum += x;
    const double mean = sum / double(inIndexOrder.size());
    f.mean = mean;
    if (inIndexOrder.size() > 1) {
        double ss = 0;
        for (double x : inIndexOrder)
            ss += (x - mean) * (x - mean);
        f.std = std::sqrt(ss / double(inIndexOrder.size() - 1));
    }
    std::vector<double> sorted = inIndexOrder;
    std::sort(sorted.begin(), sorted.end());
    f.p5 = percentileSorted(sorted, 0.05);
    f.p50 = percentileSorted(sorted, 0.50);
    f.p95 = percentileSorted(sorted, 0.95);
    return f;
}

} // namespace

Distribution parseDistribution(const std::string& text, const std::string& path) {
    const std::string expected =
        "expected normal:SD%, uniform:LO:HI or uniform:±P% (e.g. normal:3%), got \"" + text + "\"";
    Distribution d;
    if (text.rfind("normal:", 0) == 0) {
        const auto sd = parsePercent(text.substr(7));
        if (!sd)
            throw DesignError(path, expected);
        if (*sd < 0)
            throw DesignError(path,
                              "the standard deviation must not be negative, got \"" + text + "\"");
        d.kind = Distribution::Kind::Normal;
        d.a = *sd;
        return d;
    }
    if (text.rfind("uniform:", 0) != 0)
        throw DesignError(path, expected);
    const std::string rest = text.substr(8);
    for (const std::string_view pm : {std::string_view("\u00b1"), std::string_view("+-")}) {
        if (rest.rfind(pm, 0) != 0)
            continue;
        const auto p = parsePercent(rest.substr(pm.size()));
        if (!p)
            throw DesignError(path, expected);
        if (*p < 0)
            throw DesignError(path, "the half-width must not be negative, got \"" + text + "\"");
        d.kind = Distribution::Kind::UniformRelative;
        d.a = *p;
        return d;
    }
    const auto colon = rest.find(':');
    if (colon == std::string::npos)
        throw DesignError(path, expected);
    const auto lo = parseNumber(rest.substr(0, colon)), hi = parseNumber(rest.substr(colon + 1));
    if (!lo || !hi)
        throw DesignError(path, expected);
    if (!(*lo < *hi))
        throw DesignError(path, "uniform:LO:HI needs LO < HI, got \"" + text + "\"");
    d.kind = Distribution::Kind::Uniform;
    d.a = *lo;
    d.b = *hi;
    return d;
}

std::string distributionText(const Distribution& d) {
    switch (d.kind) {
    case Distribution::Kind::Normal:
        return "normal:" + numberText(d.a) + "%";
    case Distribution::Kind::Uniform:
        return "uniform:" + numberText(d.a) + ":" + numberText(d.b);
    case Distribution::Kind::UniformRelative:
        return "uniform:\u00b1" + numberText(d.a) + "%";
    }
    return {};
}

double toleranceUniform(std::uint64_t seed, std::int64_t i, std::uint64_t k) {
    std::uint64_t h = splitMix(seed);
    h = splitMix(h ^ static_cast<std::uint64_t>(i));
    h = splitMix(h ^ k);
    return (double(h >> 11) + 0.5) * 0x1p-53; // strictly inside (0, 1)
}

double toleranceNormal(std::uint64_t seed, std::int64_t i, std::uint64_t k) {
    static const boost::math::normal_distribution<double> standard;
    return boost::math::quantile(standard, toleranceUniform(seed, i, k));
}

void validateTolerance(const Design& design, const ToleranceOptions& options) {
    if (options.samples < 1)
        throw DesignError("--samples",
                          "at least 1 sample is needed, got " + std::to_string(options.samples));
    if (options.shardCount < 1 || options.shardIndex < 0 ||
        options.shardIndex >= options.shardCount)
        throw DesignError("--shard", "expected K/N with 0 <= K < N, got " +
                                         std::to_string(options.shardIndex) + "/" +
                                         std::to_string(options.shardCount));
    if (options.vary.empty())
        throw DesignError("--vary", "at least one parameter must be varied (PATH=DIST)");
    std::set<std::string> seen;
    for (const auto& p : options.vary) {
        if (!seen.insert(p.path).second)
            throw DesignError(p.path, "varied twice");
        // DesignError for a path that names nothing; a count drawn at 1.99 is no design.
        if (describeParameter(design, p.path).wholeNumber)
            throw DesignError(p.path, "takes whole numbers only, so it cannot vary by a "
                                      "tolerance (study each value as a design of its own)");
        const Distribution& d = p.distribution;
        if (d.kind == Distribution::Kind::Uniform &&
            (!std::isfinite(d.a) || !std::isfinite(d.b) || !(d.a < d.b)))
            throw DesignError(p.path, "uniform:LO:HI needs finite LO < HI");
        if (d.kind != Distribution::Kind::Uniform && !(d.a >= 0 && std::isfinite(d.a)))
            throw DesignError(p.path, "the percentage must be a finite number >= 0");
    }
    const std::vector<double> nominal = nominalValues(design, options);
    for (std::size_t k = 0; k < nominal.size(); ++k)
        if (options.vary[k].distribution.kind != Distribution::Kind::Uniform && nominal[k] == 0)
            throw DesignError(options.vary[k].path,
                              "the design value is 0, so a percentage of it varies nothing: use "
                              "uniform:LO:HI");
}

std::vector<double> toleranceValues(const Design& design, const ToleranceOptions& options,
                                    std::int64_t i) {
    return drawValues(options, nominalValues(design, options), i);
}

Design toleranceDesign(const Design& design, const ToleranceOptions& options, std::int64_t i) {
    const std::vector<double> v = toleranceValues(design, options, i);
    Design d = design;
    for (std::size_t k = 0; k < v.size(); ++k)
        setParameter(d, options.vary[k].path, v[k]);
    return d;
}

ToleranceSample evaluateToleranceSample(const Design& design, const ToleranceOptions& options,
                                        std::int64_t i) {
    return evaluate(design, options, nominalValues(design, options), i);
}

ToleranceResult runTolerance(const Design& design, const ToleranceOptions& options,
                             const Progress& progress) {
    validateTolerance(design, options);
    const std::vector<double> nominal = nominalValues(design, options);
    std::vector<std::int64_t> indices;
    for (std::int64_t i = options.shardIndex; i < options.samples; i += options.shardCount)
        indices.push_back(i);

    ToleranceResult r;
    std::vector<std::optional<ToleranceSample>> slots(indices.size());
    std::atomic<std::size_t> next{0};
    std::atomic<bool> stop{false};
    std::mutex progressMutex;
    std::size_t done = 0;
    auto work = [&] {
        for (;;) {
            if (progress.cancelled())
                stop = true;
            if (stop)
                return;
            const std::size_t k = next.fetch_add(1);
            if (k >= indices.size())
                return;
            slots[k] = evaluate(design, options, nominal, indices[k]);
            std::lock_guard lock(progressMutex);
            ++done;
            progress(double(done) / double(indices.size()));
        }
    };
    unsigned n = options.threads > 0 ? unsigned(options.threads)
                                     : std::max(1u, std::thread::hardware_concurrency());
    n = unsigned(std::min<std::size_t>(n, std::max<std::size_t>(1, indices.size())));
    if (n == 1) {
        work();
    } else {
        std::vector<std::jthread> pool;
        for (unsigned t = 0; t < n; ++t)
            pool.emplace_back(work);
    }
    for (auto& s : slots)
        if (s)
            r.samples.push_back(std::move(*s));
    if (stop) {
        r.status = Status::Cancelled;
        r.reason = "cancelled";
    }
    return r;
}

double percentileSorted(const std::vector<double>& sorted, double p) {
    if (sorted.empty())
        return std::numeric_limits<double>::quiet_NaN();
    const double h = (double(sorted.size()) - 1) * p;
    const auto lo = static_cast<std::size_t>(std::floor(h));
    if (lo + 1 >= sorted.size())
        return sorted.back();
    return sorted[lo] + (h - double(lo)) * (sorted[lo + 1] - sorted[lo]);
}

StableFigures stableFigures(const std::vector<ToleranceSample>& samples) {
    StableFigures f;
    for (const ToleranceSample& x : samples) {
        if (x.stable && x.fnHz)
            f.fnHz.push_back(*x.fnHz);
        if (x.stable && x.peakT)
            f.peakT.push_back(*x.peakT);
    }
    return f;
}

ToleranceSummary summarizeTolerance(std::vector<ToleranceSample> samples) {
    std::stable_sort(samples.begin(), samples.end(),
                     [](const auto& a, const auto& b) { return a.index < b.index; });
    ToleranceSummary s;
    s.count = static_cast<std::int64_t>(samples.size());
    std::vector<double> fn, peak;
    bool anyPeak = false;
    for (const auto& x : samples) {
        if (!x.built)
            ++s.failedCount;
        if (!x.stable)
            continue;
        ++s.stableCount;
        if (x.fnHz)
            fn.push_back(*x.fnHz);
        if (x.peakT) {
            peak.push_back(*x.peakT);
            anyPeak = true;
        }
    }
    s.stableFraction = s.count > 0 ? double(s.stableCount) / double(s.count) : 0.0;
    s.fnHz = stats(fn);
    s.peakT = stats(peak);

    // Worst: no stable operating point first, then stable ones missing the key figure, then
    // descending key (peak_t, else fn_hz); ties and groups in index order.
    std::vector<const ToleranceSample*> order;
    for (const auto& x : samples)
        order.push_back(&x);
    auto key = [&](const ToleranceSample& x) { return anyPeak ? x.peakT : x.fnHz; };
    auto rank = [&](const ToleranceSample& x) { return !x.stable ? 0 : !key(x) ? 1 : 2; };
    std::stable_sort(order.begin(), order.end(), [&](const auto* a, const auto* b) {
        const int ra = rank(*a), rb = rank(*b);
        if (ra != rb)
            return ra < rb;
        if (ra == 2 && *key(*a) != *key(*b))
            return *key(*a) > *key(*b);
        return a->index < b->index;
    });
    for (std::size_t k = 0; k < order.size() && k < kWorstCount; ++k)
        s.worst.push_back(order[k]->index);
    return s;
}

} // namespace isolab
