#include "PotentialEditor.h"

#include "PlotStyle.h"
#include "Units.h"
#include "numerics/Interpolate.hpp"

#include <QHBoxLayout>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QToolButton>
#include <QToolTip>
#include <QVBoxLayout>
#include <qcustomplot.h>

#include <algorithm>
#include <cmath>

namespace isolab {
namespace {

QVector<double> scaled(const std::vector<double>& v, double f) {
    QVector<double> out(static_cast<qsizetype>(v.size()));
    for (std::size_t i = 0; i < v.size(); ++i)
        out[static_cast<qsizetype>(i)] = v[i] * f;
    return out;
}
QVector<double> toQ(const std::vector<double>& v) { return scaled(v, 1.0); }

/// U along a curve between its samples, the end values beyond them (the view shows only the
/// range, so nothing is extrapolated).
double uAt(const Curve& c, double q) {
    return interpolate(c.q, c.U, q, Outside::Clamp).value_or(0.0);
}

/// The curve with U(q_ref) subtracted.
Curve relative(const Curve& c, double qRef) {
    Curve r = c;
    const double u0 = uAt(c, qRef);
    for (double& u : r.U)
        u -= u0;
    return r;
}

// Pixels of drag that double a logarithmic parameter (or add 50 % to a linear one) where the
// pointer cannot be followed exactly.
constexpr double kPixelsPerDoubling = 160.0;
constexpr double kHandleRadiusPx = 12.0;
// Significant digits of a dragged value (fine: with Shift).
constexpr int kDragDigits = 3;
constexpr int kFineDragDigits = 4;

} // namespace

PotentialEditor::PotentialEditor(QWidget* parent) : QWidget(parent) {
    m_plot = new QCustomPlot(this);
    plot::applyStyle(m_plot);
    m_plot->setNoAntialiasingOnDrag(true);
    m_plot->xAxis->setLabel(tr("q (mm)"));
    m_plot->yAxis->setLabel(tr("Potential energy U − U(q_op) (J)"));

    auto mk = [&](const QColor& c, double width, Qt::PenStyle style, const QString& name) {
        QCPGraph* g = m_plot->addGraph();
        QPen pen(c, width, style);
        g->setPen(pen);
        g->setName(name);
        return g;
    };
    m_original = mk(plot::originalColor(), 2.0, Qt::SolidLine, tr("Original system"));
    m_added = mk(plot::addedColor(), 2.0, Qt::DashLine, tr("Added system"));
    m_total = mk(plot::totalColor(), 3.0, Qt::SolidLine, tr("Total"));

    m_stable = m_plot->addGraph();
    m_stable->setLineStyle(QCPGraph::lsNone);
    m_stable->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCircle,
                                              QPen(plot::stableColor(), 2.0),
                                              QBrush(plot::stableColor()), 10));
    m_stable->setName(tr("Stable equilibrium"));
    m_unstable = m_plot->addGraph();
    m_unstable->setLineStyle(QCPGraph::lsNone);
    m_unstable->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCircle,
                                                QPen(plot::unstableColor(), 2.0),
                                                QBrush(Qt::white), 10));
    m_unstable->setName(tr("Unstable equilibrium"));
    m_operating = m_plot->addGraph();
    m_operating->setLineStyle(QCPGraph::lsNone);
    m_operating->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCrossCircle,
                                                 QPen(plot::totalColor(), 1.5), Qt::NoBrush, 16));
    m_operating->setName(tr("Operating point"));
    m_handleGraph = m_plot->addGraph();
    m_handleGraph->setLineStyle(QCPGraph::lsNone);
    m_handleGraph->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssSquare,
                                                   QPen(plot::addedColor().darker(130), 2.0),
                                                   QBrush(QColor(255, 255, 255)), 13));
    m_handleGraph->setName(tr("Drag handle"));

    m_qzsBand = new QCPItemRect(m_plot);
    m_qzsBand->topLeft->setTypeY(QCPItemPosition::ptAxisRectRatio);
    m_qzsBand->bottomRight->setTypeY(QCPItemPosition::ptAxisRectRatio);
    m_qzsBand->setPen(Qt::NoPen);
    m_qzsBand->setBrush(QColor(0, 158, 115, 40));
    m_qzsBand->setLayer("grid");
    m_qzsBand->setVisible(false);

    m_escapeLine = new QCPItemStraightLine(m_plot);
    m_escapeLine->setPen(QPen(QColor(120, 120, 120), 1.2, Qt::DashDotLine));
    m_escapeLine->setVisible(false);
    m_escapeLabel = new QCPItemText(m_plot);
    m_escapeLabel->setPositionAlignment(Qt::AlignLeft | Qt::AlignBottom);
    m_escapeLabel->position->setTypeX(QCPItemPosition::ptAxisRectRatio);
    m_escapeLabel->setColor(QColor(90, 90, 90));
    m_escapeLabel->setText(tr("escape level"));
    m_escapeLabel->setVisible(false);

    m_message = new QCPItemText(m_plot);
    m_message->position->setType(QCPItemPosition::ptAxisRectRatio);
    m_message->position->setCoords(0.5, 0.5);
    m_message->setColor(plot::unstableColor());
    m_message->setVisible(false);

    m_plot->legend->setVisible(true);
    m_plot->axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignTop | Qt::AlignHCenter);
    // Keep the legend to the curves people read; markers explain themselves.
    m_plot->legend->removeItem(m_plot->legend->itemCount() - 1); // handle
    m_plot->legend->removeItem(m_plot->legend->itemCount() - 1); // operating point

    m_fitButton = new QToolButton(this);
    m_fitButton->setText(tr("Fit"));
    m_fitButton->setToolTip(tr("Fit the view to the total potential and follow the design again "
                               "(zoom and pan with the mouse wheel and by dragging the "
                               "background; a double-click fits too)"));
    connect(m_fitButton, &QToolButton::clicked, this, &PotentialEditor::fitView);

    auto* top = new QHBoxLayout;
    top->setContentsMargins(4, 2, 4, 0);
    top->addStretch(1);
    top->addWidget(m_fitButton);
    auto* lay = new QVBoxLayout(this);
    lay->setContentsMargins(0, 0, 0, 0);
    lay->setSpacing(0);
    lay->addLayout(top);
    lay->addWidget(m_plot, 1);

    m_plot->installEventFilter(this);
    m_plot->setFocusPolicy(Qt::StrongFocus);
    connect(m_plot, &QCustomPlot::mouseWheel, this, [this] { m_autoFit = false; });
    setMinimumSize(320, 240);
}

