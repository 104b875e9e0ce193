// Design optimisation (SPEC §1.7), part 1: the objective and constraint texts and their
// evaluation at one design, from the quantities the analyses already compute.
#include "analysis/Comfort.hpp"
#include "analysis/Dynamics.hpp"
#include "analysis/Optimize.hpp"
#include "analysis/Studies.hpp"
#include "model/ParamPath.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <sstream>

namespace isolab {
namespace {

std::string fmt(double v) {
    std::ostringstream s;
    s.precision(12);
    s << v;
    return s.str();
}

/// A finite number that is the whole of `text`; throws OptimizeSpecError naming `what`.
double number(const std::string& text, const std::string& what) {
    double v = 0;
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, v);
    if (text.empty() || ec != std::errc() || ptr != end || !std::isfinite(v))
        throw OptimizeSpecError(what + ": expected a number, got \"" + text + "\"");
    return v;
}

bool startsWith(const std::string& s, const std::string& prefix) {
    return s.compare(0, prefix.size(), prefix) == 0;
}

/// Scale of a limit for the relative violation: its size, or 1 (in its unit) for 0.
double scaleOf(double limit) {
    return limit != 0 ? std::abs(limit) : 1.0;
}

/// T at f on the branch: the largest over the stable segments that span f (linear in f).
std::optional<double> transmissibilityAt(const FrfBranch& b, double f) {
    std::optional<double> best;
    const std::size_t n = b.frequencyHz.size();
    for (std::size_t i = 0; i < n; ++i) {
        if (!b.stable[i])
            continue;
        if (std::abs(b.frequencyHz[i] - f) <= 1e-9 * f) // the branch's ends, up to rounding
            best = std::max(best.value_or(0.0), b.transmissibility[i]);
        if (i + 1 >= n || !b.stable[i + 1])
            continue;
        const double f0 = b.frequencyHz[i], f1 = b.frequencyHz[i + 1];
        if ((f - f0) * (f - f1) < 0) {
            const double t =
                b.transmissibility[i] +
                (b.transmissibility[i + 1] - b.transmissibility[i]) * (f - f0) / (f1 - f0);
            best = std::max(best.value_or(0.0), t);
        }
    }
    return best;
}

/// The harmonic-balance branch of the design (its grid, with `extraHz` added when given).
FrfResult hbBranch(const Model& m, const StaticResult& s, std::optional<double> extraHz) {
    FrfOptions o;
    o.method = FrfMethod::HarmonicBalance;
    o.harmonics = m.design().excitation.harmonics;
    o.parallel = false;
    o.maxWallSeconds = 60;
    if (extraHz) {
        o.frequenciesHz = frequencyGrid(m.design());
        o.frequenciesHz.push_back(*extraHz);
        std::sort(o.frequenciesHz.begin(), o.frequenciesHz.end());
    }
    return harmonicBalanceFrf(m, s, o);
}

/// fn at each mass for the design's re-centring mode; nullopt where no stable point.
std::vector<std::optional<double>> loadFns(const Design& d, const ConstraintSpec& c, int steps) {
    const LoadSensitivity ls = loadSensitivity(d, c.massLo, c.massHi, steps);
    std::vector<std::optional<double>> out;
    for (const auto& p : ls.points)
        out.push_back(d.recenter.mode == RecenterMode::Continuous ? p.fnContinuous
                      : d.recenter.mode == RecenterMode::Ratchet  ? p.fnRatchet
                                                                  : p.fnNone);
    return out;
}

/// Fills the constraint from a value and its limit: `atLeast` for >=, else <=.
void judge(ConstraintValue& cv, double value, double limit, bool atLeast, double tol) {
    cv.value = value;
    cv.margin = atLeast ? value - limit : limit - value;
    const double g = -cv.margin / scaleOf(limit);
    cv.scaled = g;
    cv.violation = std::max(0.0, g);
    cv.satisfied = g <= tol;
}

/// The constraint cannot be had at this design: violated by `amount` (relative, > 0).
void unavailable(ConstraintValue& cv, double amount, std::string note) {
    cv.value.reset();
    cv.margin = -std::numeric_limits<double>::infinity();
    cv.violation = amount;
    cv.scaled = amount;
    cv.satisfied = false;
    cv.note = std::move(note);
}

} // namespace

