#pragma once
// The report's comfort & criteria section (SPEC §6), present when the design has a random
// excitation: the ISO 2631-1 figures (linear and time domain), the VC classes, and two figures
// (the spectra and the band velocities against the VC curves) drawn by the GUI's ComfortView.
#include "analysis/Comfort.hpp"
#include "report/ReportFigures.h"
#include "report/ReportTables.h"

#include <optional>
#include <vector>

namespace isolab {
struct ReportData;
struct SystemResults;
} // namespace isolab

namespace isolab::report {

/// The comfort figures of the combined design (the time domain when `timeDomain`); none when
/// the design has no random excitation or no stable operating point. Never throws.
std::optional<ComfortResult> computeComfortSection(const SystemResults& combined, bool timeDomain,
                                                   const Progress& progress);
/// The section's table.
HtmlTable comfortTable(const ReportData& d, int section);
/// Appends the spectra and VC figures (nothing without comfort results).
void appendComfortFigures(std::vector<Figure>& figures, const ReportData& d, int width, int height);

} // namespace isolab::report
