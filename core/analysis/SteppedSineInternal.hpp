#pragma once
/// @file SteppedSineInternal.hpp
/// The stepped sine's jumps and summary (SteppedSine.cpp, SteppedSineSummary.cpp); not public
/// API.

#include "analysis/Dynamics.hpp"

#include <string>
#include <vector>

namespace isolab::detail {

/// A jump found by bisection between two sweep points.
struct Jump {
    double hz = 0;
    bool down = false;         ///< T falls across it (in sweep order): off the resonant branch
    double lastOnBranchT = 0;  ///< T just before it, on the branch the sweep came along
    double lastOnBranchHz = 0;
    double lastOnBranchZ = 0, lastOnBranchP2P = 0; ///< stroke and peak-to-peak ratio there
    bool converged = true;
};

/// Inserts the jump's last on-branch point into an ascending branch (unless already there).
void insertPoint(FrfBranch& b, const Jump& j);
/// The branch in ascending frequency.
FrfBranch ascending(FrfBranch b);
/// "1.234 Hz"
std::string hz(double f);
/// Peak and isolation onset from the branches (ascending frequency), with the jumps for a
/// peak that sits on a fold.
void summarize(FrfResult& r, const std::vector<Jump>& jumps);

} // namespace isolab::detail