void PotentialEditor::setMessage(const QString& message) {
    for (QCPGraph* g : {m_original, m_added, m_total, m_stable, m_unstable, m_operating,
                        m_handleGraph})
        g->data()->clear();
    for (auto* t : m_handleLabels)
        t->setVisible(false);
    m_qzsBand->setVisible(false);
    m_escapeLine->setVisible(false);
    m_escapeLabel->setVisible(false);
    m_message->setText(message);
    m_message->setVisible(!message.isEmpty());
    m_plot->replot(QCustomPlot::rpQueuedReplot);
}

void PotentialEditor::setData(const Curves& curves, const StaticResult& statics,
                              Coordinate coordinate) {
    m_message->setVisible(false);
    // Potentials are defined up to a constant: draw each relative to its value at the operating
    // point (the thesis draws them so), or the offsets of, e.g., a LaCoste suspension (~5 J)
    // squash a 1 mJ well into a flat line. The reference stays put during a drag so the curves
    // move only by what the drag changes.
    if (m_drag < 0) {
        if (statics.operatingPoint)
            m_refQ = statics.operatingPoint->q;
        else if (!curves.total.q.empty())
            m_refQ = std::clamp(0.0, curves.total.q.front(), curves.total.q.back());
    }
    m_curves.original = relative(curves.original, m_refQ);
    m_curves.added = relative(curves.added, m_refQ);
    m_curves.total = relative(curves.total, m_refQ);
    const units::DisplayUnit qu = units::forCoordinate(coordinate);
    m_qFactor = qu.factor;
    m_plot->xAxis->setLabel(tr("q (%1)").arg(qu.symbol));

    m_original->setData(scaled(m_curves.original.q, m_qFactor), toQ(m_curves.original.U), true);
    m_added->setData(scaled(m_curves.added.q, m_qFactor), toQ(m_curves.added.U), true);
    m_total->setData(scaled(m_curves.total.q, m_qFactor), toQ(m_curves.total.U), true);

    QVector<double> sx, sy, ux, uy;
    auto totalAt = [this](double q) { return uAt(m_curves.total, q); };
    for (const auto& e : statics.equilibria) {
        (e.stable ? sx : ux).push_back(e.q * m_qFactor);
        (e.stable ? sy : uy).push_back(totalAt(e.q));
    }
    m_stable->setData(sx, sy);
    m_unstable->setData(ux, uy);
    if (statics.operatingPoint) {
        const double q = statics.operatingPoint->q;
        m_operating->setData({q * m_qFactor}, {totalAt(q)});
    } else {
        m_operating->data()->clear();
    }
    if (statics.qzsBand) {
        m_qzsBand->topLeft->setCoords(statics.qzsBand->lo * m_qFactor, 0.0);
        m_qzsBand->bottomRight->setCoords(statics.qzsBand->hi * m_qFactor, 1.0);
        m_qzsBand->setVisible(true);
    } else {
        m_qzsBand->setVisible(false);
    }
    if (statics.well && statics.operatingPoint && !statics.well->barrierIsRangeEnd) {
        const double level = totalAt(statics.operatingPoint->q) + statics.well->depthJ;
        m_escapeLine->point1->setCoords(0, level);
        m_escapeLine->point2->setCoords(1, level);
        m_escapeLine->setVisible(true);
        m_escapeLabel->position->setCoords(0.01, level);
        m_escapeLabel->setVisible(true);
    } else {
        m_escapeLine->setVisible(false);
        m_escapeLabel->setVisible(false);
    }
    // Every design change re-fits unless the user zoomed or panned by hand since the last fit
    // (not during a drag: the handle must stay under the pointer).
    if (m_autoFit && m_drag < 0)
        fitRanges();
    placeHandles();
    m_plot->replot(QCustomPlot::rpQueuedReplot);
}

