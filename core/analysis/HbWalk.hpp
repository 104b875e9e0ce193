#pragma once
/// @file HbWalk.hpp
/// One walk along a harmonic-balance branch (HarmonicBalance.cpp; not public API): from the
/// linear solution at one end of the frequency range, in either direction, until the range
/// ends, the walk fails, or the caller's hook stops it.

#include "analysis/HarmonicBalance.hpp"
#include "analysis/HbTracer.hpp"
#include "numerics/Progress.hpp"

#include <chrono>
#include <functional>
#include <string>
#include <vector>

namespace isolab::detail {

/// A fold between the walk's points `before` and `before + 1`, refined: the point there and
/// its tangent in the walk's orientation.
struct FoldSeed {
    Eigen::VectorXd y, t;
    std::size_t before = 0;
};

/// What the walk does with the point it has just converged.
enum class WalkStep { Continue, KeepAndStop, DropAndStop };

struct Walk {
    std::vector<Eigen::VectorXd> y, t; ///< scaled state and unit tangent of every point
    std::vector<HbPoint> points;       ///< everything but arcLength
    std::vector<double> truncation;    ///< HbSystem::truncation of every point
    std::vector<FoldSeed> folds;
    Status status = Status::Ok; ///< Ok, Escaped, NotConverged, Cancelled, Timeout
    std::string reason;
    bool stoppedByHook = false;
};

struct WalkSetup {
    double muStart = 0;  ///< μ of the first point (the linear solution there, corrected)
    int direction = 1;   ///< +1: towards higher frequency first, −1: lower
    const char* startName = "f_min"; ///< for the messages
    double muMin = 0, muMax = 0;
    double dsMax = 1;
    std::chrono::steady_clock::time_point deadline;
    /// After every converged point, with the previous point and both tangents.
    std::function<WalkStep(const Eigen::VectorXd& yPrev, const Eigen::VectorXd& tPrev,
                           const Eigen::VectorXd& y, const Eigen::VectorXd& t)>
        hook;
    /// After every point kept, with its μ.
    std::function<void(double mu)> kept;
};

/// |μ| ≤ 1 + this: stable (an undamped orbit sits on the unit circle).
constexpr double kStableTol = 1e-6;
/// Points of one walk, at most.
constexpr int kMaxPoints = 20000;

Walk walkBranch(const HbSystem& sys, HbTracer& tr, const WalkSetup& setup,
                const Progress& progress);

/// Regula falsi (Illinois) on the arc length s ∈ (0, s1) between (y0, t0) and (y1, t1) for the
/// zero of the tangent's μ component.
FoldSeed refineFold(const HbSystem& sys, HbTracer& tr, const Eigen::VectorXd& y0,
                    const Eigen::VectorXd& t0, double s1, const Eigen::VectorXd& y1,
                    const Eigen::VectorXd& t1);

/// "1.2345 Hz".
std::string hzText(double f);

} // namespace isolab::detail
