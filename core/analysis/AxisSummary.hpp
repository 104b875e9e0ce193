#pragma once
/// @file AxisSummary.hpp
/// The 3-D summary of a multi-axis project (SPEC §1.6): per axis, the linear natural
/// frequency, stability, peak transmissibility, isolation onset and the transmissibility at the
/// excitation frequency, side by side.

#include "analysis/Statics.hpp"
#include "model/MultiAxis.hpp"

#include <optional>
#include <string>
#include <vector>

namespace isolab {

/// One axis's row of the summary. Everything linear, at the operating point (exact, cheap).
struct AxisSummary {
    Axis axis = Axis::Z;
    double supportedMassKg = 0;
    std::optional<double> fnHz; ///< empty without a stable operating point
    StabilityClass stability = StabilityClass::Unstable;
    std::string reason; ///< why there is no operating point
    std::optional<double> peakFrequencyHz, peakTransmissibility, isolationOnsetHz;
    double excitationHz = 0; ///< see `summaryExcitationHz`
    std::optional<double> transmissibilityAtExcitation;
};

/// The frequency the summary quotes T at: the lowest frequency the design is excited at,
/// `excitation.f_min` (a design has a band f_min … f_max, not one frequency; its low end is
/// where an isolator with a low natural frequency has the least margin).
double summaryExcitationHz(const Design& d);

/// The summary row of one one-DOF design (the effective design of an axis).
AxisSummary summarizeDesign(const Design& d);
/// The summary of every axis of the project, in z, x, y order.
std::vector<AxisSummary> summarizeProject(const MultiAxisDesign& p);

} // namespace isolab
