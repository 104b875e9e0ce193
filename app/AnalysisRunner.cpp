#include "AnalysisRunner.h"

#include "Project.h"

#include <algorithm>
#include <cmath>

namespace isolab {

CheapResults computeCheapResults(const Design& design, int curvePoints, int amplitudes) {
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
        r.statics = analyzeStatics(m, r.curves); // reuses the curves for the root scan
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
    auto r = std::make_shared<CheapResults>(computeCheapResults(m_project->design()));
    r->generation = ++m_generation;
    m_cheap = r;
    emit cheapReady(m_cheap);
}

} // namespace isolab
