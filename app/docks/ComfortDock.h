#pragma once
// The "Comfort & criteria" dock: the ComfortView wired to the project. The linear figures come
// from the cheap results (so they follow a drag); the time-domain run goes to a worker thread
// (debounced, never during a drag, cancelled and restarted on every change, progress and
// Cancel in the view, a generation counter drops stale results); spectrum edits are undo steps.
#include "analysis/Comfort.hpp"

#include <QList>
#include <QObject>
#include <QPointer>
#include <QTimer>

#include <atomic>
#include <memory>
#include <optional>

class QDockWidget;
class QFutureWatcherBase;
class QMainWindow;

namespace isolab {

class AnalysisRunner;
class ComfortView;
class Project;
struct CheapResults;

class ComfortDock : public QObject {
    Q_OBJECT
public:
    ComfortDock(QMainWindow* window, Project* project, AnalysisRunner* cheap);
    /// Cancels the running job and waits for it.
    ~ComfortDock() override;

    QDockWidget* dock() const { return m_dock; }
    ComfortView* view() const { return m_view; }
    void setDebounceMs(int ms) { m_debounce.setInterval(ms); }
    bool isRunning() const { return m_running; }
    /// The figures shown (tests).
    const std::optional<ComfortResult>& linear() const { return m_linear; }
    const std::optional<ComfortTime>& time() const { return m_time; }
    /// Wall time of the last linear computation, ms.
    double linearMs() const { return m_linearMs; }

private:
    void onCheap(const std::shared_ptr<const CheapResults>& r);
    void updateLinear();
    void schedule();
    void start();
    void cancel();
    void edit(const std::optional<RandomExcitation>& r, const QString& text);
    void importCsv();
    Weighting weighting() const;

    QMainWindow* m_window;
    QPointer<Project> m_project; ///< guarded: a table editor may commit while the window closes
    QDockWidget* m_dock;
    ComfortView* m_view;
    QTimer m_debounce;
    std::shared_ptr<const CheapResults> m_cheap;
    std::optional<ComfortResult> m_linear;
    std::optional<ComfortTime> m_time;
    std::optional<RandomExcitation> m_shownSpectrum;
    std::shared_ptr<std::atomic<bool>> m_cancel;
    quint64 m_generation = 0;
    bool m_running = false;
    bool m_stale = true;
    double m_linearMs = 0;
    bool m_linearStale = false; ///< the linear figures wait for the tab to be shown
    QList<QFutureWatcherBase*> m_jobs; ///< running (the latest) or cancelled, not yet finished
};

} // namespace isolab
