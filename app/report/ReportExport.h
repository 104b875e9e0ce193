#pragma once
// File → Export Report: asks for the PDF's name, computes on a worker thread behind a progress
// dialog (cancellable), writes the PDF on the GUI thread and offers to open it.
#include "analysis/Optimize.hpp"
#include "analysis/Tolerance.hpp"
#include "model/Design.hpp"
#include "model/MultiAxis.hpp"

#include <QString>

class QWidget;

namespace isolab {

/// `suggestedName`: the project's file name (".isolab" becomes ".pdf") or a title; `sourceName`
/// is shown in the report's title block (empty: the suggested name). Returns the PDF written,
/// or an empty string when cancelled or failed (the user has been told why). `optimisation`:
/// the session's last optimisation, `tolerance` its last tolerance study, each reported in its
/// own section. `multiAxis`: a project of several axes reports them all after a 3-D summary
/// (`design` is then unused).
QString exportReportInteractive(QWidget* parent, const Design& design,
                                const QString& suggestedName, const QString& sourceName = {},
                                const std::optional<OptimisationRun>& optimisation = {},
                                const std::optional<ToleranceStudy>& tolerance = {},
                                const std::optional<MultiAxisDesign>& multiAxis = {});

} // namespace isolab
