#include "StrokePlot.h"

#include "FrfCurves.h"
#include "PlotExport.h"
#include "PlotStyle.h"

#include <qcustomplot.h>

#include <algorithm>
#include <cmath>

namespace isolab {

StrokePlot::StrokePlot(QWidget* parent) : QObject(parent) {
    m_plot = plot::createPlot(parent, QStringLiteral("stroke"), {300, 80});
    m_plot->xAxis->setScaleType(QCPAxis::stLogarithmic);
    m_plot->xAxis->setTicker(QSharedPointer<QCPAxisTickerLog>(new QCPAxisTickerLog));
    m_plot->xAxis->setNumberFormat(QStringLiteral("gb"));
    m_plot->xAxis->setLabel(tr("Frequency (Hz)"));
    m_plot->yAxis->ticker()->setTickCount(3); // a low plot: three labels read, six collide
    m_stable = new QCPCurve(m_plot->xAxis, m_plot->yAxis);
    m_stable->setPen(QPen(plot::totalColor(), 2.0));
    m_unstable = new QCPCurve(m_plot->xAxis, m_plot->yAxis);
    m_unstable->setPen(QPen(plot::totalColor(), 1.4, Qt::DashLine));
    m_up = m_plot->addGraph();
    m_up->setLineStyle(QCPGraph::lsNone);
    m_up->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssTriangle, plot::addedColor(), 4));
    m_down = m_plot->addGraph();
    m_down->setLineStyle(QCPGraph::lsNone);
    m_down->setScatterStyle(
        QCPScatterStyle(QCPScatterStyle::ssTriangleInverted, plot::stableColor(), 4));
    m_limitLine = new QCPItemStraightLine(m_plot);
    m_limitLine->setPen(QPen(plot::unstableColor(), 1.2, Qt::DashDotLine));
    m_limitLine->setVisible(false);
    m_limitText = new QCPItemText(m_plot);
    m_limitText->position->setTypeX(QCPItemPosition::ptAxisRectRatio);
    m_limitText->position->setTypeY(QCPItemPosition::ptPlotCoords);
    // Under its line: the line is often the top of the plot, where text above it is cut.
    m_limitText->setPositionAlignment(Qt::AlignLeft | Qt::AlignTop);
    m_limitText->setColor(plot::unstableColor());
    QFont f = m_limitText->font();
    f.setPointSizeF(8);
    m_limitText->setFont(f);
    m_limitText->setVisible(false);
    PlotExport::installContextMenu(m_plot, QStringLiteral("stroke"));
    setUnits(1000, QStringLiteral("mm"), false);
}

void StrokePlot::setUnits(double factor, const QString& symbol, bool force) {
    m_factor = factor;
    m_symbol = symbol;
    m_force = force;
    // Short: the plot is low. The tooltip says which displacement it is.
    m_plot->yAxis->setLabel(tr("Stroke (%1)").arg(symbol));
    m_plot->setToolTip(force ? tr("Fundamental amplitude of q − q_op against frequency")
                             : tr("Fundamental amplitude of the relative displacement z = q − y "
                                  "against frequency"));
}

void StrokePlot::setLimit(std::optional<double> limit, const QString& what) {
    m_limit = limit && *limit > 0 && std::isfinite(*limit) ? limit : std::nullopt;
    m_limitWhat = what;
}

void StrokePlot::setData(const FrfResult* hb, const FrfResult* time) {
    const double k = m_factor;
    double hi = 0;
    FrfBranch none;
    const FrfBranch& b = hb ? hb->up : none;
    const auto split = frfplot::splitByStability(
        b, [&](std::size_t i) { return i < b.responseAmplitude.size() ? b.responseAmplitude[i] * k : NAN; },
        false);
    frfplot::setPolyline(m_stable, split.stableX, split.stableY);
    frfplot::setPolyline(m_unstable, split.unstableX, split.unstableY);
    for (const auto* ys : {&split.stableY, &split.unstableY})
        for (double v : *ys)
            if (std::isfinite(v))
                hi = std::max(hi, v);
    auto fill = [&](QCPGraph* g, const FrfBranch* br) {
        QVector<double> x, y;
        if (br)
            for (std::size_t i = 0; i < br->frequencyHz.size() && i < br->responseAmplitude.size(); ++i) {
                const double f = br->frequencyHz[i], s = br->responseAmplitude[i] * k;
                if (!(f > 0) || !std::isfinite(s))
                    continue;
                x.push_back(f);
                y.push_back(s);
                hi = std::max(hi, s);
            }
        g->setData(x, y, false);
    };
    fill(m_up, time && time->hasUp ? &time->up : nullptr);
    fill(m_down, time && time->hasDown ? &time->down : nullptr);
    m_hi = hi;
    m_limitLine->setVisible(m_limit.has_value());
    m_limitText->setVisible(m_limit.has_value());
    if (m_limit) {
        const double y = *m_limit * k;
        m_limitLine->point1->setCoords(1, y);
        m_limitLine->point2->setCoords(2, y);
        m_limitText->position->setCoords(0.01, y);
        m_limitText->setText(tr("%1 %2 %3").arg(m_limitWhat).arg(y, 0, 'g', 3).arg(m_symbol));
    }
    fit();
    m_plot->replot(QCustomPlot::rpQueuedReplot);
}

void StrokePlot::setFrequencyRange(double lo, double hi) {
    m_plot->xAxis->setRange(lo, hi);
    m_plot->replot(QCustomPlot::rpQueuedReplot);
}

void StrokePlot::fit() {
    // The limit in view when the stroke comes near it (within 3×), else the stroke alone fills
    // the plot (a 0.1 mm stroke under a 50 mm line would read as nothing).
    double top = m_hi;
    if (m_limit && *m_limit * m_factor < 3 * m_hi)
        top = std::max(top, *m_limit * m_factor);
    m_plot->yAxis->setRange(0, top > 0 ? top * 1.12 : 1);
}

QVector<QPointF> StrokePlot::curve(Curve c) const {
    QVector<QPointF> out;
    if (c == Curve::HbStable || c == Curve::HbUnstable) {
        const QCPCurve* cv = c == Curve::HbStable ? m_stable : m_unstable;
        for (auto it = cv->data()->constBegin(); it != cv->data()->constEnd(); ++it)
            out.push_back({it->key, it->value});
    } else {
        const QCPGraph* g = c == Curve::TimeUp ? m_up : m_down;
        for (auto it = g->data()->constBegin(); it != g->data()->constEnd(); ++it)
            out.push_back({it->key, it->value});
    }
    return out;
}

std::optional<double> StrokePlot::limitShown() const {
    if (!m_limitLine->visible())
        return std::nullopt;
    return m_limitLine->point1->coords().y();
}

} // namespace isolab