ObjectiveSpec parseObjective(const std::string& text) {
    ObjectiveSpec o;
    if (text == "fn")
        o.kind = ObjectiveKind::Fn;
    else if (text == "peak_t")
        o.kind = ObjectiveKind::PeakT;
    else if (text == "seat")
        o.kind = ObjectiveKind::Seat;
    else if (startsWith(text, "t_at:")) {
        o.kind = ObjectiveKind::TAt;
        o.frequencyHz = number(text.substr(5), "t_at:F");
        if (!(o.frequencyHz > 0))
            throw OptimizeSpecError("t_at:F: the frequency must be positive, got " +
                                    text.substr(5));
    } else
        throw OptimizeSpecError("expected an objective fn, peak_t, t_at:F or seat, got \"" + text +
                                "\"");
    return o;
}

ConstraintSpec parseConstraint(const std::string& text) {
    ConstraintSpec c;
    if (text == "stable")
        return c;
    if (startsWith(text, "load:")) {
        // load:M1..M2:fn<=F
        const std::string rest = text.substr(5);
        const auto dots = rest.find("..");
        const auto colon = rest.find(':', dots == std::string::npos ? 0 : dots);
        if (dots == std::string::npos || colon == std::string::npos ||
            rest.compare(colon + 1, 4, "fn<=") != 0)
            throw OptimizeSpecError("expected load:M1..M2:fn<=F, got \"" + text + "\"");
        c.kind = ConstraintKind::LoadFnMax;
        c.massLo = number(rest.substr(0, dots), "load: M1");
        c.massHi = number(rest.substr(dots + 2, colon - dots - 2), "load: M2");
        c.limit = number(rest.substr(colon + 5), "load: F");
        if (!(c.massLo > 0) || !(c.massHi >= c.massLo))
            throw OptimizeSpecError(
                "load:M1..M2: the masses must be positive with M1 <= M2, got \"" + text + "\"");
        return c;
    }
    struct Row {
        const char* prefix;
        ConstraintKind kind;
    };
    static const Row rows[] = {{"fn>=", ConstraintKind::FnMin},
                               {"fn<=", ConstraintKind::FnMax},
                               {"well_depth>=", ConstraintKind::WellDepthMin},
                               {"escape_amplitude>=", ConstraintKind::EscapeMin},
                               {"qzs_band>=", ConstraintKind::QzsBandMin},
                               {"stroke<=", ConstraintKind::StrokeMax}};
    for (const Row& r : rows)
        if (startsWith(text, r.prefix)) {
            c.kind = r.kind;
            c.limit = number(text.substr(std::string(r.prefix).size()), r.prefix);
            return c;
        }
    throw OptimizeSpecError("expected a constraint stable, fn>=F, fn<=F, well_depth>=J, "
                            "escape_amplitude>=M, qzs_band>=M, stroke<=M or load:M1..M2:fn<=F, "
                            "got \"" +
                            text + "\"");
}

std::string toText(const ObjectiveSpec& o) {
    switch (o.kind) {
    case ObjectiveKind::Fn:
        return "fn";
    case ObjectiveKind::PeakT:
        return "peak_t";
    case ObjectiveKind::TAt:
        return "t_at:" + fmt(o.frequencyHz);
    case ObjectiveKind::Seat:
        return "seat";
    }
    return "fn";
}

std::string toText(const ConstraintSpec& c) {
    switch (c.kind) {
    case ConstraintKind::Stable:
        return "stable";
    case ConstraintKind::FnMin:
        return "fn>=" + fmt(c.limit);
    case ConstraintKind::FnMax:
        return "fn<=" + fmt(c.limit);
    case ConstraintKind::WellDepthMin:
        return "well_depth>=" + fmt(c.limit);
    case ConstraintKind::EscapeMin:
        return "escape_amplitude>=" + fmt(c.limit);
    case ConstraintKind::QzsBandMin:
        return "qzs_band>=" + fmt(c.limit);
    case ConstraintKind::StrokeMax:
        return "stroke<=" + fmt(c.limit);
    case ConstraintKind::LoadFnMax:
        return "load:" + fmt(c.massLo) + ".." + fmt(c.massHi) + ":fn<=" + fmt(c.limit);
    }
    return "stable";
}

