#include "TransmissibilityView.h"

#include "AutoRange.h"
#include "PlotExport.h"
#include "PlotStyle.h"
#include "StrokePlot.h"
#include "Units.h"
#include "ExcitationBar.h"
#include "FrfCurves.h"
#include "ValueSpinBox.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QMouseEvent>
#include <QProgressBar>
#include <QPushButton>
#include <QVBoxLayout>
#include <qcustomplot.h>

#include <algorithm>
#include <cmath>

namespace isolab {

namespace {
double toDb(double t) { return 20.0 * std::log10(t); }

/// T at f by log-log interpolation along a branch (in the branch's own order), nullopt outside.
std::optional<double> interpolate(const FrfBranch& b, double f) {
    const auto& x = b.frequencyHz;
    const auto& y = b.transmissibility;
    const std::size_t n = std::min(x.size(), y.size());
    std::optional<double> best;
    for (std::size_t i = 0; i + 1 < n; ++i) {
        const double lo = std::min(x[i], x[i + 1]), hi = std::max(x[i], x[i + 1]);
        if (f < lo || f > hi || !(y[i] > 0) || !(y[i + 1] > 0) || !(lo > 0))
            continue;
        const double s = hi > lo ? (std::log(f) - std::log(x[i])) / (std::log(x[i + 1]) - std::log(x[i])) : 0;
        return std::exp(std::log(y[i]) + s * (std::log(y[i + 1]) - std::log(y[i])));
    }
    if (n == 1 && std::abs(x[0] - f) <= 1e-9 * f)
        best = y[0];
    return best;
}

QString tText(double t, bool db) {
    QString s = QString::number(t, 'g', 3);
    if (db)
        s += QStringLiteral(" (%1 dB)").arg(toDb(t), 0, 'f', 1);
    return s;
}

/// T at f on every stable piece of a harmonic-balance branch that spans f (several where the
/// response is multivalued), log-log interpolated, in branch order.
QList<double> stableCrossings(const FrfBranch& b, double f) {
    QList<double> out;
    const std::size_t n = std::min(b.frequencyHz.size(), b.transmissibility.size());
    for (std::size_t i = 0; i + 1 < n; ++i) {
        const double x0 = b.frequencyHz[i], x1 = b.frequencyHz[i + 1];
        const double y0 = b.transmissibility[i], y1 = b.transmissibility[i + 1];
        // As drawn (FrfCurves): a segment has the stability of the point it leads to.
        const bool stable = i + 1 >= b.stable.size() || b.stable[i + 1];
        if (!stable || f < std::min(x0, x1) || f >= std::max(x0, x1) || !(y0 > 0) || !(y1 > 0) ||
            !(std::min(x0, x1) > 0))
            continue;
        const double s = std::log(f / x0) / std::log(x1 / x0);
        out << std::exp(std::log(y0) + s * std::log(y1 / y0));
    }
    return out;
}

QLabel* small(const QString& text, QWidget* parent) { return new QLabel(text, parent); }

QCPCurve* makeCurve(QCustomPlot* plot, const QPen& pen, const QString& name) {
    auto* c = new QCPCurve(plot->xAxis, plot->yAxis);
    c->setPen(pen);
    c->setName(name);
    return c;
}

QCPItemStraightLine* makeVertical(QCustomPlot* plot, const QColor& c, Qt::PenStyle style) {
    auto* l = new QCPItemStraightLine(plot);
    l->setPen(QPen(c, 1.2, style));
    for (QCPItemPosition* p : {l->point1, l->point2}) {
        p->setTypeX(QCPItemPosition::ptPlotCoords);
        p->setTypeY(QCPItemPosition::ptAxisRectRatio);
    }
    l->point1->setCoords(1, 0);
    l->point2->setCoords(1, 1);
    l->setVisible(false);
    return l;
}

QCPItemText* makeLabel(QCustomPlot* plot, const QColor& c) {
    auto* t = new QCPItemText(plot);
    t->position->setTypeX(QCPItemPosition::ptPlotCoords);
    t->position->setTypeY(QCPItemPosition::ptAxisRectRatio);
    t->setPositionAlignment(Qt::AlignLeft | Qt::AlignVCenter);
    t->setColor(c);
    t->setBrush(QColor(255, 255, 255, 210));
    t->setPadding(QMargins(3, 1, 3, 1));
    QFont f = t->font();
    f.setPointSizeF(8.5);
    t->setFont(f);
    t->setVisible(false);
    return t;
}

/// Places a vertical marker's label right of its line, or left of it where it would run past
/// the axes ("jump u"); near the bottom it hangs above its point, elsewhere below it.
void placeLabel(QCustomPlot* plot, QCPItemText* text, double fHz, double yFraction) {
    const QMargins pad = text->padding();
    const double width = QFontMetricsF(text->font()).horizontalAdvance(text->text()) + pad.left() +
                         pad.right() + 2;
    const double x = plot->xAxis->coordToPixel(fHz);
    const bool left = x + 4 + width > plot->axisRect()->right();
    const Qt::Alignment v = yFraction > 0.5 ? Qt::AlignBottom : Qt::AlignTop;
    text->setPositionAlignment((left ? Qt::AlignRight : Qt::AlignLeft) | v);
    text->position->setCoords(left ? fHz / 1.03 : fHz * 1.03, yFraction);
}

void setLogX(QCustomPlot* plot) {
    plot->xAxis->setScaleType(QCPAxis::stLogarithmic);
    plot->xAxis->setTicker(QSharedPointer<QCPAxisTickerLog>(new QCPAxisTickerLog));
    plot->xAxis->setNumberFormat(QStringLiteral("gb"));
}
} // namespace


TransmissibilityView::TransmissibilityView(QWidget* parent) : QWidget(parent) {
    auto* lay = new QVBoxLayout(this);
    lay->setContentsMargins(2, 2, 2, 2);
    lay->setSpacing(2);

    m_bar = new ExcitationBar(this);
    lay->addWidget(m_bar);

    m_plot = plot::createPlot(this, QStringLiteral("transmissibility"), {300, 160});
    lay->addWidget(m_plot, 3);
    // The stroke under it, on the same frequency axis: does the isolator hit its end stops?
    m_stroke = new StrokePlot(this);
    lay->addWidget(m_stroke->plot(), 2);

    auto* bottom = new QHBoxLayout;
    // Readout and status wrap instead of being cut ("down 0.048(", "jump u"); Ignored keeps a
    // long line from widening the window.
    m_readout = new QLabel(this);
    m_readout->setObjectName("readout");
    m_readout->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_readout->setMinimumWidth(0);
    m_readout->setWordWrap(true);
    m_readout->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Minimum);
    m_status = new QLabel(this);
    m_status->setObjectName("status");
    m_status->setStyleSheet(QStringLiteral("color: #555"));
    m_status->setWordWrap(true);
    m_status->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Minimum);
    m_evalFreq = new ValueSpinBox(this);
    m_evalFreq->setObjectName("evaluationFrequency");
    m_evalFreq->setRange(1e-4, 1e5);
    m_evalFreq->setSuffix(tr(" Hz"));
    m_evalFreq->setValue(5.0);
    m_evalFreq->setKeyboardTracking(false);
    m_evalFreq->setToolTip(tr("Excitation frequency at which the results panel reads T (a click "
                              "on the plot sets it)"));
    m_restart = new QPushButton(tr("Run"), this);
    m_restart->setToolTip(tr("Run the time-domain sweep again"));
    m_cancel = new QPushButton(tr("Cancel"), this);
    m_cancel->setEnabled(false);
    m_progress = new QProgressBar(this);
    m_progress->setRange(0, 1000);
    m_progress->setMaximumWidth(140);
    m_progress->setTextVisible(true);
    m_progress->setFormat(QStringLiteral("%p %"));
    m_progress->setVisible(false);
    bottom->addWidget(m_restart);
    bottom->addWidget(m_cancel);
    bottom->addWidget(m_progress);
    bottom->addStretch(1);
    bottom->addWidget(small(tr("T at"), this));
    bottom->addWidget(m_evalFreq);
    lay->addLayout(bottom);
    // The readout and the sweep status get a line each: side by side (and beside the buttons)
    // they were clipped at the default window size.
    lay->addWidget(m_readout);
    lay->addWidget(m_status);

    setLogX(m_plot);
    // Labelled although the stroke plot under it repeats it: the report and the exports take
    // this plot alone.
    m_plot->xAxis->setLabel(tr("Frequency (Hz)"));

    m_original = m_plot->addGraph();
    m_original->setName(tr("Original alone (linear)"));
    m_original->setPen(QPen(plot::originalColor(), 1.6));
    m_combined = m_plot->addGraph();
    m_combined->setName(tr("Combined (linear)"));
    m_combined->setPen(QPen(QColor(150, 150, 150), 1.0));
    m_hbStable = makeCurve(m_plot, QPen(plot::totalColor(), 2.2), tr("Combined (harmonic balance)"));
    m_hbUnstable = makeCurve(m_plot, QPen(plot::totalColor(), 1.6, Qt::DashLine), tr("unstable"));
    // The time domain: points over the curve, the check of the harmonic balance.
    m_up = m_plot->addGraph();
    m_up->setName(tr("Time domain up"));
    m_up->setLineStyle(QCPGraph::lsNone);
    // Small and hollow: 200 of them must not hide the curve they check.
    m_up->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssTriangle, plot::addedColor(), 4));
    m_down = m_plot->addGraph();
    m_down->setName(tr("Time domain down"));
    m_down->setLineStyle(QCPGraph::lsNone);
    m_down->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssTriangleInverted, plot::stableColor(), 4));
    m_unity = m_plot->addGraph();
    m_unity->setName(tr("T = 1"));
    m_unity->setPen(QPen(QColor(150, 150, 150), 1, Qt::DashDotLine));
    m_unity->removeFromLegend();

    m_onsetLine = makeVertical(m_plot, QColor(90, 90, 90), Qt::DotLine);
    m_cursorLine = makeVertical(m_plot, QColor(160, 160, 160), Qt::SolidLine);
    m_onsetText = makeLabel(m_plot, QColor(60, 60, 60));

    m_plot->legend->setVisible(true);
    QFont lf = m_plot->legend->font();
    lf.setPointSizeF(8);
    m_plot->legend->setFont(lf);
    m_plot->legend->setIconSize(20, 8);
    // Above the axes in rows: inside, it hid the curves and the "isolation from" label.
    plot::legendAbove(m_plot, 3);
    // The two plots share the frequency axis and its margins, so a frequency is one column.
    auto* group = new QCPMarginGroup(m_plot);
    m_plot->axisRect()->setMarginGroup(QCP::msLeft | QCP::msRight, group);
    m_stroke->plot()->axisRect()->setMarginGroup(QCP::msLeft | QCP::msRight, group);
    connect(m_plot->xAxis, qOverload<const QCPRange&>(&QCPAxis::rangeChanged), this,
            [this](const QCPRange& r) { m_stroke->setFrequencyRange(r.lower, r.upper); });
    m_autoRange = new AutoRange(m_plot, [this] { fit(); });
    PlotExport::installContextMenu(m_plot, QStringLiteral("transmissibility"));
    setDb(false);

    connect(m_plot, &QCustomPlot::mouseMove, this, &TransmissibilityView::onMouseMove);
    connect(m_plot, &QCustomPlot::mousePress, this, &TransmissibilityView::onMousePress);
    connect(m_plot, &QCustomPlot::mouseRelease, this, &TransmissibilityView::onMouseRelease);
    connect(m_bar, &ExcitationBar::dbToggled, this, &TransmissibilityView::setDb);
    connect(m_bar, &ExcitationBar::timeDomainToggled, this, &TransmissibilityView::timeDomainToggled);
    connect(m_bar, &ExcitationBar::valueEdited, this, &TransmissibilityView::excitationEdited);
    connect(m_bar, &ExcitationBar::pointsEdited, this, &TransmissibilityView::pointsEdited);
    connect(m_bar, &ExcitationBar::harmonicsEdited, this, &TransmissibilityView::harmonicsEdited);
    connect(m_bar, &ExcitationBar::kindEdited, this, &TransmissibilityView::kindEdited);
    connect(m_cancel, &QPushButton::clicked, this, &TransmissibilityView::cancelRequested);
    connect(m_restart, &QPushButton::clicked, this, &TransmissibilityView::restartRequested);
    connect(m_evalFreq, &QDoubleSpinBox::valueChanged, this, [this](double f) {
        emit evaluationFrequencyChanged(f);
        m_readout->setText(readoutAt(f));
    });
}

