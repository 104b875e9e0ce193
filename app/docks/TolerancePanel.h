#pragma once
// The Studies tab's Tolerance page: a Monte Carlo over manufacturing tolerances of the current
// design (SPEC §1.7). A table of varied parameters (path from the design's numeric parameters,
// distribution as `isolab tolerance --vary` writes it), samples, seed, whether the harmonic
// balance runs (peak T); Run works off the GUI thread with progress and Cancel; histograms of
// fn and of peak T with the stable fraction; the worst sample can be opened as a design.
// Self-contained: the window gives it the design (setDesign) and listens to its signals.
#include "analysis/Tolerance.hpp"

#include <QWidget>

#include <atomic>
#include <memory>
#include <optional>
#include <vector>

class QCheckBox;
class QCustomPlot;
class QLabel;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QTableWidget;
template <class T> class QFutureWatcher;

namespace isolab {

class TolerancePanel : public QWidget {
    Q_OBJECT
public:
    explicit TolerancePanel(QWidget* parent = nullptr);
    /// Cancels a running study and waits for it.
    ~TolerancePanel() override;

    /// The design the study samples; the parameter choices follow its numeric parameters.
    void setDesign(const Design& design);
    const Design& design() const { return m_design; }
    /// The set-up the table and fields describe. Throws DesignError naming a bad row.
    ToleranceOptions options() const;
    bool isRunning() const { return m_watcher != nullptr; }
    /// The last finished (or cancelled) study, for the report.
    const std::optional<ToleranceStudy>& lastStudy() const { return m_study; }

    /// Draws a histogram of `values` on `plot` (the panel's and the report's figures).
    static void drawHistogram(QCustomPlot* plot, const std::vector<double>& values,
                              const QString& xLabel);

    // The widgets (tests drive them as a person would).
    QTableWidget* table() const { return m_table; }
    QPushButton* addButton() const { return m_add; }
    QPushButton* runButton() const { return m_run; }
    QPushButton* cancelButton() const { return m_cancel; }
    QPushButton* openWorstButton() const { return m_openWorst; }
    QSpinBox* samplesBox() const { return m_samples; }
    QSpinBox* seedBox() const { return m_seed; }
    QCheckBox* peakBox() const { return m_peak; }
    QLabel* statusLabel() const { return m_status; }
    QCustomPlot* fnPlot() const { return m_fnPlot; }
    QCustomPlot* peakPlot() const { return m_peakPlot; }

signals:
    /// A study ended (finished or cancelled); lastStudy() holds it.
    void studyFinished();
    /// The person asked to open the worst sample: its design and a title for it.
    void openDesignRequested(const isolab::Design& design, const QString& title);

private:
    void addRow(const QString& path = {}, const QString& dist = QStringLiteral("normal:1%"));
    void run();
    void cancel();
    void finish();
    void showStudy();
    void openWorst();
    void updateButtons();

    Design m_design;
    QTableWidget* m_table;
    QPushButton *m_add, *m_remove, *m_run, *m_cancel, *m_openWorst;
    QSpinBox *m_samples, *m_seed;
    QCheckBox* m_peak;
    QProgressBar* m_progress;
    QLabel* m_status;
    QCustomPlot *m_fnPlot, *m_peakPlot;
    QFutureWatcher<ToleranceResult>* m_watcher = nullptr;
    std::shared_ptr<std::atomic<bool>> m_cancelFlag;
    std::shared_ptr<std::atomic<double>> m_fraction;
    ToleranceOptions m_running; ///< the set-up of the running study
    Design m_runningDesign;     ///< the design it samples
    std::optional<ToleranceStudy> m_study;
    Design m_studyDesign; ///< the design of m_study
};

} // namespace isolab