double PotentialEditor::addedAt(double q) const {
    if (m_curves.added.q.size() < 2)
        return 0.0;
    return uAt(m_curves.added, q);
}

void PotentialEditor::setHandles(const QVector<HandleSpec>& handles) {
    m_handles = handles;
    if (m_autoFit && m_drag < 0)
        fitRanges(); // the fit takes the handles in
    placeHandles();
    m_plot->replot(QCustomPlot::rpQueuedReplot);
}

double PotentialEditor::handleQ(int i) const {
    if (i < 0 || i >= m_handles.size())
        return 0.0;
    return i < m_handleQ.size() ? m_handleQ[i] : m_handles[i].q;
}

void PotentialEditor::placeHandles() {
    // Where each handle sits: at its spec's q, or nearer the operating point when the added
    // curve there is outside the view (the view fits the total, and the added potential of a
    // LaCoste suspension is far larger): a handle must be visible to be dragged. Not during a
    // drag, where the handle stays where it was grabbed.
    if (m_drag < 0 || m_handleQ.size() != m_handles.size()) {
        m_handleQ.resize(m_handles.size());
        const QCPRange yr = m_plot->yAxis->range();
        const double lo = yr.lower + 0.02 * yr.size(), hi = yr.upper - 0.12 * yr.size();
        for (int i = 0; i < m_handles.size(); ++i) {
            const double q = m_handles[i].q;
            double s = 1.0;
            for (int k = 0; k < 40; ++k) {
                const double y = addedAt(m_refQ + s * (q - m_refQ));
                if (y >= lo && y <= hi)
                    break;
                s *= 0.85;
            }
            m_handleQ[i] = m_refQ + s * (q - m_refQ);
        }
    }
    QVector<double> hx, hy;
    while (m_handleLabels.size() < m_handles.size()) {
        auto* t = new QCPItemText(m_plot);
        t->setPositionAlignment(Qt::AlignHCenter | Qt::AlignTop);
        t->setColor(plot::addedColor().darker(130));
        t->setPadding(QMargins(0, 8, 0, 0));
        m_handleLabels.push_back(t);
    }
    for (int i = 0; i < m_handleLabels.size(); ++i) {
        const bool on = i < m_handles.size() && !m_curves.added.q.empty();
        m_handleLabels[i]->setVisible(on);
        if (!on)
            continue;
        const double x = m_handleQ[i] * m_qFactor, y = addedAt(m_handleQ[i]);
        hx.push_back(x);
        hy.push_back(y);
        m_handleLabels[i]->position->setCoords(x, y);
        m_handleLabels[i]->setText(m_handles[i].label);
    }
    m_handleGraph->setData(hx, hy);
}

QPointF PotentialEditor::handlePixel(int i) const {
    if (i < 0 || i >= m_handles.size())
        return {};
    const double x = m_plot->xAxis->coordToPixel(handleQ(i) * m_qFactor);
    const double y = m_plot->yAxis->coordToPixel(addedAt(handleQ(i)));
    return {x, y};
}