void TransmissibilityView::setExcitation(const Excitation& e, Coordinate coordinate) {
    m_bar->setExcitation(e, coordinate);
    const auto u = units::forCoordinate(coordinate);
    const bool force = e.kind == ExcitationKind::Force;
    const bool changed = force != m_force;
    m_force = force;
    m_stroke->setUnits(u.factor, u.symbol, force);
    if (changed) {
        updateLabels();
        m_autoRange->reset(); // another quantity on the axes: a hand zoom means nothing now
    }
}

void TransmissibilityView::updateLabels() {
    // "|F_T|/F0" does not fit beside a low plot: the tooltip and the manual say it.
    const QString what = m_force ? tr("Force transmissibility") : tr("Transmissibility |X|/|Y|");
    m_plot->yAxis->setLabel(m_db ? tr("%1 (dB)").arg(m_force ? tr("Force transmissibility")
                                                             : tr("Transmissibility"))
                                 : what);
}

void TransmissibilityView::setLinear(const std::optional<FrfResult>& original,
                                     const std::optional<FrfResult>& combined, const QString& reason) {
    m_originalData = original;
    m_combinedData = combined;
    m_linearReason = reason;
    redraw();
}

void TransmissibilityView::setHarmonicBalance(const std::optional<FrfResult>& hb,
                                              const QString& reason) {
    m_hbData = hb;
    m_hbReason = reason;
    redraw();
}

