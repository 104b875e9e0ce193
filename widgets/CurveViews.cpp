#include "CurveViews.h"

#include "AutoRange.h"
#include "PlotStyle.h"
#include "Units.h"

#include <QVBoxLayout>
#include <qcustomplot.h>

namespace isolab {
namespace {
QCustomPlot* makePlot(QWidget* parent) {
    auto* p = new QCustomPlot(parent);
    plot::applyStyle(p);
    auto* lay = new QVBoxLayout(parent);
    lay->setContentsMargins(0, 0, 0, 0);
    lay->addWidget(p);
    parent->setMinimumSize(260, 180);
    return p;
}
QVector<double> scaled(const std::vector<double>& v, double f) {
    QVector<double> out(static_cast<qsizetype>(v.size()));
    for (std::size_t i = 0; i < v.size(); ++i)
        out[static_cast<qsizetype>(i)] = v[i] * f;
    return out;
}
} // namespace

ForceStiffnessView::ForceStiffnessView(QWidget* parent) : QWidget(parent), m_plot(makePlot(this)) {
    m_plot->yAxis2->setVisible(true);
    m_force = m_plot->addGraph(m_plot->xAxis, m_plot->yAxis);
    m_force->setPen(QPen(plot::totalColor(), 2));
    m_force->setName(tr("Force F (total)"));
    m_stiffness = m_plot->addGraph(m_plot->xAxis, m_plot->yAxis2);
    m_stiffness->setPen(QPen(plot::stableColor(), 2));
    m_stiffness->setName(tr("Stiffness K (total)"));
    m_stiffnessOriginal = m_plot->addGraph(m_plot->xAxis, m_plot->yAxis2);
    m_stiffnessOriginal->setPen(QPen(plot::originalColor(), 1.5, Qt::DashLine));
    m_stiffnessOriginal->setName(tr("K original"));
    m_plot->legend->setVisible(true);
    QFont lf = m_plot->legend->font();
    lf.setPointSizeF(8);
    m_plot->legend->setFont(lf);
    // Above the axes: inside, the legend covered the stiffness curve at the range ends.
    plot::legendAbove(m_plot, 2); // two a line: three do not fit the narrow column
    m_autoRange = new AutoRange(m_plot, [this] { m_plot->rescaleAxes(); });
}

void ForceStiffnessView::setData(const Curves& c, Coordinate coordinate) {
    const auto qu = units::forCoordinate(coordinate);
    const auto ku = units::forStiffness(coordinate);
    const auto fu = units::forQuantity(Quantity::Force, coordinate);
    m_plot->xAxis->setLabel(tr("q (%1)").arg(qu.symbol));
    m_plot->yAxis->setLabel(tr("F (%1)").arg(fu.symbol));
    m_plot->yAxis2->setLabel(tr("K (%1)").arg(ku.symbol));
    m_force->setData(scaled(c.total.q, qu.factor), scaled(c.total.F, fu.factor), true);
    m_stiffness->setData(scaled(c.total.q, qu.factor), scaled(c.total.K, ku.factor), true);
    m_stiffnessOriginal->setData(scaled(c.original.q, qu.factor),
                                 scaled(c.original.K, ku.factor), true);
    m_autoRange->dataChanged();
}

void ForceStiffnessView::clear() {
    for (QCPGraph* g : {m_force, m_stiffness, m_stiffnessOriginal})
        g->data()->clear();
    m_plot->replot(QCustomPlot::rpQueuedReplot);
}

FnAmplitudeView::FnAmplitudeView(QWidget* parent) : QWidget(parent), m_plot(makePlot(this)) {
    m_fn = m_plot->addGraph();
    m_fn->setPen(QPen(plot::totalColor(), 2));
    m_fn->setName(tr("fn (period integral)"));
    m_fn->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, 4));
    m_linear = m_plot->addGraph();
    m_linear->setPen(QPen(QColor(120, 120, 120), 1.2, Qt::DashLine));
    m_linear->setName(tr("linear fn"));
    m_plot->yAxis->setLabel(tr("fn (Hz)"));
    m_plot->legend->setVisible(true);
    QFont lf = m_plot->legend->font();
    lf.setPointSizeF(8);
    m_plot->legend->setFont(lf);
    // Above the axes: inside, the rising fn curve ran under it.
    plot::legendAbove(m_plot, 2);
    m_autoRange = new AutoRange(m_plot, [this] {
        m_plot->rescaleAxes();
        QCPRange r = m_plot->yAxis->range();
        m_plot->yAxis->setRange(0.0, std::max(r.upper * 1.1, 1e-6));
        m_plot->xAxis->setRangeLower(0.0);
    });
}

void FnAmplitudeView::setData(const FrequencyCurve& curve, std::optional<double> linearFnHz,
                              Coordinate coordinate) {
    const auto qu = units::forCoordinate(coordinate);
    m_plot->xAxis->setLabel(tr("Amplitude (%1)").arg(qu.symbol));
    QVector<double> x, y;
    for (const auto& p : curve.points) {
        if (p.escapes)
            continue;
        x.push_back(p.amplitude * qu.factor);
        y.push_back(p.fnHz);
    }
    m_fn->setData(x, y, true);
    if (linearFnHz && !x.isEmpty())
        m_linear->setData({0.0, x.back()}, {*linearFnHz, *linearFnHz});
    else
        m_linear->data()->clear();
    m_autoRange->dataChanged();
}

void FnAmplitudeView::clear() {
    m_fn->data()->clear();
    m_linear->data()->clear();
    m_plot->replot(QCustomPlot::rpQueuedReplot);
}

} // namespace isolab
