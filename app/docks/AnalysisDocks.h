#pragma once
// The analysis views of the workbench, each in its own dock (tabified in the bottom area under
// the potential editor): transmissibility, free response, parameter studies. Wires them to the
// Project (edits as undo steps), the cheap AnalysisRunner (linear FRF, free response), the
// ExpensiveRunner (time-domain FRF, studies), the results panel and the status bar.
#include "analysis/Dynamics.hpp"

#include <QList>
#include <QObject>
#include <QString>

#include <memory>
#include <optional>

class QCustomPlot;
class QDockWidget;
class QLabel;
class QMainWindow;
class QProgressBar;

namespace isolab {

class Project;
class AnalysisRunner;
class ExpensiveRunner;
class ResultsPanel;
class TransmissibilityView;
class FreeResponseView;
class SweepView;
struct CheapResults;
struct TimeFrfRun;

class AnalysisDocks : public QObject {
    Q_OBJECT
public:
    AnalysisDocks(QMainWindow* window, Project* project, AnalysisRunner* cheap,
                  ResultsPanel* results);
    ~AnalysisDocks() override;

    TransmissibilityView* transmissibilityView() const { return m_trans; }
    FreeResponseView* freeResponseView() const { return m_free; }
    SweepView* sweepView() const { return m_sweep; }
    ExpensiveRunner* expensiveRunner() const { return m_runner; }
    QList<QDockWidget*> docks() const { return m_docks; }

    /// The linear FRFs shown (combined, original alone) for tests.
    const std::optional<FrfResult>& linearCombined() const { return m_linear; }
    const std::optional<FrfResult>& linearOriginal() const { return m_linearOriginal; }
    /// Wall time of the last synchronous free-response computation (both systems), ms.
    double freeResponseMs() const { return m_freeMs; }
    /// The harmonic-balance branch shown, and the wall time of its last computation (ms).
    const std::optional<FrfResult>& harmonicBalance() const { return m_hb; }
    double harmonicBalanceMs() const { return m_hbMs; }

private:
    void onCheap(const std::shared_ptr<const CheapResults>& r);
    void onTime(const std::shared_ptr<const TimeFrfRun>& run);
    void updateFree();
    /// The harmonic-balance branch of the combined system: a cheap result, on every change.
    void updateHarmonicBalance();
    void updateRows();
    void showStatus(const QString& text, double fraction);

    QMainWindow* m_window;
    Project* m_project;
    ResultsPanel* m_results;
    ExpensiveRunner* m_runner;
    TransmissibilityView* m_trans;
    FreeResponseView* m_free;
    SweepView* m_sweep;
    QList<QDockWidget*> m_docks;
    QLabel* m_statusLabel;
    QProgressBar* m_statusProgress;

    std::shared_ptr<const CheapResults> m_cheap;
    std::optional<FrfResult> m_linear, m_linearOriginal, m_hb;
    std::optional<Design> m_aloneDesign; ///< the design m_linearOriginal is the original alone of
    bool m_roughPlots = false;           ///< antialiasing off while a drag previews
    double m_hbMs = 0;
    std::shared_ptr<const TimeFrfRun> m_time;
    double m_freeMs = 0;
    bool m_freeDeferred = false;
    bool m_hasAdded = false;
};

} // namespace isolab
