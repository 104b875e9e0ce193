#pragma once
/// @file Optimize.hpp
/// Design optimisation (SPEC §1.7): bounded parameters named by JSON path, one objective
/// minimised subject to constraints, searched with NLopt (a space-filling set of starts, then
/// COBYLA from the best of them). Every quantity is one the analyses already compute: the
/// statics (fn, well, QZS band), the harmonic-balance branch (peak T, T at F, stroke), the
/// linear comfort figures (SEAT %) and the load sensitivity (fn over a payload-mass range).

#include "analysis/Statics.hpp"
#include "analysis/Status.hpp"
#include "numerics/Progress.hpp"

#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace isolab {

/// A parameter the search may change, within [lo, hi] (SI).
struct OptParameter {
    std::string path; ///< e.g. "added[0].stiffness"
    double lo = 0, hi = 0;
    bool operator==(const OptParameter&) const = default;
};

enum class ObjectiveKind {
    Fn,    ///< linear fn at the operating point, Hz
    PeakT, ///< peak transmissibility over the stable harmonic-balance branch
    TAt,   ///< T at `frequencyHz` on the harmonic-balance branch (the largest stable one)
    Seat,  ///< SEAT % of the linear comfort figures (needs excitation.random)
};

struct ObjectiveSpec {
    ObjectiveKind kind = ObjectiveKind::Fn;
    double frequencyHz = 0; ///< TAt
    bool operator==(const ObjectiveSpec&) const = default;
};

enum class ConstraintKind {
    Stable,       ///< a stable operating point and no second stable equilibrium (not bistable)
    FnMin,        ///< fn >= limit (Hz)
    FnMax,        ///< fn <= limit (Hz)
    WellDepthMin, ///< well depth >= limit (J)
    EscapeMin,    ///< escape amplitude >= limit (q units)
    QzsBandMin,   ///< QZS band half-width >= limit (q units); no band counts as 0
    StrokeMax,    ///< largest response amplitude over the stable HB branch <= limit
    LoadFnMax,    ///< fn <= limit for every payload mass in [massLo, massHi]
};

struct ConstraintSpec {
    ConstraintKind kind = ConstraintKind::Stable;
    double limit = 0;
    double massLo = 0, massHi = 0; ///< LoadFnMax
    bool operator==(const ConstraintSpec&) const = default;
};

/// Bad objective or constraint text; the message says what was expected.
class OptimizeSpecError : public std::invalid_argument {
public:
    using std::invalid_argument::invalid_argument;
};

/// "fn", "peak_t", "t_at:F", "seat". Throws OptimizeSpecError.
ObjectiveSpec parseObjective(const std::string& text);
/// "stable", "fn>=F", "fn<=F", "well_depth>=J", "escape_amplitude>=M", "qzs_band>=M",
/// "stroke<=M", "load:M1..M2:fn<=F". Throws OptimizeSpecError.
ConstraintSpec parseConstraint(const std::string& text);
/// The canonical text of an objective or constraint (parse(toText(x)) == x).
std::string toText(const ObjectiveSpec& o);
std::string toText(const ConstraintSpec& c);
/// The SI unit of the objective's value ("Hz", "", "%").
std::string objectiveUnit(const ObjectiveSpec& o);
/// The SI unit of the constraint's value: "Hz", "J", "m" or "rad" (along q), "" (stable).
std::string constraintUnit(const ConstraintSpec& c, Coordinate coordinate);
/// Whether evaluating needs the harmonic-balance branch (the expensive part).
bool needsHarmonicBalance(const ObjectiveSpec& o, const std::vector<ConstraintSpec>& c);

struct OptimizeProblem {
    std::vector<OptParameter> parameters;
    ObjectiveSpec objective;
    std::vector<ConstraintSpec> constraints;
    int maxEvaluations = 400; ///< over the whole search
    /// Payload masses sampled for a load constraint (equally spaced, both ends included).
    int loadSteps = 11;
    /// A constraint counts as satisfied when it misses by at most this, relative to its limit
    /// (absolute when the limit is 0).
    double constraintTolerance = 1e-8;
    double xTolerance = 1e-11; ///< relative to each parameter's bound width
};

/// Throws DesignError (naming the path) for a path that names no numeric parameter, and
/// OptimizeSpecError for empty or inverted bounds, no parameter, a seat objective on a design
/// without excitation.random, or a load range that is not positive.
void checkProblem(const Design& design, const OptimizeProblem& problem);

/// One constraint evaluated at a design.
struct ConstraintValue {
    std::string text;
    std::optional<double> value; ///< the quantity (Hz, J, m, …); empty where it cannot be had
    double margin = 0;           ///< how far inside (positive) or outside (negative), in its unit
    double violation = 0;        ///< 0 when satisfied, else the miss relative to the limit
    /// −margin relative to the limit (satisfied when at most the tolerance): what the search
    /// sees; positive and growing with the distance from feasibility where it cannot be had.
    double scaled = 0;
    bool satisfied = false;
    std::string note; ///< e.g. "bistable", "no stable operating point"
};

/// The objective and constraints at one design.
struct OptEvaluation {
    bool feasible = false;  ///< built, a stable operating point, every constraint satisfied
    bool evaluated = false; ///< built with a stable operating point (the objective exists)
    std::optional<double> objective;
    std::vector<ConstraintValue> constraints;
    double violation = 0; ///< sum of the constraints' violations (+ 1e3 when not evaluated)
    /// The signed linear frequency (Studies.hpp: negative where unstable), NaN when the design
    /// cannot be built or has no equilibrium.
    double signedFnHz = std::numeric_limits<double>::quiet_NaN();
    std::string reason; ///< why not evaluated
};

/// Evaluates the problem's objective and constraints at `design` as it is.
OptEvaluation evaluateDesign(const Design& design, const OptimizeProblem& problem);

struct OptimizeResult {
    /// Ok, Infeasible (the least-violated point found), NotConverged (the evaluation budget ran
    /// out before the local search met its tolerance), Cancelled, Invalid (bad problem).
    Status status = Status::Ok;
    std::string reason;
    std::vector<double> values; ///< per parameter, SI
    OptEvaluation atOptimum;
    OptEvaluation atStart; ///< the design as given
    int evaluations = 0;
    double seconds = 0;
};

/// Minimises the objective. Evaluations that cannot be built or have no stable operating
/// point are constraint violations (never NaN); the result is the best feasible point, or
/// the least-violated one with Status::Infeasible. Progress reports evaluations / budget.
OptimizeResult optimizeDesign(const Design& design, const OptimizeProblem& problem,
                              const Progress& progress = {});

/// One optimisation as run: the design it started from, the problem and the result (what the
/// GUI keeps for Apply and the report's optimisation section).
struct OptimisationRun {
    Design start;
    OptimizeProblem problem;
    OptimizeResult result;
};

/// `design` with the result's values set at the problem's paths.
Design applyOptimum(const Design& design, const OptimizeProblem& problem,
                    const OptimizeResult& result);

} // namespace isolab
