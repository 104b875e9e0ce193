#include "ExpensiveRunner.h"

#include "Project.h"
#include "model/Model.hpp"

#include <QElapsedTimer>
#include <QFutureWatcher>
#include <QtConcurrent/QtConcurrentRun>

#include <cmath>

namespace isolab {

namespace {
/// Progress that posts (throttled) fractions to the GUI thread, tagged with the generation.
Progress postingProgress(ExpensiveRunner* runner, quint64 generation,
                         const std::shared_ptr<std::atomic<bool>>& cancel,
                         void (ExpensiveRunner::*signal)(quint64, double)) {
    auto last = std::make_shared<std::atomic<int>>(-1);
    Progress p;
    p.cancel = cancel.get();
    p.report = [runner, generation, last, signal](double f) {
        const int permille = static_cast<int>(std::lround(std::clamp(f, 0.0, 1.0) * 1000));
        if (permille / 5 == last->exchange(permille) / 5)
            return; // throttle: at most one post per 0.5 %
        QMetaObject::invokeMethod(
            runner, [runner, generation, f, signal] { (runner->*signal)(generation, f); },
            Qt::QueuedConnection);
    };
    return p;
}

/// The part of a design the time-domain sweep depends on: names, titles and unknown keys of
/// the file are not physics.
void stripNames(std::vector<ElementData>& list) {
    for (ElementData& e : list) {
        e.name.clear();
        e.extra.clear();
        stripNames(e.children);
    }
}
Design dependsOn(Design d) {
    d.title.clear();
    d.description.clear();
    d.extra.clear();
    stripNames(d.original);
    stripNames(d.added);
    return d;
}
} // namespace

ExpensiveRunner::ExpensiveRunner(Project* project, QObject* parent)
    : QObject(parent), m_project(project) {
    m_debounce.setSingleShot(true);
    m_debounce.setInterval(300);
    connect(&m_debounce, &QTimer::timeout, this, &ExpensiveRunner::start);
    connect(project, &Project::designChanged, this, &ExpensiveRunner::schedule);
}

ExpensiveRunner::~ExpensiveRunner() {
    for (Job& j : m_jobs)
        if (j.cancel)
            j.cancel->store(true);
    for (Job& j : m_jobs)
        if (j.watcher)
            j.watcher->waitForFinished();
}

void ExpensiveRunner::reap() {
    m_jobs.removeIf([](const Job& j) { return j.watcher.isNull() || j.watcher->isFinished(); });
}

void ExpensiveRunner::setTimeDomainEnabled(bool on) {
    m_enabled = on;
    if (on) {
        schedule();
    } else {
        cancel();
        m_debounce.stop();
        invalidate(); // switched on again, it computes afresh
    }
}

void ExpensiveRunner::invalidate() {
    ++m_generation; // whatever is running now is stale
    if (m_cancel)
        m_cancel->store(true);
    m_running = false;
    m_result.reset();
    m_held.reset();
    m_key.reset();
}

void ExpensiveRunner::schedule() {
    if (m_project->isPreviewing()) {
        // Never during a drag: the release commits and schedules again. A finished result is
        // put aside (Esc brings its design back); a running job stops, the drag needs the CPU.
        m_debounce.stop();
        if (m_running)
            invalidate();
        else if (m_result)
            m_held = std::move(m_result);
        emit timeInvalidated(tr("time domain: waiting for the drag to end"));
        return;
    }
    if (m_enabled && m_key && *m_key == dependsOn(m_project->design())) {
        // Nothing the sweep depends on changed (a rename, a cancelled drag): keep it.
        if (m_held)
            m_result = std::move(m_held);
        if (m_result)
            emit timeFinished(m_result);
        return;
    }
    invalidate();
    if (!m_enabled) {
        emit timeInvalidated(tr("time domain off"));
        return;
    }
    emit timeInvalidated(tr("time domain: starting…"));
    m_debounce.start();
}

void ExpensiveRunner::startNow() {
    invalidate();
    m_debounce.stop();
    start();
}

void ExpensiveRunner::cancel() {
    m_debounce.stop();
    if (m_cancel)
        m_cancel->store(true);
}

void ExpensiveRunner::start() {
    if (!m_enabled || m_project->isPreviewing())
        return;
    reap();
    const quint64 gen = m_generation;
    const Design design = m_project->design();
    m_key = dependsOn(design);
    auto flag = std::make_shared<std::atomic<bool>>(false);
    m_cancel = flag;
    m_running = true;
    ++m_jobsStarted;
    const Progress progress = postingProgress(this, gen, flag, &ExpensiveRunner::timeProgress);
    auto* watcher = new QFutureWatcher<TimeFrfRun>(this);
    connect(watcher, &QFutureWatcherBase::finished, this, [this, watcher, gen] {
        watcher->deleteLater();
        if (gen != m_generation)
            return; // a newer design (or a restart) superseded this job
        m_running = false;
        auto run = std::make_shared<TimeFrfRun>(watcher->result());
        m_result = run;
        emit timeFinished(run);
    });
    watcher->setFuture(QtConcurrent::run([design, progress, gen, flag] {
        // `flag` is captured to keep the atomic alive for as long as the job reads it.
        TimeFrfRun out;
        out.generation = gen;
        QElapsedTimer clock;
        clock.start();
        try {
            const Model model = Model::build(design);
            const StaticResult statics = analyzeStatics(model);
            FrfOptions o;
            o.method = FrfMethod::Time;
            o.direction = SweepDirection::Both;
            out.frf = timeFrf(model, statics, o, progress);
        } catch (const std::exception& e) {
            out.frf.status = Status::Invalid;
            out.frf.reason = e.what();
            out.frf.hasUp = false;
        }
        (void)flag;
        out.seconds = static_cast<double>(clock.nsecsElapsed()) * 1e-9;
        return out;
    }));
    m_jobs.push_back({watcher, flag});
    emit timeStarted(gen);
}

// ---- studies ---------------------------------------------------------------------------------

template <class T, class Fn, class Done>
void ExpensiveRunner::launchStudy(Fn fn, Done done) {
    cancelStudy();
    reap();
    const quint64 gen = ++m_studyGeneration;
    auto flag = std::make_shared<std::atomic<bool>>(false);
    m_studyCancel = flag;
    m_studyRunning = true;
    emit studyProgress(0);
    auto* watcher = new QFutureWatcher<T>(this);
    connect(watcher, &QFutureWatcherBase::finished, this, [this, watcher, gen, done] {
        watcher->deleteLater();
        if (gen != m_studyGeneration)
            return;
        m_studyRunning = false;
        emit studyProgress(-1);
        done(watcher->result());
    });
    const auto report = [this, gen](double f) {
        QMetaObject::invokeMethod(
            this, [this, gen, f] {
                if (gen == m_studyGeneration && m_studyRunning)
                    emit studyProgress(f);
            },
            Qt::QueuedConnection);
    };
    Progress progress;
    progress.cancel = flag.get();
    auto last = std::make_shared<std::atomic<int>>(-1);
    progress.report = [report, last](double f) {
        const int pct = static_cast<int>(std::lround(f * 100));
        if (pct != last->exchange(pct))
            report(f);
    };
    watcher->setFuture(QtConcurrent::run([fn, progress, flag] {
        (void)flag; // keeps the atomic alive
        return fn(progress);
    }));
    m_jobs.push_back({watcher, flag});
}

void ExpensiveRunner::cancelStudy() {
    if (m_studyCancel)
        m_studyCancel->store(true);
}

void ExpensiveRunner::runSweep(const QString& path, double from, double to, int steps,
                               bool withFrf) {
    const Design d = m_project->committedDesign();
    const std::string p = path.toStdString();
    launchStudy<SweepResult>(
        [d, p, from, to, steps, withFrf](const Progress& progress) {
            try {
                return sweepParameter(d, p, from, to, steps, withFrf, progress);
            } catch (const std::exception& e) {
                SweepResult r;
                r.param = p;
                r.status = Status::Invalid;
                r.reason = e.what();
                return r;
            }
        },
        [this](const SweepResult& r) { emit sweepFinished(r); });
}

void ExpensiveRunner::runLoadSensitivity(double m1, double m2, int steps) {
    const Design d = m_project->committedDesign();
    launchStudy<LoadSensitivity>(
        [d, m1, m2, steps](const Progress& progress) {
            try {
                return loadSensitivity(d, m1, m2, steps, progress);
            } catch (const std::exception& e) {
                LoadSensitivity r;
                r.status = Status::Invalid;
                r.reason = e.what();
                return r;
            }
        },
        [this](const LoadSensitivity& r) { emit loadFinished(r); });
}

void ExpensiveRunner::runSolve(const QString& path, double targetFnHz) {
    const Design d = m_project->committedDesign();
    const std::string p = path.toStdString();
    launchStudy<SolveResult>(
        [d, p, targetFnHz](const Progress&) {
            try {
                return solveForFn(d, p, targetFnHz);
            } catch (const std::exception& e) {
                SolveResult r;
                r.reason = e.what();
                return r;
            }
        },
        [this, path](const SolveResult& r) { emit solveFinished(path, r); });
}

} // namespace isolab
