#pragma once
// Free response (thesis Fig. 3.8): q(t) − q_op from an initial displacement, the original system
// alone and the combined system, with the measured period and logarithmic decrement of each.
#include "analysis/Dynamics.hpp"

#include <QWidget>

#include <optional>

class QCustomPlot;
class QCPGraph;
class QLabel;

namespace isolab {

class AutoRange;
class ValueSpinBox;

class FreeResponseView : public QWidget {
    Q_OBJECT
public:
    explicit FreeResponseView(QWidget* parent = nullptr);

    /// Responses (SI) about their own operating points; empty: not available (reason shown).
    void setData(const std::optional<FreeResponse>& original, double originalQop,
                 const std::optional<FreeResponse>& combined, double combinedQop,
                 Coordinate coordinate, const QString& reason = {});
    void clear(const QString& reason = {});
    /// Initial displacement asked for (SI); 0 = automatic (a quarter of the escape amplitude).
    double initialDisplacement() const;
    /// Shows the automatic value used (SI) when the box is on "auto".
    void setUsedInitial(double si);
    QString summaryText() const;
    QCustomPlot* plot() const { return m_plot; }

signals:
    void initialDisplacementChanged(double si);

private:
    QCustomPlot* m_plot;
    AutoRange* m_autoRange = nullptr;
    QCPGraph* m_original;
    QCPGraph* m_combined;
    ValueSpinBox* m_initial;
    QLabel* m_summary;
    double m_factor = 1000;
};

} // namespace isolab
