#include "docks/ComfortDock.h"

#include "AnalysisRunner.h"
#include "ComfortView.h"
#include "PointsCsv.h"
#include "Project.h"
#include "model/Model.hpp"

#include <QDockWidget>
#include <QElapsedTimer>
#include <QFile>
#include <QFileDialog>
#include <QFutureWatcher>
#include <QMainWindow>
#include <QStatusBar>
#include <QtConcurrent/QtConcurrentRun>

#include <cmath>

namespace isolab {

ComfortDock::ComfortDock(QMainWindow* window, Project* project, AnalysisRunner* cheap)
    : QObject(window), m_window(window), m_project(project) {
    m_dock = new QDockWidget(tr("Comfort and criteria"), window);
    m_dock->setObjectName(QStringLiteral("ComfortDock"));
    m_view = new ComfortView(m_dock);
    m_dock->setWidget(m_view);
    window->addDockWidget(Qt::BottomDockWidgetArea, m_dock);

    m_debounce.setSingleShot(true);
    m_debounce.setInterval(400);
    connect(&m_debounce, &QTimer::timeout, this, &ComfortDock::start);
    connect(cheap, &AnalysisRunner::cheapReady, this, &ComfortDock::onCheap);
    connect(project, &Project::designChanged, this, &ComfortDock::schedule);
    // A hidden tab does not run the time domain; showing it runs what is stale.
    connect(m_dock, &QDockWidget::visibilityChanged, this, [this](bool visible) {
        if (visible && m_linearStale)
            updateLinear();
        if (visible && m_stale && !m_running)
            schedule();
    });
    connect(m_view, &ComfortView::weightingChanged, this, [this] {
        updateLinear();
        schedule();
    });
    connect(m_view, &ComfortView::cancelRequested, this, &ComfortDock::cancel);
    connect(m_view, &ComfortView::runRequested, this, [this] {
        m_debounce.stop();
        start();
    });
    connect(m_view, &ComfortView::spectrumEdited, this, [this](const auto& psd) {
        if (!m_project)
            return;
        std::optional<RandomExcitation> r = m_project->committedDesign().excitation.random;
        if (!r)
            r = RandomExcitation{};
        r->psd = psd;
        r->csvFile.clear(); // the table's points are now the spectrum, kept in the project
        edit(r, tr("Edit floor spectrum"));
    });
    connect(m_view, &ComfortView::spectrumRefused, this, [this](const QString& why) {
        m_view->showEditMessage(tr("Not applied: %1").arg(why));
    });
    connect(m_view, &ComfortView::addSpectrumRequested, this, [this] {
        RandomExcitation r;
        r.psd = {{1, 0.01}, {80, 0.01}};
        edit(r, tr("Add floor spectrum"));
    });
    connect(m_view, &ComfortView::removeSpectrumRequested, this,
            [this] { edit(std::nullopt, tr("Remove floor spectrum")); });
    connect(m_view, &ComfortView::importRequested, this, &ComfortDock::importCsv);
    if (auto r = cheap->cheap())
        onCheap(r);
}

ComfortDock::~ComfortDock() {
    if (m_cancel)
        m_cancel->store(true);
    for (QFutureWatcherBase* w : m_jobs)
        w->waitForFinished(); // each job's progress posts to this object
}

Weighting ComfortDock::weighting() const {
    const auto choice = m_view->weightingChoice();
    return choice ? *choice : defaultWeighting(m_project->design());
}

void ComfortDock::edit(const std::optional<RandomExcitation>& r, const QString& text) {
    if (!m_project)
        return;
    Design d = m_project->committedDesign();
    d.excitation.random = r;
    if (d == m_project->committedDesign())
        return;
    m_project->editDesign(d, text);
}

void ComfortDock::importCsv() {
    const QString path = QFileDialog::getOpenFileName(
        m_window, tr("Import floor spectrum"), {}, tr("CSV files (*.csv *.txt);;All files (*)"));
    if (path.isEmpty())
        return;
    try {
        std::optional<RandomExcitation> r = m_project->committedDesign().excitation.random;
        if (!r)
            r = RandomExcitation{};
        r->psd = ProjectFile::readSpectrumCsv(path); // the reader of a project file's "csv"
        r->csvFile.clear();
        validateRandomExcitation(*r);
        edit(r, tr("Import floor spectrum"));
    } catch (const std::exception& e) {
        m_view->showEditMessage(tr("Not imported: %1").arg(QString::fromUtf8(e.what())));
    }
}

void ComfortDock::onCheap(const std::shared_ptr<const CheapResults>& r) {
    m_cheap = r;
    const auto& spectrum = m_project->design().excitation.random;
    if (spectrum != m_shownSpectrum) {
        m_view->setSpectrum(spectrum);
        m_shownSpectrum = spectrum;
    }
    // A hidden tab waits until it is shown: its spectra and figures cost as much as the rest
    // of a drag's mouse move (15 % of it on driver-seat).
    // (A tab behind another is "visible" to Qt but has no visible region.)
    if (!m_dock->isVisible() || m_dock->visibleRegion().isEmpty()) {
        m_linearStale = true;
        return;
    }
    updateLinear();
}

void ComfortDock::updateLinear() {
    m_linearStale = false;
    m_linear.reset();
    if (!m_cheap || !m_cheap->model) {
        m_view->clearLinear(m_cheap ? tr("Invalid design: %1").arg(m_cheap->error) : QString());
        return;
    }
    QElapsedTimer clock;
    clock.start();
    ComfortResult r = linearComfort(*m_cheap->model, m_cheap->statics, weighting());
    m_linearMs = double(clock.nsecsElapsed()) / 1e6;
    if (r.status != Status::Ok) {
        m_view->clearLinear(r.status == Status::NoRandomExcitation
                                ? tr("No random excitation: add a floor spectrum below, or import "
                                     "one from a CSV file.")
                                : QString::fromStdString(r.reason));
        return;
    }
    m_view->setLinear(r, m_cheap->statics.operatingPoint->fnHz);
    m_linear = std::move(r);
}

void ComfortDock::schedule() {
    ++m_generation; // whatever runs now is stale
    if (m_cancel)
        m_cancel->store(true);
    m_running = false;
    m_time.reset();
    m_stale = true;
    m_view->setProgress(-1);
    if (!m_project->design().excitation.random) {
        m_debounce.stop();
        m_view->setTime(std::nullopt);
        return;
    }
    if (m_project->isPreviewing()) {
        m_debounce.stop();
        m_view->setTime(std::nullopt, tr("Time domain: waiting for the drag to end."));
        return;
    }
    if (!m_dock->isVisible()) {
        m_debounce.stop();
        m_view->setTime(std::nullopt, tr("Time domain: runs when this view is shown."));
        return;
    }
    m_view->setTime(std::nullopt, tr("Time domain: starting…"));
    m_debounce.start();
}

void ComfortDock::cancel() {
    m_debounce.stop();
    if (m_cancel)
        m_cancel->store(true);
}

void ComfortDock::start() {
    if (m_project->isPreviewing() || !m_project->design().excitation.random)
        return;
    if (m_cancel)
        m_cancel->store(true);
    const quint64 gen = ++m_generation;
    const Design design = m_project->design();
    const Weighting w = weighting();
    auto flag = std::make_shared<std::atomic<bool>>(false);
    m_cancel = flag;
    m_running = true;
    m_stale = false;
    m_view->setProgress(0);
    m_view->setTime(std::nullopt, tr("Time domain: running…"));
    Progress progress;
    progress.cancel = flag.get();
    auto last = std::make_shared<std::atomic<int>>(-1);
    progress.report = [this, gen, last](double f) {
        const int permille = int(std::lround(std::clamp(f, 0.0, 1.0) * 1000));
        if (permille / 10 == last->exchange(permille) / 10)
            return; // at most one post per 1 %
        QMetaObject::invokeMethod(
            this,
            [this, gen, f] {
                if (gen == m_generation && m_running)
                    m_view->setProgress(f);
            },
            Qt::QueuedConnection);
    };
    auto* watcher = new QFutureWatcher<std::pair<ComfortTime, double>>(this);
    // Earlier jobs were cancelled: they end soon and are dropped by the generation check.
    m_jobs << watcher;
    connect(watcher, &QFutureWatcherBase::finished, this, [this, watcher, gen] {
        watcher->deleteLater();
        m_jobs.removeAll(watcher);
        if (gen != m_generation)
            return;
        m_running = false;
        m_view->setProgress(-1);
        const auto [t, seconds] = watcher->result();
        m_time = t;
        m_view->setTime(t, t.status == Status::Cancelled
                               ? QString()
                               : tr("computed in %1 s").arg(seconds, 0, 'f', 2));
        if (t.status == Status::Cancelled)
            m_stale = true;
    });
    // `flag` rides along: progress.cancel points into it, and m_cancel is replaced (and the old
    // flag freed) by the next start() while this job may still be running (ASan found it).
    watcher->setFuture(QtConcurrent::run([design, w, progress, flag] {
        QElapsedTimer clock;
        clock.start();
        ComfortTime t;
        try {
            const Model m = Model::build(design);
            t = timeComfort(m, analyzeStatics(m), w, progress);
        } catch (const std::exception& e) {
            t.status = Status::Invalid;
            t.reason = e.what();
        }
        return std::make_pair(t, double(clock.nsecsElapsed()) / 1e9);
    }));
}

} // namespace isolab
