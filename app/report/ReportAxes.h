#pragma once
// The report of a multi-axis project (SPEC §6): a title block with each axis's fn, the 3-D
// summary table first, then every axis with its own design and results tables and figures
// (ReportWriter lays them out). Computation only here: may run on a worker thread.
#include "analysis/AxisSummary.hpp"
#include "report/ReportData.h"
#include "report/ReportTables.h"

#include <vector>

namespace isolab {

/// Everything the report of a multi-axis project shows.
struct MultiAxisReport {
    MultiAxisDesign project;
    std::vector<Axis> axes;       ///< z, x, y order
    std::vector<ReportData> data; ///< one per axis: its effective design's report data
    std::vector<AxisSummary> summary;
    bool cancelled = false;
};

/// Computes the report data of every axis (progress shared between them).
MultiAxisReport computeMultiAxisReport(const MultiAxisDesign& project, const ReportOptions& options,
                                       const Progress& progress);

namespace report {
/// Title, description, fn per axis and the file facts.
QString multiAxisTitleBlock(const MultiAxisReport& r);
/// The 3-D summary: per axis orientation, supported mass, fn, stability, peak T, onset, T at
/// the excitation frequency (f_min).
HtmlTable axesSummaryTable(const MultiAxisReport& r, int section);
/// The heading that opens an axis's part of the report.
QString axisHeading(const MultiAxisReport& r, std::size_t i);
} // namespace report

} // namespace isolab
