#pragma once
// The report's tolerance section (SPEC §6, §1.7), present when a tolerance study was run in the
// session (ReportOptions::tolerance): its set-up (parameters and distributions, samples,
// seed), the stable fraction and the statistics of fn and peak T, the worst samples, and the
// histograms the Studies tab shows.
#include "report/ReportFigures.h"
#include "report/ReportTables.h"

#include <vector>

namespace isolab {
struct ReportData;
} // namespace isolab

namespace isolab::report {

/// The section's table (only call when d.options.tolerance is set).
HtmlTable toleranceTable(const ReportData& d, int section);
/// Appends the fn and peak-T histograms (nothing without a tolerance study).
void appendToleranceFigures(std::vector<Figure>& figures, const ReportData& d, int width,
                            int height);

} // namespace isolab::report
