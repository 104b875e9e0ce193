#pragma once
// The Studies tab's Optimise page: parameters picked from the design's numeric paths with their
// bounds, the objective, constraints in a table; Run searches on a worker thread (progress,
// Cancel), the result is shown beside the current design, and Apply sets the optimum as one
// undo step.
#include "analysis/Optimize.hpp"

#include <QPointer>
#include <QWidget>

#include <atomic>
#include <memory>
#include <optional>

class QComboBox;
class QDoubleSpinBox;
class QFutureWatcherBase;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QTableWidget;

namespace isolab {

class Project;

class OptimisePanel : public QWidget {
    Q_OBJECT
public:
    explicit OptimisePanel(Project* project, QWidget* parent = nullptr);
    /// Cancels a running search and waits for it.
    ~OptimisePanel() override;

    bool isRunning() const { return m_watcher != nullptr; }
    /// The last finished run (none before the first).
    const std::optional<OptimisationRun>& lastRun() const { return m_last; }
    /// The problem as the page's controls describe it; throws OptimizeSpecError with the reason.
    OptimizeProblem problem() const;

    // The controls (tests drive them with events).
    QComboBox* parameterCombo() const { return m_paramCombo; }
    QPushButton* addParameterButton() const { return m_addParam; }
    QTableWidget* parameterTable() const { return m_params; }
    QComboBox* objectiveCombo() const { return m_objective; }
    QComboBox* constraintKindCombo() const { return m_constraintKind; }
    QLineEdit* constraintLimitEdit() const { return m_constraintLimit; }
    QPushButton* addConstraintButton() const { return m_addConstraint; }
    QTableWidget* constraintTable() const { return m_constraints; }
    QPushButton* runButton() const { return m_run; }
    QPushButton* cancelButton() const { return m_cancel; }
    QPushButton* applyButton() const { return m_apply; }
    QTableWidget* resultTable() const { return m_result; }
    QLabel* statusLabel() const { return m_status; }

signals:
    /// A run ended (finished, infeasible or cancelled): lastRun() holds it.
    void runFinished();

private:
    void refreshPaths();
    void addParameter(const QString& path);
    void addConstraint();
    void run();
    void cancel();
    void apply();
    void showResult();
    void updateButtons();

    QPointer<Project> m_project;
    QComboBox* m_paramCombo;
    QPushButton* m_addParam;
    QPushButton* m_removeParam;
    QTableWidget* m_params;
    QComboBox* m_objective;
    QDoubleSpinBox* m_objectiveHz;
    QComboBox* m_constraintKind;
    QLineEdit* m_constraintLimit;
    QPushButton* m_addConstraint;
    QPushButton* m_removeConstraint;
    QTableWidget* m_constraints;
    QSpinBox* m_budget;
    QPushButton* m_run;
    QPushButton* m_cancel;
    QPushButton* m_apply;
    QProgressBar* m_progress;
    QLabel* m_status;
    QTableWidget* m_result;
    QFutureWatcherBase* m_watcher = nullptr;
    std::shared_ptr<std::atomic<bool>> m_stop;
    std::optional<OptimisationRun> m_last;
    std::optional<OptimisationRun> m_pending; ///< the running one's start and problem
};

} // namespace isolab