std::string objectiveUnit(const ObjectiveSpec& o) {
    return o.kind == ObjectiveKind::Fn ? "Hz" : o.kind == ObjectiveKind::Seat ? "%" : "";
}

std::string constraintUnit(const ConstraintSpec& c, Coordinate coordinate) {
    const std::string q = coordinate == Coordinate::Rotation ? "rad" : "m";
    switch (c.kind) {
    case ConstraintKind::Stable:
        return "";
    case ConstraintKind::FnMin:
    case ConstraintKind::FnMax:
    case ConstraintKind::LoadFnMax:
        return "Hz";
    case ConstraintKind::WellDepthMin:
        return "J";
    case ConstraintKind::EscapeMin:
    case ConstraintKind::QzsBandMin:
    case ConstraintKind::StrokeMax:
        return q;
    }
    return "";
}

bool needsHarmonicBalance(const ObjectiveSpec& o, const std::vector<ConstraintSpec>& cs) {
    if (o.kind == ObjectiveKind::PeakT || o.kind == ObjectiveKind::TAt)
        return true;
    return std::any_of(cs.begin(), cs.end(),
                       [](const ConstraintSpec& c) { return c.kind == ConstraintKind::StrokeMax; });
}

void checkProblem(const Design& design, const OptimizeProblem& p) {
    if (p.parameters.empty())
        throw OptimizeSpecError("no parameter to vary (--vary PATH=LO:HI)");
    for (const auto& par : p.parameters) {
        // Throws DesignError naming the path; COBYLA moves continuously, a count cannot.
        if (describeParameter(design, par.path).wholeNumber)
            throw OptimizeSpecError(par.path + ": takes whole numbers only, so the optimiser "
                                               "cannot vary it (optimise each value in turn)");
        if (!std::isfinite(par.lo) || !std::isfinite(par.hi) || !(par.lo < par.hi))
            throw OptimizeSpecError(par.path + ": the bounds must be finite with LO < HI, got " +
                                    fmt(par.lo) + ":" + fmt(par.hi));
        for (const auto& other : p.parameters)
            if (&other != &par && other.path == par.path)
                throw OptimizeSpecError(par.path + ": varied twice");
    }
    if (p.objective.kind == ObjectiveKind::Seat && !design.excitation.random)
        throw OptimizeSpecError("seat: the design has no random excitation (excitation.random)");
    if (p.maxEvaluations < 1)
        throw OptimizeSpecError("the evaluation budget must be at least 1");
    for (const auto& c : p.constraints)
        if (c.kind == ConstraintKind::LoadFnMax && (!(c.massLo > 0) || !(c.massHi >= c.massLo)))
            throw OptimizeSpecError(toText(c) + ": the masses must be positive with M1 <= M2");
}