QString PotentialEditor::handleToolTip(int i) const {
    if (i < 0 || i >= m_handles.size())
        return {};
    const HandleSpec& h = m_handles[i];
    QStringList lines{QStringLiteral("<b>%1</b>").arg(h.label.toHtmlEscaped())};
    if (!h.yPath.isEmpty())
        lines << tr("↕ away from U = 0: more %1; toward it: less").arg(h.yLabel.toHtmlEscaped());
    if (!h.xPath.isEmpty())
        lines << tr("↔ right: more %1; left: less").arg(h.xLabel.toHtmlEscaped());
    lines << tr("Shift: fine steps · Esc: cancel · release: one undo step");
    return lines.join(QStringLiteral("<br>"));
}

int PotentialEditor::handleAt(const QPointF& pos) const {
    int best = -1;
    double bestD = kHandleRadiusPx;
    for (int i = 0; i < m_handles.size(); ++i) {
        const double d = QLineF(handlePixel(i), pos).length();
        if (d < bestD) {
            bestD = d;
            best = i;
        }
    }
    return best;
}

void PotentialEditor::fitRanges() {
    // The total potential decides the view (it is what the design is about); the original and
    // added curves may leave it. Markers sit on the total, so they are inside too.
    const Curve& t = m_curves.total;
    if (t.q.empty())
        return;
    double ylo = t.U.front(), yhi = t.U.front();
    for (double u : t.U)
        if (std::isfinite(u)) {
            ylo = std::min(ylo, u);
            yhi = std::max(yhi, u);
        }
    if (!std::isfinite(ylo) || !std::isfinite(yhi))
        return;
    // The handles sit on the added curve: take them in when that costs the total at most a
    // factor 4 of height (driver-seat); otherwise (a LaCoste suspension, whose added potential
    // dwarfs the total) they move toward the operating point instead (placeHandles).
    const double span = yhi - ylo;
    for (const HandleSpec& h : m_handles) {
        const double a = addedAt(h.q);
        if (a < ylo && yhi - a <= 4 * span)
            ylo = a;
        else if (a > yhi && a - ylo <= 4 * span)
            yhi = a;
    }
    const double dy = std::max(yhi - ylo, 1e-12 * std::max(1.0, std::abs(yhi)));
    // A little air around the curve so markers are not clipped; more on top for the legend.
    m_plot->yAxis->setRange(ylo - 0.08 * dy, yhi + 0.25 * dy);
    m_plot->xAxis->setRange(t.q.front() * m_qFactor, t.q.back() * m_qFactor);
}

void PotentialEditor::fitView() {
    m_autoFit = true;
    fitRanges();
    placeHandles();
    m_plot->replot(QCustomPlot::rpQueuedReplot);
}

bool PotentialEditor::eventFilter(QObject* watched, QEvent* event) {
    if (watched != m_plot)
        return QWidget::eventFilter(watched, event);
    switch (event->type()) {
    case QEvent::MouseButtonPress: {
        auto* me = static_cast<QMouseEvent*>(event);
        onPress(me);
        if (m_drag >= 0)
            return true; // the handle takes the press: no range drag
        m_panPressed = me->button() == Qt::LeftButton;
        m_panStart = me->position();
        break;
    }
    case QEvent::MouseMove: {
        auto* me = static_cast<QMouseEvent*>(event);
        if (m_drag >= 0) {
            onMove(me);
            return true;
        }
        // A click on the background is not a pan: only a drag of a few pixels is.
        if (m_panPressed && (me->buttons() & Qt::LeftButton) &&
            (me->position() - m_panStart).manhattanLength() > 3)
            m_autoFit = false;
        // Hover feedback: a hand and a tooltip saying what each direction changes.
        const int over = me->buttons() == Qt::NoButton ? handleAt(me->position()) : -1;
        m_plot->setCursor(over >= 0 ? Qt::OpenHandCursor : Qt::CrossCursor);
        m_plot->setToolTip(handleToolTip(over));
        break;
    }
    case QEvent::MouseButtonRelease:
        m_panPressed = false;
        if (m_drag >= 0) {
            onRelease(static_cast<QMouseEvent*>(event));
            return true;
        }
        break;
    case QEvent::MouseButtonDblClick:
        if (m_drag < 0 && handleAt(static_cast<QMouseEvent*>(event)->position()) < 0) {
            fitView();
            return true;
        }
        break;
    case QEvent::KeyPress:
        if (m_drag >= 0 && static_cast<QKeyEvent*>(event)->key() == Qt::Key_Escape) {
            cancelDrag();
            return true;
        }
        break;
    default:
        break;
    }
    return QWidget::eventFilter(watched, event);
}

