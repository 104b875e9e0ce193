#include "AnalysisRunner.h"

#include "Project.h"

#include <QUndoStack>

#include <algorithm>
#include <cmath>

namespace isolab {

CheapResults computeCheapResults(const Design& design, int curvePoints, int amplitudes,
                                 std::optional<double> follow) {
    CheapResults r;
    try {
        r.model = Model::build(design);
    } catch (const DesignError& e) {
        r.error = QString::fromStdString(e.what());
        return r;
    } catch (const std::exception& e) {
        r.error = QString::fromStdString(e.what());
        return r;
    }
    try {
        const Model& m = *r.model;
        r.curves = computeCurves(m, curvePoints);
        r.statics = analyzeStatics(m, r.curves, follow); // reuses the curves for the root scan
        if (r.statics.operatingPoint) {
            // 1e-7 is plenty for a plot and keeps a drag fluid; the CLI uses 1e-9.
            r.fnVsAmplitude =
                fnVsAmplitude(m, r.statics, defaultAmplitudes(m, r.statics, amplitudes), 1e-7);
            const double a = design.excitation.amplitude;
            const auto one = fnVsAmplitude(m, r.statics, {a}, 1e-8);
            if (!one.points.empty() && !one.points.front().escapes &&
                std::isfinite(one.points.front().fnHz))
                r.fnAtExcitationHz = one.points.front().fnHz;
        }
        std::string why;
        if (m.hasAdded()) {
            r.originalAlone = originalAlone(m.design(), &why);
            r.originalAloneReason = QString::fromStdString(why);
        } else {
            r.originalAlone = r.statics.operatingPoint;
        }
    } catch (const std::exception& e) {
        r.error = QString::fromStdString(e.what());
    }
    return r;
}

AnalysisRunner::AnalysisRunner(Project* project, QObject* parent)
    : QObject(parent), m_project(project) {
    connect(project, &Project::designChanged, this, &AnalysisRunner::recompute);
}

void AnalysisRunner::recompute() {
    const Design& d = m_project->design();
    // The payload stays in the well it is in while the design is edited (a drag into
    // bistability must not jump to the other well), as long as the frame it is measured in
    // (operating point, range, coordinate) is the same. A freshly opened document (nothing on
    // the undo stack, no drag) takes the well nearest its operating point, as the CLI does.
    // The last operating point is kept through designs that have none (a drag through a range
    // without a stable equilibrium), so the well is found again after it.
    const bool sameFrame = m_lastDesign &&
                           (m_project->isPreviewing() || m_project->undoStack()->count() > 0) &&
                           m_lastDesign->operatingPoint == d.operatingPoint &&
                           m_lastDesign->range == d.range &&
                           m_lastDesign->payload.coordinate == d.payload.coordinate;
    if (!sameFrame)
        m_followQ.reset();
    m_lastDesign = d;
    auto r = std::make_shared<CheapResults>(computeCheapResults(d, 601, 40, m_followQ));
    if (r->statics.operatingPoint)
        m_followQ = r->statics.operatingPoint->q;
    r->generation = ++m_generation;
    m_cheap = r;
    emit cheapReady(m_cheap);
}

} // namespace isolab