OptEvaluation evaluateDesign(const Design& d, const OptimizeProblem& p) {
    OptEvaluation e;
    e.constraints.resize(p.constraints.size());
    for (std::size_t i = 0; i < p.constraints.size(); ++i)
        e.constraints[i].text = toText(p.constraints[i]);
    auto notEvaluated = [&](const std::string& why, double amount) {
        e.reason = why;
        e.violation = 1e3 + amount;
        for (auto& cv : e.constraints)
            unavailable(cv, 1 + amount, why);
        return e;
    };
    try {
        const Model m = Model::build(d);
        const StaticResult s = analyzeStatics(m);
        const double sf = signedFnHz(m, s);
        e.signedFnHz = sf;
        if (!s.operatingPoint) {
            const std::string why = s.operatingPointReason.empty() ? "no stable operating point"
                                                                   : s.operatingPointReason;
            // The stiffness sign, carried by the signed fn, steers the search back.
            notEvaluated(why, std::isfinite(sf) ? std::abs(sf) : 1e3);
            for (std::size_t i = 0; i < p.constraints.size(); ++i)
                if (std::isfinite(sf) && p.constraints[i].kind == ConstraintKind::FnMin) {
                    ConstraintValue& cv = e.constraints[i];
                    judge(cv, sf, p.constraints[i].limit, true, p.constraintTolerance);
                    cv.note = why;
                    cv.satisfied = false;
                    cv.scaled = std::max(cv.scaled, 1e-3);
                    cv.violation = cv.scaled;
                }
            return e;
        }
        const OperatingPoint& op = *s.operatingPoint;
        std::optional<FrfResult> hb;
        if (needsHarmonicBalance(p.objective, p.constraints)) {
            std::optional<double> extra;
            if (p.objective.kind == ObjectiveKind::TAt)
                extra = p.objective.frequencyHz;
            hb = hbBranch(m, s, extra);
            if (!hb->summary.peakTransmissibility)
                return notEvaluated("harmonic balance: " + std::string(statusText(hb->status)) +
                                        (hb->reason.empty() ? "" : ": " + hb->reason),
                                    0);
        }
        // The objective.
        switch (p.objective.kind) {
        case ObjectiveKind::Fn:
            e.objective = op.fnHz;
            break;
        case ObjectiveKind::PeakT:
            e.objective = hb->summary.peakTransmissibility;
            break;
        case ObjectiveKind::TAt:
            e.objective = transmissibilityAt(hb->up, p.objective.frequencyHz);
            if (!e.objective)
                return notEvaluated("no stable harmonic-balance point at " +
                                        fmt(p.objective.frequencyHz) + " Hz",
                                    0);
            break;
        case ObjectiveKind::Seat: {
            const ComfortResult c = linearComfort(m, s, defaultWeighting(d));
            if (c.status != Status::Ok)
                return notEvaluated("comfort: " + c.reason, 0);
            e.objective = c.seatPercent;
            break;
        }
        }
        e.evaluated = true;
        // The constraints.
        const double tol = p.constraintTolerance;
        for (std::size_t i = 0; i < p.constraints.size(); ++i) {
            const ConstraintSpec& c = p.constraints[i];
            ConstraintValue& cv = e.constraints[i];
            switch (c.kind) {
            case ConstraintKind::Stable:
                cv.value = op.fnHz;
                cv.margin = op.fnHz;
                cv.satisfied = s.stability != StabilityClass::Bistable;
                cv.violation = cv.satisfied ? 0 : 0.1;
                cv.scaled = cv.satisfied ? -1 : 0.1;
                cv.note = toString(s.stability);
                break;
            case ConstraintKind::FnMin:
                judge(cv, op.fnHz, c.limit, true, tol);
                break;
            case ConstraintKind::FnMax:
                judge(cv, op.fnHz, c.limit, false, tol);
                break;
            case ConstraintKind::WellDepthMin:
                if (s.well)
                    judge(cv, s.well->depthJ, c.limit, true, tol);
                else
                    unavailable(cv, 1, "no well");
                break;
            case ConstraintKind::EscapeMin:
                if (s.well)
                    judge(cv, s.well->escapeAmplitude, c.limit, true, tol);
                else
                    unavailable(cv, 1, "no well");
                break;
            case ConstraintKind::QzsBandMin:
                judge(cv, s.qzsBand ? 0.5 * (s.qzsBand->hi - s.qzsBand->lo) : 0.0, c.limit, true,
                      tol);
                break;
            case ConstraintKind::StrokeMax: {
                double stroke = 0;
                for (std::size_t k = 0; k < hb->up.responseAmplitude.size(); ++k)
                    if (hb->up.stable[k])
                        stroke = std::max(stroke, hb->up.responseAmplitude[k]);
                judge(cv, stroke, c.limit, false, tol);
                break;
            }
            case ConstraintKind::LoadFnMax: {
                const auto fns = loadFns(d, c, p.loadSteps);
                double worst = 0;
                int missing = 0;
                for (const auto& f : fns) {
                    if (f)
                        worst = std::max(worst, *f);
                    else
                        ++missing;
                }
                if (missing > 0)
                    unavailable(cv, 1 + double(missing) / double(fns.size()),
                                "no stable operating point at " + std::to_string(missing) + " of " +
                                    std::to_string(fns.size()) + " masses");
                else
                    judge(cv, worst, c.limit, false, tol);
                break;
            }
            }
        }
    } catch (const std::exception& ex) {
        return notEvaluated(ex.what(), 0);
    }
    e.violation = 0;
    for (const auto& cv : e.constraints)
        e.violation += cv.violation;
    e.feasible = std::all_of(e.constraints.begin(), e.constraints.end(),
                             [](const ConstraintValue& cv) { return cv.satisfied; });
    return e;
}

} // namespace isolab
