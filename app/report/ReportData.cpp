#include "report/ReportData.h"

#include "report/ReportComfort.h"

#include <algorithm>
#include <cmath>

namespace isolab {
namespace {

/// Maps a sub-computation's [0, 1] onto [lo, hi] of the whole, keeping the cancel flag.
Progress slice(const Progress& p, double lo, double hi) {
    Progress s;
    s.cancel = p.cancel;
    if (p.report)
        s.report = [r = p.report, lo, hi](double f) { r(lo + (hi - lo) * std::clamp(f, 0.0, 1.0)); };
    return s;
}

std::vector<double> logGrid(const Design& d, int n) {
    std::vector<double> f;
    if (n < 2)
        return f;
    const double a = std::log(d.excitation.fMin), b = std::log(d.excitation.fMax);
    for (int i = 0; i < n; ++i)
        f.push_back(std::exp(a + (b - a) * i / (n - 1)));
    return f;
}

/// "combined: free response: STATUS (reason)" when a run did not end "ok".
template <class Run>
void noteStatus(QStringList& notes, const QString& who, const QString& what, const Run& r) {
    if (r.status == Status::Ok)
        return;
    notes << QStringLiteral("%1: %2: %3%4")
                 .arg(who, what, QString::fromUtf8(statusSentence(r.status)),
                      r.reason.empty() ? QString()
                                       : QStringLiteral(" (%1)").arg(QString::fromStdString(r.reason)));
}

/// Linear FRF, stepped-sine FRF and free response of one system; notes say what failed.
void dynamics(SystemResults& s, const ReportOptions& o, double initial, double duration,
              const Progress& progress, const QString& who, QStringList& notes) {
    if (!s.ok() || !s.cheap.statics.operatingPoint)
        return;
    const Model& m = *s.cheap.model;
    const StaticResult& st = s.cheap.statics;
    FrfOptions fo;
    fo.frequenciesHz = logGrid(m.design(), o.frfPoints);
    try {
        // The closed form is cheap: plot it on a fine grid (the summary is exact anyway).
        FrfOptions lo = fo;
        lo.method = FrfMethod::Linear;
        const int n = o.frfPoints > 0 ? o.frfPoints : m.design().excitation.points;
        lo.frequenciesHz = logGrid(m.design(), std::max(n, 800));
        s.linear = linearFrf(m, st, lo);
    } catch (const std::exception& e) {
        notes << QStringLiteral("%1: linear transmissibility: %2").arg(who, e.what());
    }
    try {
        FrfOptions ho;
        ho.method = FrfMethod::HarmonicBalance;
        ho.harmonics = m.design().excitation.harmonics;
        s.hb = harmonicBalanceFrf(m, st, ho);
        if (s.hb->status != Status::Unbounded) // unbounded is a finding, shown in the table
            noteStatus(notes, who, QStringLiteral("harmonic balance"), *s.hb);
    } catch (const std::exception& e) {
        notes << QStringLiteral("%1: harmonic balance: %2").arg(who, e.what());
    }
    if (o.timeDomain) {
        try {
            fo.method = FrfMethod::Time;
            fo.direction = SweepDirection::Both;
            fo.maxWallSeconds = o.maxWallSeconds;
            s.time = timeFrf(m, st, fo, slice(progress, 0.0, 0.95));
            noteStatus(notes, who, QStringLiteral("time-domain transmissibility"), *s.time);
        } catch (const std::exception& e) {
            notes << QStringLiteral("%1: time-domain transmissibility: %2").arg(who, e.what());
        }
    }
    if (progress.cancelled())
        return;
    try {
        s.freeInitial = initial;
        s.free = freeResponse(m, st, initial, duration, 2000, slice(progress, 0.95, 1.0));
        noteStatus(notes, who, QStringLiteral("free response"), *s.free);
    } catch (const std::exception& e) {
        notes << QStringLiteral("%1: free response: %2").arg(who, e.what());
    }
    progress(1.0);
}

} // namespace

ReportData computeReportData(const Design& design, const ReportOptions& options,
                             const Progress& progress) {
    ReportData r;
    r.design = design;
    r.options = options;
    r.date = options.date.isValid() ? options.date : QDateTime::currentDateTime();
    r.hasAdded = !design.added.empty();
    progress(0.0);
    r.combined.cheap = computeCheapResults(design);
    if (!r.combined.ok()) {
        r.notes << QStringLiteral("The design is invalid: %1").arg(r.combined.cheap.error);
        progress(1.0);
        return r;
    }
    if (r.hasAdded) {
        Design alone = design;
        alone.added.clear();
        r.original.cheap = computeCheapResults(alone);
    } else {
        r.original.cheap = r.combined.cheap;
    }
    progress(0.03);

    // Free response as `isolab free` starts it: a quarter of the escape amplitude, at most a
    // tenth of the half range; the original system alone over the same time.
    const Design& d = r.combined.cheap.model->design();
    double initial = 0.1 * (d.range[1] - d.range[0]) / 2;
    const auto& well = r.combined.cheap.statics.well;
    if (well && well->escapeAmplitude > 0)
        initial = std::min(initial, 0.25 * well->escapeAmplitude);

    const QString combinedName = r.hasAdded ? QStringLiteral("Combined") : QStringLiteral("Design");
    dynamics(r.combined, options, initial, 0, slice(progress, 0.03, r.hasAdded ? 0.7 : 1.0),
             combinedName, r.notes);
    if (r.hasAdded && !progress.cancelled()) {
        double duration = 0;
        if (r.combined.free && !r.combined.free->t.empty() && std::isfinite(r.combined.free->t.back()))
            duration = r.combined.free->t.back();
        dynamics(r.original, options, initial, duration, slice(progress, 0.7, 1.0),
                 QStringLiteral("Original alone"), r.notes);
    } else if (!r.hasAdded) {
        r.original = r.combined;
    }
    if (!r.combined.cheap.statics.operatingPoint)
        r.notes << QStringLiteral("No stable operating point: %1")
                       .arg(QString::fromStdString(r.combined.cheap.statics.operatingPointReason));
    if (r.hasAdded && !r.original.cheap.statics.operatingPoint && r.original.ok())
        r.notes << QStringLiteral("The original system alone has no stable operating point: %1")
                       .arg(QString::fromStdString(
                           r.original.cheap.statics.operatingPointReason));
    if (!progress.cancelled()) {
        Progress onlyCancel; // the time-domain comfort run is short beside the sweeps
        onlyCancel.cancel = progress.cancel;
        r.comfort = report::computeComfortSection(r.combined, options.timeDomain, onlyCancel);
    }
    r.cancelled = progress.cancelled();
    progress(1.0);
    return r;
}

} // namespace isolab