void TransmissibilityView::setStrokeLimit(std::optional<double> limit, const QString& what) {
    m_stroke->setLimit(limit, what);
    m_stroke->setData(m_hbData ? &*m_hbData : nullptr, m_timeData ? &*m_timeData : nullptr);
}

void TransmissibilityView::setTime(const FrfResult& r) {
    m_timeData = r;
    m_timeMessage.clear();
    redraw();
}

void TransmissibilityView::clearTime(const QString& message) {
    m_timeData.reset();
    m_timeMessage = message;
    redraw();
}

void TransmissibilityView::setProgress(double fraction) {
    const bool busy = fraction >= 0;
    m_progress->setVisible(busy);
    m_cancel->setEnabled(busy);
    if (busy)
        m_progress->setValue(static_cast<int>(std::lround(std::clamp(fraction, 0.0, 1.0) * 1000)));
}

void TransmissibilityView::setDb(bool db) {
    m_db = db;
    m_bar->setDb(db);
    if (db) {
        m_plot->yAxis->setScaleType(QCPAxis::stLinear);
        m_plot->yAxis->setTicker(QSharedPointer<QCPAxisTicker>(new QCPAxisTicker));
        m_plot->yAxis->setNumberFormat(QStringLiteral("g"));
    } else {
        m_plot->yAxis->setScaleType(QCPAxis::stLogarithmic);
        m_plot->yAxis->setTicker(QSharedPointer<QCPAxisTickerLog>(new QCPAxisTickerLog));
        m_plot->yAxis->setNumberFormat(QStringLiteral("gb"));
    }
    updateLabels();
    if (m_autoRange)
        m_autoRange->reset(); // the y-axis changed units: a hand zoom means nothing now
    if (m_original)
        redraw();
}

