#include "AnalysisDocks.h"

#include "AnalysisRunner.h"
#include "ExpensiveRunner.h"
#include "FreeResponseView.h"
#include "Project.h"
#include "ResultsPanel.h"
#include "SweepView.h"
#include "TransmissibilityView.h"
#include "Units.h"
#include "model/Model.hpp"

#include <QDockWidget>
#include <qcustomplot.h>
#include <QElapsedTimer>
#include <QLabel>
#include <QMainWindow>
#include <QProgressBar>
#include <QStatusBar>

#include <cmath>

namespace isolab {

namespace {
/// The harmonic-balance step multiplier during a drag (FrfOptions::hbStepScale).
constexpr double kDragHbStepScale = 4;

QString hz(double f) { return QStringLiteral("%1 Hz").arg(f, 0, 'g', 3); }
QString num(double v) { return QString::number(v, 'g', 3); }

std::optional<double> tAt(const FrfBranch& b, double f) {
    for (std::size_t i = 0; i + 1 < b.frequencyHz.size() && i + 1 < b.transmissibility.size(); ++i) {
        const double a = b.frequencyHz[i], c = b.frequencyHz[i + 1];
        if (f < std::min(a, c) || f > std::max(a, c) || !(b.transmissibility[i] > 0) ||
            !(b.transmissibility[i + 1] > 0))
            continue;
        const double s = c != a ? std::log(f / a) / std::log(c / a) : 0;
        return std::exp(std::log(b.transmissibility[i]) +
                        s * std::log(b.transmissibility[i + 1] / b.transmissibility[i]));
    }
    return std::nullopt;
}
} // namespace

AnalysisDocks::AnalysisDocks(QMainWindow* window, Project* project, AnalysisRunner* cheap,
                             ResultsPanel* results)
    : QObject(window), m_window(window), m_project(project), m_results(results) {
    m_runner = new ExpensiveRunner(project, this);

    auto dock = [this](const QString& title, const char* name, QWidget* view) {
        auto* d = new QDockWidget(title, m_window);
        d->setObjectName(QString::fromLatin1(name));
        view->setParent(d);
        d->setWidget(view);
        m_window->addDockWidget(Qt::BottomDockWidgetArea, d);
        m_docks << d;
        return d;
    };
    m_trans = new TransmissibilityView;
    m_free = new FreeResponseView;
    m_sweep = new SweepView;
    QDockWidget* t = dock(tr("Transmissibility"), "TransmissibilityDock", m_trans);
    QDockWidget* f = dock(tr("Free response"), "FreeResponseDock", m_free);
    QDockWidget* s = dock(tr("Studies"), "StudiesDock", m_sweep);
    // The side columns keep the corners: the bottom tabs sit under the potential editor only.
    m_window->setCorner(Qt::BottomLeftCorner, Qt::LeftDockWidgetArea);
    m_window->setCorner(Qt::BottomRightCorner, Qt::RightDockWidgetArea);
    m_window->tabifyDockWidget(t, f);
    m_window->tabifyDockWidget(f, s);
    t->raise();
    // Room for the transmissibility and the stroke under it.
    m_window->resizeDocks({t}, {450}, Qt::Vertical);

    m_statusLabel = new QLabel(m_window);
    m_statusProgress = new QProgressBar(m_window);
    m_statusProgress->setRange(0, 1000);
    m_statusProgress->setMaximumWidth(120);
    m_statusProgress->setMaximumHeight(14);
    m_statusProgress->setTextVisible(false);
    m_statusProgress->setVisible(false);
    m_window->statusBar()->addPermanentWidget(m_statusLabel);
    m_window->statusBar()->addPermanentWidget(m_statusProgress);

    connect(cheap, &AnalysisRunner::cheapReady, this, &AnalysisDocks::onCheap);

    // Transmissibility: excitation edits are undo steps.
    connect(m_trans, &TransmissibilityView::excitationEdited, this,
            [this](const QString& path, double v) {
                QString error;
                if (!m_project->setParameter(path, v, &error)) {
                    m_window->statusBar()->showMessage(tr("Refused: %1").arg(error), 8000);
                    m_trans->setExcitation(m_project->design().excitation,
                                           m_project->design().payload.coordinate);
                }
            });
    connect(m_trans, &TransmissibilityView::pointsEdited, this, [this](int n) {
        Design d = m_project->committedDesign();
        if (d.excitation.points == n)
            return;
        d.excitation.points = n;
        m_project->editDesign(d, tr("Frequency points %1").arg(n));
    });
    connect(m_trans, &TransmissibilityView::harmonicsEdited, this, [this](int n) {
        Design d = m_project->committedDesign();
        if (d.excitation.harmonics == n)
            return;
        d.excitation.harmonics = n;
        m_project->editDesign(d, tr("Harmonics %1").arg(n));
    });
    connect(m_trans, &TransmissibilityView::kindEdited, this, [this](ExcitationKind kind) {
        Design d = m_project->committedDesign();
        if (d.excitation.kind == kind)
            return;
        d.excitation.kind = kind;
        // A force excitation needs an amplitude: the first time, the force that deflects the
        // isolator statically by the base amplitude (F0 = K·Y), so both excitations start with
        // comparable strokes.
        if (kind == ExcitationKind::Force && !(d.excitation.force > 0)) {
            double k = 0;
            if (m_cheap && m_cheap->statics.operatingPoint)
                k = m_cheap->statics.operatingPoint->stiffness;
            d.excitation.force = units::roundSignificant(k > 0 ? k * d.excitation.amplitude : 1.0, 2);
        }
        m_project->editDesign(d, kind == ExcitationKind::Force ? tr("Force excitation")
                                                               : tr("Base excitation"));
    });
    connect(m_trans, &TransmissibilityView::evaluationFrequencyChanged, this, [this] { updateRows(); });
    connect(m_trans, &TransmissibilityView::timeDomainToggled, m_runner,
            &ExpensiveRunner::setTimeDomainEnabled);
    connect(m_trans, &TransmissibilityView::cancelRequested, m_runner, &ExpensiveRunner::cancel);
    connect(m_trans, &TransmissibilityView::restartRequested, m_runner, &ExpensiveRunner::startNow);

    connect(m_runner, &ExpensiveRunner::timeInvalidated, this, [this](const QString& why) {
        m_time.reset();
        m_trans->clearTime(why);
        m_trans->setProgress(-1);
        showStatus({}, -1);
        updateRows();
    });
    connect(m_runner, &ExpensiveRunner::timeStarted, this, [this] {
        m_trans->clearTime(tr("time domain: running…"));
        m_trans->setProgress(0);
        showStatus(tr("Time-domain FRF"), 0);
    });
    connect(m_runner, &ExpensiveRunner::timeProgress, this, [this](quint64 gen, double fraction) {
        if (gen != m_runner->generation() || !m_runner->isRunning())
            return;
        m_trans->setProgress(fraction);
        showStatus(tr("Time-domain FRF %1 %").arg(std::lround(fraction * 100)), fraction);
    });
    connect(m_runner, &ExpensiveRunner::timeFinished, this, &AnalysisDocks::onTime);

    // Free response.
    connect(m_free, &FreeResponseView::initialDisplacementChanged, this, [this] { updateFree(); });

    // Studies.
    connect(m_sweep, &SweepView::sweepRequested, m_runner, &ExpensiveRunner::runSweep);
    connect(m_sweep, &SweepView::loadRequested, m_runner, &ExpensiveRunner::runLoadSensitivity);
    connect(m_sweep, &SweepView::solveRequested, m_runner, &ExpensiveRunner::runSolve);
    connect(m_sweep, &SweepView::cancelRequested, m_runner, &ExpensiveRunner::cancelStudy);
    connect(m_runner, &ExpensiveRunner::studyProgress, m_sweep, &SweepView::setProgress);
    connect(m_runner, &ExpensiveRunner::sweepFinished, m_sweep, &SweepView::setSweep);
    connect(m_runner, &ExpensiveRunner::loadFinished, m_sweep, &SweepView::setLoad);
    connect(m_runner, &ExpensiveRunner::solveFinished, this,
            [this](const QString& path, const SolveResult& r) {
                QString error;
                if (r.ok && !m_project->setParameter(path, r.value, &error)) {
                    SolveResult refused = r;
                    refused.ok = false;
                    refused.reason = tr("the solved value %1 was refused: %2")
                                         .arg(r.value)
                                         .arg(error)
                                         .toStdString();
                    m_sweep->setSolveResult(path, refused);
                    return;
                }
                m_sweep->setSolveResult(path, r);
            });
}

AnalysisDocks::~AnalysisDocks() = default;

void AnalysisDocks::showStatus(const QString& text, double fraction) {
    m_statusLabel->setText(text);
    m_statusProgress->setVisible(fraction >= 0);
    if (fraction >= 0)
        m_statusProgress->setValue(static_cast<int>(std::lround(fraction * 1000)));
}

void AnalysisDocks::onCheap(const std::shared_ptr<const CheapResults>& r) {
    m_cheap = r;
    const Design& d = m_project->design();
    // While a drag previews, every plot draws without antialiasing: that halves the raster
    // cost of a replot, most of a mouse move's time. The release redraws them smooth.
    if (m_project->isPreviewing() != m_roughPlots) {
        m_roughPlots = m_project->isPreviewing();
        for (QCustomPlot* p : m_window->findChildren<QCustomPlot*>())
            p->setNotAntialiasedElements(m_roughPlots ? QCP::aeAll : QCP::aeNone);
    }
    m_trans->setExcitation(d.excitation, d.payload.coordinate);
    m_linear.reset();
    m_hasAdded = r->model && r->model->hasAdded();
    QString reason;
    if (!r->model) {
        reason = r->error;
        m_linearOriginal.reset();
        m_aloneDesign.reset();
    } else {
        FrfOptions o; // linear, the design's grid
        try {
            if (r->statics.operatingPoint)
                m_linear = linearFrf(*r->model, r->statics, o);
            else
                reason = tr("combined: %1").arg(QString::fromStdString(r->statics.operatingPointReason));
            if (r->model->hasAdded()) {
                // The original alone does not change while the added system is dragged.
                Design alone = d;
                alone.added.clear();
                if (alone != m_aloneDesign) {
                    m_aloneDesign.reset();
                    m_linearOriginal.reset();
                    const Model m = Model::build(alone);
                    const StaticResult st = analyzeStatics(m);
                    if (st.operatingPoint)
                        m_linearOriginal = linearFrf(m, st, o);
                    m_aloneDesign = alone; // (not when it threw: its reason is shown again)
                }
            } else {
                m_aloneDesign.reset();
                m_linearOriginal = m_linear;
            }
        } catch (const std::exception& e) {
            reason = QString::fromUtf8(e.what());
            m_linearOriginal.reset();
            m_aloneDesign.reset();
        }
    }
    m_trans->setLinear(m_linearOriginal, m_linear, reason);
    updateHarmonicBalance();
    if (!m_project->isPreviewing())
        m_sweep->setDesign(m_project->committedDesign());
    // Free response: synchronous, but not one of the cheap views that follow a drag (SPEC §5):
    // a 10-period integration of both systems costs more than the rest of a mouse move, so it
    // waits for the release.
    if (m_project->isPreviewing()) {
        m_freeDeferred = true;
    } else {
        m_freeDeferred = false;
        updateFree();
    }
    updateRows();
}

void AnalysisDocks::updateHarmonicBalance() {
    m_hb.reset();
    QString reason;
    std::optional<double> limit;
    QString what;
    const CheapResults* r = m_cheap.get();
    if (r && r->model && r->statics.operatingPoint) {
        QElapsedTimer clock;
        clock.start();
        FrfOptions o;
        o.method = FrfMethod::HarmonicBalance;
        o.harmonics = r->model->design().excitation.harmonics;
        // During a drag a coarser continuation step (the same folds, ~3× fewer points) keeps
        // the nonlinear curve within a frame; the release computes it at the full step.
        if (m_project->isPreviewing())
            o.hbStepScale = kDragHbStepScale;
        try {
            m_hb = harmonicBalanceFrf(*r->model, r->statics, o);
        } catch (const std::exception& e) {
            reason = tr("harmonic balance: %1").arg(QString::fromUtf8(e.what()));
        }
        m_hbMs = static_cast<double>(clock.nsecsElapsed()) * 1e-6;
        // The stroke the design allows: the well's escape, or the end of the range if nearer.
        const Design& d = r->model->design();
        const double q = r->statics.operatingPoint->q;
        const double toEnd = std::min(q - d.range[0], d.range[1] - q);
        limit = toEnd;
        what = tr("end of range");
        if (r->statics.well && r->statics.well->escapeAmplitude > 0 &&
            r->statics.well->escapeAmplitude < toEnd && !r->statics.well->barrierIsRangeEnd) {
            limit = r->statics.well->escapeAmplitude;
            what = tr("escape");
        }
    }
    m_trans->setStrokeLimit(limit, what);
    m_trans->setHarmonicBalance(m_hb, reason);
}

void AnalysisDocks::updateFree() {
    if (!m_cheap || !m_cheap->model || !m_cheap->statics.operatingPoint) {
        m_free->clear(m_cheap && !m_cheap->model ? m_cheap->error
                                                 : tr("no stable operating point"));
        return;
    }
    QElapsedTimer clock;
    clock.start();
    const Model& model = *m_cheap->model;
    const StaticResult& st = m_cheap->statics;
    const Design& d = model.design();
    double initial = m_free->initialDisplacement();
    if (!(initial > 0)) {
        initial = 0.1 * (d.range[1] - d.range[0]) / 2;
        if (st.well && st.well->escapeAmplitude > 0)
            initial = std::min(initial, 0.25 * st.well->escapeAmplitude);
        m_free->setUsedInitial(initial);
    }
    std::optional<FreeResponse> combined, original;
    double qOriginal = 0;
    QString reason;
    try {
        // Computed while the user waits: a step budget (~0.1 s) instead of the core's minute.
        constexpr long kInteractiveSteps = 100'000;
        combined = freeResponse(model, st, initial, 0, 2000, {}, kInteractiveSteps);
        // The same duration for both, so the periods compare on one time axis.
        const double duration = combined->t.empty() ? 0 : combined->t.back();
        if (model.hasAdded()) {
            Design alone = d;
            alone.added.clear();
            const Model m = Model::build(alone);
            const StaticResult so = analyzeStatics(m);
            if (so.operatingPoint) {
                original = freeResponse(m, so, initial, duration, 2000, {}, kInteractiveSteps);
                qOriginal = so.operatingPoint->q;
            } else {
                reason = tr("original alone: %1").arg(QString::fromStdString(so.operatingPointReason));
            }
        }
    } catch (const std::exception& e) {
        reason = QString::fromUtf8(e.what());
    }
    m_free->setData(original, qOriginal, combined, st.operatingPoint->q, d.payload.coordinate, reason);
    m_freeMs = static_cast<double>(clock.nsecsElapsed()) * 1e-6;
}

void AnalysisDocks::onTime(const std::shared_ptr<const TimeFrfRun>& run) {
    m_time = run;
    m_trans->setProgress(-1);
    m_trans->setTime(run->frf);
    showStatus(run->frf.status == Status::Ok
                   ? tr("Time-domain FRF: %1 s").arg(run->seconds, 0, 'f', 1)
                   : tr("Time-domain FRF: %1").arg(QString::fromUtf8(statusSentence(run->frf.status))),
               -1);
    updateRows();
}

void AnalysisDocks::updateRows() {
    if (!m_results)
        return;
    const QString none = QStringLiteral("—");
    // Peak T: linear exact; the harmonic balance's (stable points) and the time domain's beside
    // it. Short values: the panel does not wrap and a long row widens the whole right column.
    QString peak = none, peakHb = none, jumpsHb = none;
    if (m_linear && m_linear->summary.peakTransmissibility)
        peak = tr("%1 at %2").arg(num(*m_linear->summary.peakTransmissibility),
                                  hz(m_linear->summary.peakFrequencyHz.value_or(0)));
    auto jumpText = [&](const FrfSummary& s) {
        if (!s.jumpDownHz && !s.jumpUpHz)
            return tr("none in range");
        return tr("↓ %1, ↑ %2").arg(s.jumpDownHz ? hz(*s.jumpDownHz) : none,
                                   s.jumpUpHz ? hz(*s.jumpUpHz) : none);
    };
    QString stroke = none;
    if (m_hb) {
        const FrfSummary& s = m_hb->summary;
        if (s.peakTransmissibility)
            peakHb = tr("%1 at %2").arg(num(*s.peakTransmissibility), hz(s.peakFrequencyHz.value_or(0)));
        jumpsHb = m_hb->status == Status::Ok || m_hb->status == Status::Unbounded
                      ? jumpText(s)
                      : QString::fromStdString(m_hb->reason.empty() ? statusSentence(m_hb->status)
                                                                    : m_hb->reason);
        // The stroke at the peak: the stable point of the largest T.
        const FrfBranch& b = m_hb->up;
        std::optional<std::size_t> at;
        for (std::size_t i = 0; i < b.transmissibility.size() && i < b.responseAmplitude.size(); ++i)
            if ((i >= b.stable.size() || b.stable[i]) &&
                (!at || b.transmissibility[i] > b.transmissibility[*at]))
                at = i;
        if (at && m_cheap && m_cheap->model)
            stroke = units::format(b.responseAmplitude[*at],
                                   units::forCoordinate(m_cheap->model->design().payload.coordinate), 3);
    }
    QString time;
    if (!m_runner->timeDomainEnabled())
        time = tr("off");
    else if (!m_time)
        time = m_runner->isBusy() ? tr("computing…") : none;
    else if (m_time->frf.status != Status::Ok)
        time = QString::fromStdString(m_time->frf.reason.empty() ? statusSentence(m_time->frf.status)
                                                                 : m_time->frf.reason);
    const bool timeOk = m_time && m_time->frf.status == Status::Ok;
    QString peakTime = timeOk && m_time->frf.summary.peakTransmissibility
                           ? tr("%1 at %2").arg(num(*m_time->frf.summary.peakTransmissibility),
                                                hz(m_time->frf.summary.peakFrequencyHz.value_or(0)))
                           : (time.isEmpty() ? none : time);
    m_results->setExtraRow(QStringLiteral("peakT"), tr("Peak T (linear)"), peak);
    m_results->setExtraRow(QStringLiteral("peakThb"), tr("Peak T (harmonic balance)"), peakHb);
    m_results->setExtraRow(QStringLiteral("peakTtime"), tr("Peak T (time domain)"), peakTime);
    m_results->setExtraRow(QStringLiteral("strokePeak"), tr("Stroke at the peak"), stroke);
    m_results->setExtraRow(QStringLiteral("jumpsHb"), tr("Jumps (harmonic balance)"), jumpsHb);
    m_results->setExtraRow(QStringLiteral("jumps"), tr("Jumps (time domain)"),
                           timeOk ? jumpText(m_time->frf.summary) : (time.isEmpty() ? none : time));

    QString onset = none;
    if (m_linear && m_linear->summary.isolationOnsetHz)
        onset = hz(*m_linear->summary.isolationOnsetHz);
    if (m_linearOriginal && m_linearOriginal->summary.isolationOnsetHz && m_linear && m_hasAdded)
        onset += tr(" (alone %1)").arg(hz(*m_linearOriginal->summary.isolationOnsetHz));
    m_results->setExtraRow(QStringLiteral("onset"), tr("Isolation onset"), onset);

    const double f = m_trans->evaluationFrequency();
    QString tx = none;
    if (m_linear)
        if (auto t = tAt(m_linear->up, f))
            tx = tr("%1 at %2").arg(num(*t), hz(f));
    if (m_linearOriginal && m_linear && m_hasAdded)
        if (auto t = tAt(m_linearOriginal->up, f))
            tx += tr(" (alone %1)").arg(num(*t));
    m_results->setExtraRow(QStringLiteral("tExc"), tr("T at excitation"), tx);
}

} // namespace isolab