void PotentialEditor::onPress(QMouseEvent* e) {
    if (e->button() != Qt::LeftButton)
        return;
    const int best = handleAt(e->position());
    if (best < 0)
        return;
    m_drag = best;
    // Like QCustomPlot's own range drag: no antialiasing while the curves move.
    m_plot->setNotAntialiasedElements(QCP::aeAll);
    m_dragStart = m_lastPos = e->position();
    m_dragOffset = {};
    m_fine = e->modifiers().testFlag(Qt::ShiftModifier);
    m_dragStartSpec = m_handles[best];
    m_dragY0 = addedAt(handleQ(best));
    m_plot->setToolTip({});
    QToolTip::hideText();
    m_plot->setCursor(Qt::ClosedHandCursor);
    m_plot->setFocus();
}

QList<ParamChange> PotentialEditor::changesFor(const QPointF& offset, bool fine) const {
    const double dx = offset.x();
    const HandleSpec& h = m_dragStartSpec;
    const int digits = fine ? kFineDragDigits : kDragDigits;
    auto move = [](double v0, double d, bool log) {
        if (log || v0 != 0.0) {
            const double f = std::exp2(d / kPixelsPerDoubling);
            return log ? v0 * f : v0 * (1.0 + 0.5 * d / kPixelsPerDoubling);
        }
        return 0.5 * d / kPixelsPerDoubling;
    };
    QList<ParamChange> out;
    if (!h.xPath.isEmpty() && dx != 0.0)
        out.push_back(
            {h.xPath.toStdString(), units::roundSignificant(move(h.xValue, dx, h.xLog), digits)});
    if (!h.yPath.isEmpty() && offset.y() != 0.0) {
        // The added potential is proportional to the vertical parameter (spring rate, mass,
        // dipole moment): scale it so the curve passes through the pointer at the handle.
        const QCPAxis* y = m_plot->yAxis;
        const double target =
            m_dragY0 + y->pixelToCoord(m_dragStart.y() + offset.y()) - y->pixelToCoord(m_dragStart.y());
        const double pxPerUnit = std::abs(y->coordToPixel(1.0) - y->coordToPixel(0.0));
        double v;
        if (std::abs(m_dragY0) * pxPerUnit >= 8.0 && h.yValue != 0.0) {
            v = h.yValue * std::clamp(target / m_dragY0, 1.0 / 64, 64.0);
        } else {
            // The curve is (nearly) flat at the handle: no ratio to follow, move by pixels.
            const double sign = m_dragY0 <= 0 ? 1.0 : -1.0; // away from zero: more
            v = move(h.yValue, offset.y() * sign, h.yLog);
        }
        out.push_back({h.yPath.toStdString(), units::roundSignificant(v, digits)});
    }
    return out;
}

void PotentialEditor::onMove(QMouseEvent* e) {
    // Fine mode applies to the motion made while Shift is held, not to the whole offset from
    // the press: pressing Shift mid-drag must not make the value jump.
    m_fine = e->modifiers().testFlag(Qt::ShiftModifier);
    m_dragOffset += (e->position() - m_lastPos) * (m_fine ? 0.1 : 1.0);
    m_lastPos = e->position();
    const auto changes = changesFor(m_dragOffset, m_fine);
    if (!changes.isEmpty())
        emit previewRequested(changes);
}

void PotentialEditor::onRelease(QMouseEvent* e) {
    const bool fine = e->modifiers().testFlag(Qt::ShiftModifier);
    m_dragOffset += (e->position() - m_lastPos) * (fine ? 0.1 : 1.0);
    m_lastPos = e->position();
    const auto changes = changesFor(m_dragOffset, fine);
    m_drag = -1;
    m_plot->setNotAntialiasedElements(QCP::aeNone);
    m_plot->setCursor(Qt::OpenHandCursor);
    if (changes.isEmpty())
        emit dragCancelled();
    else
        emit commitRequested(changes);
}

void PotentialEditor::cancelDrag() {
    m_drag = -1;
    m_plot->setNotAntialiasedElements(QCP::aeNone);
    m_plot->setCursor(Qt::CrossCursor);
    emit dragCancelled();
}

} // namespace isolab