bool TransmissibilityView::timeDomainEnabled() const { return m_bar->timeDomainEnabled(); }
double TransmissibilityView::evaluationFrequency() const { return m_evalFreq->value(); }

namespace {
QVector<QPointF> pointsOf(const FrfBranch* b) {
    QVector<QPointF> out;
    if (b)
        for (std::size_t i = 0; i < b->frequencyHz.size() && i < b->transmissibility.size(); ++i)
            out.push_back({b->frequencyHz[i], b->transmissibility[i]});
    return out;
}
QVector<QPointF> curvePoints(const QCPCurve* c) {
    QVector<QPointF> out;
    for (auto it = c->data()->constBegin(); it != c->data()->constEnd(); ++it)
        out.push_back({it->key, it->value});
    return out;
}
} // namespace

QVector<QPointF> TransmissibilityView::series(Series s) const {
    switch (s) {
    case Series::OriginalLinear: return pointsOf(m_originalData ? &m_originalData->up : nullptr);
    case Series::CombinedLinear: return pointsOf(m_combinedData ? &m_combinedData->up : nullptr);
    case Series::TimeUp:
        return pointsOf(m_timeData && m_timeData->hasUp ? &m_timeData->up : nullptr);
    case Series::TimeDown:
        return pointsOf(m_timeData && m_timeData->hasDown ? &m_timeData->down : nullptr);
    case Series::Hb: return pointsOf(m_hbData ? &m_hbData->up : nullptr);
    case Series::HbStable: {
        auto p = curvePoints(m_hbStable);
        if (m_db)
            for (QPointF& q : p)
                q.setY(std::pow(10.0, q.y() / 20));
        return p;
    }
    case Series::HbUnstable: {
        auto p = curvePoints(m_hbUnstable);
        if (m_db)
            for (QPointF& q : p)
                q.setY(std::pow(10.0, q.y() / 20));
        return p;
    }
    }
    return {};
}

