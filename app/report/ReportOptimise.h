#pragma once
// The report's optimisation section (SPEC §6), present when an optimisation was run in the
// session (ReportOptions::optimisation): the set-up (parameters and bounds, objective,
// constraints, budget) and the result (status, optimum beside the start, the constraints and
// their margins).
#include "report/ReportTables.h"

namespace isolab::report {

/// The section's table; only call it when d.options.optimisation is set.
HtmlTable optimisationTable(const ReportData& d, int section);

} // namespace isolab::report
