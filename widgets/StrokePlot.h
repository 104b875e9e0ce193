#pragma once
// The stroke under the transmissibility plot: the fundamental amplitude of the relative
// displacement z (base excitation) or of q − q_op (force) against frequency, from the
// harmonic-balance branch (stable solid, unstable dashed) and the time-domain sweep (points),
// with the design's limit (the well's escape or the end of the range) as a line. Does the
// isolator hit its end stops?
#include "analysis/Dynamics.hpp"

#include <QObject>
#include <QPointF>
#include <QString>
#include <QVector>

#include <optional>

class QCustomPlot;
class QCPCurve;
class QCPGraph;
class QCPItemStraightLine;
class QCPItemText;
class QWidget;

namespace isolab {

class StrokePlot : public QObject {
    Q_OBJECT
public:
    enum class Curve { HbStable, HbUnstable, TimeUp, TimeDown };

    explicit StrokePlot(QWidget* parent);
    QCustomPlot* plot() const { return m_plot; }

    /// Display unit of q (factor: display = SI × factor) and whether the excitation is a force.
    void setUnits(double factor, const QString& symbol, bool force);
    /// The stroke the design allows (SI), and what it is ("escape", "end of range").
    void setLimit(std::optional<double> limit, const QString& what);
    /// Redraws from the results (either may be null) and fits the stroke axis.
    void setData(const FrfResult* hb, const FrfResult* time);
    /// The frequency axis follows the transmissibility plot's.
    void setFrequencyRange(double lo, double hi);
    /// A curve as plotted (Hz, display units; NaN between the pieces of a HB curve). Tests.
    QVector<QPointF> curve(Curve c) const;
    /// The limit line's height in display units, if shown.
    std::optional<double> limitShown() const;

private:
    void fit();

    QCustomPlot* m_plot;
    QCPCurve* m_stable;
    QCPCurve* m_unstable;
    QCPGraph* m_up;
    QCPGraph* m_down;
    QCPItemStraightLine* m_limitLine;
    QCPItemText* m_limitText;
    std::optional<double> m_limit;
    QString m_limitWhat, m_symbol = QStringLiteral("mm");
    double m_factor = 1000, m_hi = 0;
    bool m_force = false;
};

} // namespace isolab