void TransmissibilityView::redraw() {
    double fLo = 0, fHi = 0, tLo = 0, tHi = 0;
    bool any = false;
    auto extend = [&](double f, double t) {
        if (!any) {
            fLo = fHi = f;
            tLo = tHi = t;
            any = true;
        }
        fLo = std::min(fLo, f);
        fHi = std::max(fHi, f);
        tLo = std::min(tLo, t);
        tHi = std::max(tHi, t);
    };
    auto fill = [&](QCPGraph* g, const FrfBranch* b) {
        QVector<double> x, y;
        if (b)
            for (std::size_t i = 0; i < b->frequencyHz.size() && i < b->transmissibility.size(); ++i) {
                const double f = b->frequencyHz[i], t = b->transmissibility[i];
                if (!(f > 0) || !(t > 0) || !std::isfinite(t))
                    continue;
                x.push_back(f);
                y.push_back(m_db ? toDb(t) : t);
                extend(f, t);
            }
        // Sorted by frequency: the down sweep is stored from high to low.
        g->setData(x, y, false);
    };
    fill(m_original, m_originalData ? &m_originalData->up : nullptr);
    fill(m_combined, m_combinedData ? &m_combinedData->up : nullptr);
    fill(m_up, m_timeData && m_timeData->hasUp ? &m_timeData->up : nullptr);
    fill(m_down, m_timeData && m_timeData->hasDown ? &m_timeData->down : nullptr);

    FrfBranch none;
    const FrfBranch& hb = m_hbData ? m_hbData->up : none;
    const auto split = frfplot::splitByStability(
        hb, [&](std::size_t i) { return i < hb.transmissibility.size() ? hb.transmissibility[i] : NAN; },
        true);
    auto db = [this](QVector<double> y) {
        if (m_db)
            for (double& v : y)
                v = toDb(v); // NaN stays NaN: the gaps
        return y;
    };
    frfplot::setPolyline(m_hbStable, split.stableX, db(split.stableY));
    frfplot::setPolyline(m_hbUnstable, split.unstableX, db(split.unstableY));
    for (std::size_t i = 0; i < hb.frequencyHz.size() && i < hb.transmissibility.size(); ++i)
        if (hb.frequencyHz[i] > 0 && hb.transmissibility[i] > 0 && std::isfinite(hb.transmissibility[i]))
            extend(hb.frequencyHz[i], hb.transmissibility[i]);
    // "unstable" in the legend only when there is an unstable part.
    if (split.unstableX.isEmpty())
        m_hbUnstable->removeFromLegend();
    else
        m_hbUnstable->addToLegend();

    m_hasData = any;
    if (any) {
        const double one = m_db ? 0.0 : 1.0;
        m_unity->setData({fLo, fHi}, {one, one});
        m_fLo = fLo;
        m_fHi = fHi;
        m_tLo = tLo;
        m_tHi = tHi;
    } else {
        m_unity->data()->clear();
    }
    if (m_autoRange->isAuto())
        fit();

    placeMarkers();
    std::optional<double> onset;
    if (m_combinedData)
        onset = m_combinedData->summary.isolationOnsetHz;
    const bool showOnset = onset && *onset > 0;
    m_onsetLine->setVisible(showOnset);
    m_onsetText->setVisible(showOnset);
    if (showOnset) {
        m_onsetLine->point1->setCoords(*onset, 0);
        m_onsetLine->point2->setCoords(*onset, 1);
        m_onsetText->setText(tr("isolation from %1 Hz").arg(*onset, 0, 'g', 4));
        placeLabel(m_plot, m_onsetText, *onset, 0.97);
    }

    QStringList status;
    if (!m_linearReason.isEmpty())
        status << m_linearReason;
    if (!m_hbReason.isEmpty())
        status << m_hbReason;
    else if (m_hbData && m_hbData->status != Status::Ok)
        status << tr("harmonic balance: %1")
                      .arg(QString::fromStdString(m_hbData->reason.empty()
                                                      ? statusSentence(m_hbData->status)
                                                      : m_hbData->reason));
    if (m_timeData) {
        int bad = 0;
        for (const FrfBranch* b : {&m_timeData->up, &m_timeData->down})
            bad += static_cast<int>(std::count(b->converged.begin(), b->converged.end(), false));
        if (m_timeData->status != Status::Ok)
            status << tr("time domain: %1").arg(QString::fromStdString(
                          m_timeData->reason.empty() ? statusSentence(m_timeData->status) : m_timeData->reason));
        if (bad > 0)
            status << tr("%1 points not converged").arg(bad);
        const FrfSummary& ts = m_timeData->summary;
        if (!ts.jumpUpHz && !ts.jumpDownHz && m_timeData->status == Status::Ok)
            status << tr("time domain: no jump in range");
    } else if (!m_timeMessage.isEmpty()) {
        status << m_timeMessage;
    }
    // Only a change: a new text re-lays out the wrapped labels, on every mouse move of a drag.
    if (const QString st = status.join(QStringLiteral(" · ")); st != m_status->text())
        m_status->setText(st);
    if (const QString rd = readoutAt(m_evalFreq->value()); rd != m_readout->text())
        m_readout->setText(rd);
    m_plot->replot(QCustomPlot::rpQueuedReplot);
    m_stroke->setData(m_hbData ? &*m_hbData : nullptr, m_timeData ? &*m_timeData : nullptr);
}

