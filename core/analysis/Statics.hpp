#pragma once
/// @file Statics.hpp
/// Static analysis of a model (SPEC §1.2): curves, equilibria and their stability, the
/// operating point with its linear natural frequency, the potential well, the QZS band and the
/// Duffing (Taylor) coefficients.

#include "analysis/Status.hpp"
#include "model/Model.hpp"

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace isolab {

struct Curve {
    std::vector<double> q, U, F, K;
};
/// U, F, K of the original system (with payload weight), the added system and the total.
struct Curves {
    Curve original, added, total;
};

/// Samples the three potentials at `points` equally spaced q over the design range.
Curves computeCurves(const Model& model, int points = 1001);

struct Equilibrium {
    double q = 0;
    double stiffness = 0; ///< K = U'' of the total potential
    bool stable = false;
    bool neutral = false; ///< |K| below 1e-9 of the stiffness scale
    /// Why it is not simply what K says: indifferent interval, unstable internal node, inflection.
    std::string reason;
    /// For an indifferent equilibrium (F ≡ 0 over an interval): the interval.
    std::optional<std::array<double, 2>> interval;
};

struct OperatingPoint {
    double q = 0;
    double stiffness = 0;
    double inertia = 0;
    double fnHz = 0; ///< √(K/A)/2π; 0 for a quartic (exact QZS) well
};

/// The potential well around the operating point.
struct Well {
    double depthJ = 0;          ///< energy barrier to the nearest saddle or range end
    double escapeAmplitude = 0; ///< largest amplitude (upper turning point − q_op) that stays in
    double barrierQ = 0;        ///< where the barrier is (saddle or range end)
    bool barrierIsRangeEnd = false;
    /// The well's extent: the nearest local maximum of U on each side of the operating point,
    /// or the range end (U is monotone between them and the operating point).
    double leftQ = 0, rightQ = 0;
};

struct QzsBand {
    double lo = 0, hi = 0;
};

/// F(q_op + z) − F(q_op) ≈ k1 z + k2 z² + k3 z³.
struct TaylorCoefficients {
    double k1 = 0, k2 = 0, k3 = 0;
};

/// The stability badge of the results panel.
enum class StabilityClass { Stable, Neutral, Unstable, Bistable };

struct StaticResult {
    std::vector<Equilibrium> equilibria;
    std::optional<OperatingPoint> operatingPoint;
    std::string operatingPointReason; ///< set when operatingPoint is empty
    std::optional<Well> well;
    std::optional<QzsBand> qzsBand;
    std::optional<TaylorCoefficients> taylor;
    StabilityClass stability = StabilityClass::Unstable;
};

/// For an analysis about the operating point: true when there is one; otherwise sets
/// `result.status` to Status::Unstable and `result.reason` to why (the statics' reason).
template <class Result>
bool requireOperatingPoint(const StaticResult& statics, Result& result) {
    if (statics.operatingPoint)
        return true;
    result.status = Status::Unstable;
    result.reason = statics.operatingPointReason.empty() ? "no stable operating point"
                                                         : statics.operatingPointReason;
    return false;
}

/// Everything of SPEC §1.2 that needs no time integration and no period integral.
/// Cheap: meant to run on every mouse move.
StaticResult analyzeStatics(const Model& model);
/// The same, scanning for equilibria on already computed curves (of this model, at least 401
/// points; otherwise it scans afresh): saves the scan when the curves are drawn anyway.
StaticResult analyzeStatics(const Model& model, const Curves& curves);
/// The same, with the operating point taken in the well that holds `follow` (the previous
/// operating point, e.g. while a parameter is dragged): the stable equilibrium not separated
/// from `follow` by a barrier (an unstable equilibrium), the nearest such one; without one, the
/// stable equilibrium nearest `follow`. A drag into bistability then keeps the payload in the
/// well it was in instead of jumping to whichever well is nearer the design's operating point.
StaticResult analyzeStatics(const Model& model, const Curves& curves, std::optional<double> follow);

/// Linear natural frequency of the original system alone (the design with its added system
/// removed, "balance" re-solved), or nullopt with a reason when it has no stable equilibrium.
std::optional<OperatingPoint> originalAlone(const Design& design, std::string* reason = nullptr);

const char* toString(StabilityClass s);

} // namespace isolab
