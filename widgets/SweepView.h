#pragma once
// Parameter studies: fn (with stability, and the linear peak T when asked) against any numeric
// parameter (thesis Fig. 4.9, 7.10); "solve for a target fn"; and load sensitivity, fn against
// payload mass for each recenter mode (thesis ch. 3).
#include "ParameterInfo.h"
#include "analysis/Studies.hpp"
#include "model/Design.hpp"

#include <QWidget>

class QCustomPlot;
class QCPGraph;
class QCPItemStraightLine;
class QCPItemText;
class QCheckBox;
class QComboBox;
class QLabel;
class QPushButton;
class QSpinBox;
class QStackedWidget;

namespace isolab {

class AutoRange;
class ValueSpinBox;

class SweepView : public QWidget {
    Q_OBJECT
public:
    enum class Mode { Parameter = 0, Load = 1 };
    explicit SweepView(QWidget* parent = nullptr);

    /// The current design: parameter list, current values, default ranges.
    void setDesign(const Design& d);
    void setSweep(const SweepResult& r);
    void setLoad(const LoadSensitivity& r);
    void setSolveResult(const QString& path, const SolveResult& r);
    /// A study is running (progress in [0, 1]) or idle (negative).
    void setProgress(double fraction);

    void setMode(Mode m);
    Mode mode() const;
    /// The picked parameter's path ("added[0].stiffness"); the picker shows its name and unit.
    QString parameter() const;
    void setParameter(const QString& path);
    /// Range in SI (the boxes show it in the parameter's display unit).
    void setRange(double from, double to, int steps);
    double rangeFrom() const { return fromSI(); }
    double rangeTo() const { return toSI(); }
    void setTargetFn(double hz);
    void setWithFrf(bool on);
    QString statusText() const;
    QCustomPlot* plot() const { return m_plot; }

public slots:
    void run();
    void solve();

signals:
    void sweepRequested(const QString& path, double from, double to, int steps, bool withFrf);
    void loadRequested(double m1, double m2, int steps);
    void solveRequested(const QString& path, double targetFnHz);
    void cancelRequested();

private:
    void onParameterPicked();
    void markCurrent();
    void fit();
    void showUnits();
    void defaultRangeAroundCurrent();
    double fromSI() const;
    double toSI() const;
    ParameterInfo info(const QString& path) const;

    QComboBox* m_mode;
    QStackedWidget* m_stack;
    QComboBox* m_param;
    ValueSpinBox* m_from;
    ValueSpinBox* m_to;
    QSpinBox* m_steps;
    QCheckBox* m_withFrf;
    ValueSpinBox* m_target;
    QPushButton* m_solve;
    ValueSpinBox* m_m1;
    ValueSpinBox* m_m2;
    QSpinBox* m_loadSteps;
    QPushButton* m_run;
    QPushButton* m_cancel;
    QLabel* m_status;
    QCustomPlot* m_plot;
    QCPGraph* m_fn;
    QCPGraph* m_unstable;
    QCPGraph* m_peakT;
    QCPGraph* m_fnNone;
    QCPGraph* m_fnContinuous;
    QCPGraph* m_fnRatchet;
    QCPItemStraightLine* m_current;
    QCPItemText* m_currentLabel = nullptr;
    AutoRange* m_autoRange = nullptr;
    Design m_design;
    QString m_plotted;          ///< path of the study on the plot
    double m_shownFactor = 1.0; ///< from/to boxes show SI × this
    bool m_hasDesign = false;
    bool m_rangeEdited = false; ///< the user typed a range: keep it
    bool m_updating = false;
};

} // namespace isolab