void TransmissibilityView::fit() {
    if (!m_hasData)
        return;
    m_plot->xAxis->setRange(m_fLo, m_fHi);
    // Every plotted point in view (the lowest T of a bistable design's curves included), T = 1
    // always in view.
    const double lo = std::min(m_tLo, 0.8), hi = std::max(m_tHi, 1.2);
    if (m_db)
        m_plot->yAxis->setRange(toDb(lo) - 3, toDb(hi) + 3);
    else
        m_plot->yAxis->setRange(lo / 1.5, hi * 1.8);
}

std::vector<std::pair<double, QString>> TransmissibilityView::markerList() const {
    std::vector<std::pair<double, QString>> out;
    auto label = [this](bool down, double f, bool hb) {
        return (down ? tr("jump down ↓ %1 Hz") : tr("jump up ↑ %1 Hz")).arg(f, 0, 'g', 4) +
               (hb ? QString() : tr(" (time)"));
    };
    // The harmonic balance's folds where it has a branch; the time domain's jumps otherwise.
    if (m_hbData && !m_hbData->up.frequencyHz.empty()) {
        for (const FrfFold& fold : m_hbData->folds)
            if (fold.frequencyHz > 0)
                out.emplace_back(fold.frequencyHz, label(fold.jumpDown, fold.frequencyHz, true));
    } else if (m_timeData) {
        if (const auto d = m_timeData->summary.jumpDownHz)
            out.emplace_back(*d, label(true, *d, false));
        if (const auto u = m_timeData->summary.jumpUpHz)
            out.emplace_back(*u, label(false, *u, false));
    }
    std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    return out;
}

