#pragma once
// The small cheap-analysis views: force & stiffness against q, and fn against amplitude.
#include "analysis/Period.hpp"
#include "analysis/Statics.hpp"

#include <QWidget>

class QCustomPlot;
class QCPGraph;

namespace isolab {

class AutoRange;

/// Total force F and stiffness K against q (stiffness on the right axis), original dashed.
class ForceStiffnessView : public QWidget {
    Q_OBJECT
public:
    explicit ForceStiffnessView(QWidget* parent = nullptr);
    void setData(const Curves& curves, Coordinate coordinate);
    void clear();
    QCustomPlot* plot() const { return m_plot; }

private:
    QCustomPlot* m_plot;
    QCPGraph* m_force;
    QCPGraph* m_stiffness;
    QCPGraph* m_stiffnessOriginal;
    AutoRange* m_autoRange;
};

/// fn from the period integral against amplitude, with the linear fn as a reference line.
class FnAmplitudeView : public QWidget {
    Q_OBJECT
public:
    explicit FnAmplitudeView(QWidget* parent = nullptr);
    void setData(const FrequencyCurve& curve, std::optional<double> linearFnHz,
                 Coordinate coordinate);
    void clear();
    QCustomPlot* plot() const { return m_plot; }

private:
    QCustomPlot* m_plot;
    QCPGraph* m_fn;
    QCPGraph* m_linear;
    AutoRange* m_autoRange;
};

} // namespace isolab
