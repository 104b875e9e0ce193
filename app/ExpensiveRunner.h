#pragma once
// Runs the expensive analyses off the GUI thread (QtConcurrent + QFutureWatcher):
//  * the time-domain FRF of the combined system, debounced after the last design change and
//    never during a drag; cancelled (the core's Progress::cancel flag) and restarted when the
//    design changes; a generation counter drops any stale result;
//  * parameter studies on request (sweep, solve, load sensitivity), one at a time.
#include "analysis/Dynamics.hpp"
#include "analysis/Studies.hpp"

#include <QList>
#include <QObject>
#include <QPointer>
#include <QTimer>

#include <atomic>
#include <memory>
#include <optional>

class QFutureWatcherBase;

namespace isolab {

class Project;

struct TimeFrfRun {
    FrfResult frf;
    double seconds = 0;
    quint64 generation = 0;
};

class ExpensiveRunner : public QObject {
    Q_OBJECT
public:
    explicit ExpensiveRunner(Project* project, QObject* parent = nullptr);
    /// Cancels every job and waits for them (a job never outlives its runner).
    ~ExpensiveRunner() override;

    void setDebounceMs(int ms) { m_debounce.setInterval(ms); }
    void setTimeDomainEnabled(bool on);
    bool timeDomainEnabled() const { return m_enabled; }
    /// A time-domain job for the current design is running or scheduled.
    bool isBusy() const { return m_running || m_debounce.isActive(); }
    bool isRunning() const { return m_running; }
    bool isStudyRunning() const { return m_studyRunning; }
    quint64 generation() const { return m_generation; }
    /// The last result for the current design (null when none or stale).
    std::shared_ptr<const TimeFrfRun> timeResult() const { return m_result; }
    /// Jobs started so far (tests).
    int jobsStarted() const { return m_jobsStarted; }

    void runSweep(const QString& path, double from, double to, int steps, bool withFrf);
    void runLoadSensitivity(double m1, double m2, int steps);
    void runSolve(const QString& path, double targetFnHz);

public slots:
    /// The design changed: cancel the running job, restart the debounce.
    void schedule();
    /// Start now with the current design (the Run button); not during a drag.
    void startNow();
    /// Cancel the time-domain job (the Cancel button).
    void cancel();
    void cancelStudy();

signals:
    void timeStarted(quint64 generation);
    void timeProgress(quint64 generation, double fraction);
    /// Final result for the current design, including "cancelled" after cancel().
    void timeFinished(std::shared_ptr<const isolab::TimeFrfRun> run);
    /// The previous result no longer applies (design changed); `why` says what happens next.
    void timeInvalidated(const QString& why);
    void studyProgress(double fraction); ///< negative: idle
    void sweepFinished(const isolab::SweepResult& r);
    void loadFinished(const isolab::LoadSensitivity& r);
    void solveFinished(const QString& path, const isolab::SolveResult& r);

private:
    void start();
    /// Drops the result and abandons the running job (the design it was for is gone).
    void invalidate();
    template <class T, class Fn, class Done>
    void launchStudy(Fn fn, Done done);
    void reap();

    Project* m_project;
    QTimer m_debounce;
    bool m_enabled = true;
    bool m_running = false;
    quint64 m_generation = 0;
    std::shared_ptr<std::atomic<bool>> m_cancel;
    std::shared_ptr<const TimeFrfRun> m_result;
    /// What the running job or m_result was computed from (names and titles stripped): a
    /// design change that leaves it equal (a rename) restarts nothing.
    std::optional<Design> m_key;
    /// The finished result put aside during a drag, shown again when the drag is cancelled.
    std::shared_ptr<const TimeFrfRun> m_held;
    int m_jobsStarted = 0;

    bool m_studyRunning = false;
    quint64 m_studyGeneration = 0;
    std::shared_ptr<std::atomic<bool>> m_studyCancel;

    struct Job {
        QPointer<QFutureWatcherBase> watcher;
        std::shared_ptr<std::atomic<bool>> cancel;
    };
    QList<Job> m_jobs;
};

} // namespace isolab