std::vector<std::pair<double, QString>> TransmissibilityView::markers() const {
    std::vector<std::pair<double, QString>> out;
    for (const auto& [line, text] : m_markers)
        if (line->visible())
            out.emplace_back(line->point1->coords().x(), text->text());
    return out;
}

void TransmissibilityView::placeMarkers() {
    const auto list = markerList();
    while (m_markers.size() < list.size())
        m_markers.emplace_back(makeVertical(m_plot, plot::unstableColor(), Qt::DashLine),
                               makeLabel(m_plot, plot::unstableColor()));
    for (std::size_t i = 0; i < m_markers.size(); ++i) {
        auto [line, text] = m_markers[i];
        const bool show = i < list.size();
        line->setVisible(show);
        text->setVisible(show);
        if (!show)
            continue;
        const double f = list[i].first;
        line->point1->setCoords(f, 0);
        line->point2->setCoords(f, 1);
        text->setText(list[i].second);
        // Labels at different heights so neighbours read when the hysteresis is narrow.
        placeLabel(m_plot, text, f, 0.02 + 0.14 * double(i % 4));
    }
}

QString TransmissibilityView::readoutAt(double f) const {
    QStringList parts;
    auto add = [&](const QString& name, const std::optional<FrfResult>& r, bool down) {
        if (!r)
            return;
        const FrfBranch& b = down ? r->down : r->up;
        if (down ? !r->hasDown : !r->hasUp)
            return;
        if (auto t = interpolate(b, f))
            parts << QStringLiteral("%1 %2").arg(name, tText(*t, m_db));
    };
    add(tr("original"), m_originalData, false);
    add(tr("linear"), m_combinedData, false);
    if (m_hbData) {
        QStringList values;
        for (double t : stableCrossings(m_hbData->up, f))
            values << tText(t, m_db);
        if (!values.isEmpty())
            parts << tr("HB %1").arg(values.join(QStringLiteral(" / ")));
    }
    add(tr("up"), m_timeData, false);
    add(tr("down"), m_timeData, true);
    if (parts.isEmpty())
        return {};
    return tr("T at %1 Hz: %2").arg(f, 0, 'g', 4).arg(parts.join(QStringLiteral(" · ")));
}

QString TransmissibilityView::statusText() const { return m_status->text(); }
QString TransmissibilityView::readoutText() const { return m_readout->text(); }

std::optional<double> TransmissibilityView::frequencyAt(const QPointF& pixel) const {
    const double f = m_plot->xAxis->pixelToCoord(pixel.x());
    if (!(f > 0) || !std::isfinite(f) || !m_plot->axisRect()->rect().contains(pixel.toPoint()))
        return std::nullopt;
    return f;
}

void TransmissibilityView::onMouseMove(QMouseEvent* e) {
    // Hover previews T under the cursor; the "T at" box keeps what was clicked.
    const auto f = e->buttons() == Qt::NoButton ? frequencyAt(e->position()) : std::nullopt;
    if (!f) {
        m_cursorLine->setVisible(false);
        m_readout->setText(readoutAt(m_evalFreq->value()));
    } else {
        m_cursorLine->setVisible(true);
        m_cursorLine->point1->setCoords(*f, 0);
        m_cursorLine->point2->setCoords(*f, 1);
        m_readout->setText(readoutAt(*f));
    }
    m_plot->replot(QCustomPlot::rpQueuedReplot);
}

void TransmissibilityView::onMousePress(QMouseEvent* e) {
    m_leftPressed = e->button() == Qt::LeftButton;
    m_pressPos = e->position();
    // A right-click picks the frequency too (before its menu opens), so the readout and the
    // "T at" box never disagree.
    if (e->button() == Qt::RightButton)
        if (const auto f = frequencyAt(e->position()))
            m_evalFreq->setValue(units::roundSignificant(*f, 3));
}

void TransmissibilityView::onMouseRelease(QMouseEvent* e) {
    // A left click (not a pan) sets the frequency of the "T at" box.
    if (m_leftPressed && e->button() == Qt::LeftButton &&
        (e->position() - m_pressPos).manhattanLength() <= 3)
        if (const auto f = frequencyAt(e->position()))
            m_evalFreq->setValue(units::roundSignificant(*f, 3));
    m_leftPressed = false;
}

} // namespace isolab
