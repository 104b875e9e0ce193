#pragma once
// Everything a design report shows, computed once (SPEC §6): the cheap results, the linear and
// stepped-sine transmissibility and the free response, of the combined design and of its
// original system alone. Pure computation (no widgets): may run on a worker thread.
#include "AnalysisRunner.h"
#include "analysis/Comfort.hpp"
#include "analysis/Optimize.hpp"
#include "analysis/Dynamics.hpp"
#include "analysis/Tolerance.hpp"
#include "numerics/Progress.hpp"

#include <QDateTime>
#include <QString>
#include <QStringList>

#include <optional>

namespace isolab {

/// What the report computes and shows beside the design itself.
struct ReportOptions {
    /// Frequencies of the transmissibility grid (f_min … f_max, log-spaced); 0: the design's
    /// excitation.points. Tests use a small grid (e.g. 40) to stay fast.
    int frfPoints = 0;
    /// Run the stepped-sine (time-domain) transmissibility, up and down.
    bool timeDomain = true;
    /// Wall-clock guard of each time-domain sweep (then its status is "timeout").
    double maxWallSeconds = 300;
    /// Shown in the title block (a path or "example:NAME"); empty: "unsaved design".
    QString fileName;
    /// Shown in the title block; invalid: the current date and time.
    QDateTime date;
    /// An optimisation run in the session: the report gets its section (report/ReportOptimise).
    std::optional<OptimisationRun> optimisation;
    /// A tolerance study run in the session: its section and histograms (report/ReportTolerance).
    std::optional<ToleranceStudy> tolerance;
};

/// One column of the results table: the combined design, or its original system alone.
struct SystemResults {
    CheapResults cheap;       ///< model, curves, statics, fn vs amplitude, fn at excitation
    std::optional<FrfResult> linear;
    std::optional<FrfResult> hb; ///< harmonic balance over f_min … f_max (its own steps)
    std::optional<FrfResult> time;
    std::optional<FreeResponse> free;
    double freeInitial = 0;   ///< initial displacement of the free response (from q_op)
    bool ok() const { return cheap.model.has_value() && cheap.error.isEmpty(); }
};

struct ReportData {
    Design design;            ///< as given ("balance" markers kept)
    ReportOptions options;
    QDateTime date;
    bool hasAdded = false;
    SystemResults combined;
    SystemResults original;   ///< the original system alone ("balance" re-solved)
    std::optional<ComfortResult> comfort; ///< with a random excitation (report/ReportComfort)
    QStringList notes;        ///< analyses that could not be completed, and why
    bool cancelled = false;
};

/// Computes everything the report needs. Never throws; an invalid design gives a ReportData
/// whose combined.cheap.error says why. `progress` covers the whole computation and its
/// cancel flag stops the time-domain sweeps (then `cancelled` is set).
ReportData computeReportData(const Design& design, const ReportOptions& options,
                             const Progress& progress = {});

} // namespace isolab
