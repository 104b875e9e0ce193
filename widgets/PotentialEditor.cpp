#include "PotentialEditor.h"

#include "PlotStyle.h"
#include "Units.h"

#include <QHBoxLayout>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QToolButton>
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

// Pixels of drag that double a logarithmic parameter (or add 50 % to a linear one).
constexpr double kPixelsPerDoubling = 160.0;
constexpr double kHandleRadiusPx = 12.0;

} // namespace

PotentialEditor::PotentialEditor(QWidget* parent) : QWidget(parent) {
    m_plot = new QCustomPlot(this);
    plot::applyStyle(m_plot);
    m_plot->setNoAntialiasingOnDrag(true);
    m_plot->xAxis->setLabel(tr("q (mm)"));
    m_plot->yAxis->setLabel(tr("Potential energy U (J)"));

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
    m_fitButton->setToolTip(tr("Fit the view to the curves (zoom and pan with the mouse wheel "
                               "and by dragging the background)"));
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
    m_curves = curves;
    const units::DisplayUnit qu = units::forCoordinate(coordinate);
    m_qFactor = qu.factor;
    m_plot->xAxis->setLabel(tr("q (%1)").arg(qu.symbol));

    m_original->setData(scaled(curves.original.q, m_qFactor), toQ(curves.original.U), true);
    m_added->setData(scaled(curves.added.q, m_qFactor), toQ(curves.added.U), true);
    m_total->setData(scaled(curves.total.q, m_qFactor), toQ(curves.total.U), true);

    QVector<double> sx, sy, ux, uy;
    const auto& t = curves.total;
    auto totalAt = [&](double q) {
        if (t.q.empty())
            return 0.0;
        auto it = std::lower_bound(t.q.begin(), t.q.end(), q);
        if (it == t.q.begin())
            return t.U.front();
        if (it == t.q.end())
            return t.U.back();
        const std::size_t i = static_cast<std::size_t>(it - t.q.begin());
        const double w = (q - t.q[i - 1]) / (t.q[i] - t.q[i - 1]);
        return t.U[i - 1] * (1 - w) + t.U[i] * w;
    };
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
    placeHandles();
    if (m_autoFit && m_drag < 0)
        fitView();
    else
        m_plot->replot(QCustomPlot::rpQueuedReplot);
}

double PotentialEditor::addedAt(double q) const {
    const auto& a = m_curves.added;
    if (a.q.size() < 2)
        return 0.0;
    auto it = std::lower_bound(a.q.begin(), a.q.end(), q);
    if (it == a.q.begin())
        return a.U.front();
    if (it == a.q.end())
        return a.U.back();
    const std::size_t i = static_cast<std::size_t>(it - a.q.begin());
    const double w = (q - a.q[i - 1]) / (a.q[i] - a.q[i - 1]);
    return a.U[i - 1] * (1 - w) + a.U[i] * w;
}

void PotentialEditor::setHandles(const QVector<HandleSpec>& handles) {
    m_handles = handles;
    placeHandles();
    m_plot->replot(QCustomPlot::rpQueuedReplot);
}

void PotentialEditor::placeHandles() {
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
        const double x = m_handles[i].q * m_qFactor, y = addedAt(m_handles[i].q);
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
    const double x = m_plot->xAxis->coordToPixel(m_handles[i].q * m_qFactor);
    const double y = m_plot->yAxis->coordToPixel(addedAt(m_handles[i].q));
    return {x, y};
}

void PotentialEditor::fitView() {
    m_autoFit = true;
    m_plot->rescaleAxes(true);
    // A little air around the curves so markers and handles are not clipped.
    QCPRange x = m_plot->xAxis->range(), y = m_plot->yAxis->range();
    const double dy = std::max(y.size(), 1e-12);
    m_plot->yAxis->setRange(y.lower - 0.08 * dy, y.upper + 0.18 * dy);
    m_plot->xAxis->setRange(x.lower, x.upper);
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
        if (me->button() == Qt::LeftButton)
            m_autoFit = false; // the user pans the view
        break;
    }
    case QEvent::MouseMove:
        if (m_drag >= 0) {
            onMove(static_cast<QMouseEvent*>(event));
            return true;
        } else {
            // Hover feedback: a pointing hand over handles.
            auto* me = static_cast<QMouseEvent*>(event);
            bool over = false;
            for (int i = 0; i < m_handles.size(); ++i)
                over = over || QLineF(handlePixel(i), me->position()).length() < kHandleRadiusPx;
            m_plot->setCursor(over ? Qt::OpenHandCursor : Qt::CrossCursor);
        }
        break;
    case QEvent::MouseButtonRelease:
        if (m_drag >= 0) {
            onRelease(static_cast<QMouseEvent*>(event));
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
    int best = -1;
    double bestD = kHandleRadiusPx;
    for (int i = 0; i < m_handles.size(); ++i) {
        const double d = QLineF(handlePixel(i), e->position()).length();
        if (d < bestD) {
            bestD = d;
            best = i;
        }
    }
    if (best < 0)
        return;
    m_drag = best;
    // Like QCustomPlot's own range drag: no antialiasing while the curves move.
    m_plot->setNotAntialiasedElements(QCP::aeAll);
    m_dragStart = e->position();
    m_dragStartSpec = m_handles[best];
    // Dragging the handle away from zero deepens the added potential: more of the parameter.
    m_dragSign = addedAt(m_handles[best].q) <= 0 ? 1.0 : -1.0;
    m_plot->setCursor(Qt::ClosedHandCursor);
    m_plot->setFocus();
}

QList<ParamChange> PotentialEditor::changesFor(const QPointF& pos,
                                               Qt::KeyboardModifiers mods) const {
    const double fine = (mods & Qt::ShiftModifier) ? 0.1 : 1.0;
    const double dx = (pos.x() - m_dragStart.x()) * fine;
    const double dy = (pos.y() - m_dragStart.y()) * fine * m_dragSign; // pixels, down positive
    auto move = [](double v0, double d, bool log) {
        if (log || v0 != 0.0) {
            const double f = std::exp2(d / kPixelsPerDoubling);
            return log ? v0 * f : v0 * (1.0 + 0.5 * d / kPixelsPerDoubling);
        }
        return 0.5 * d / kPixelsPerDoubling;
    };
    QList<ParamChange> out;
    const HandleSpec& h = m_dragStartSpec;
    if (!h.xPath.isEmpty() && dx != 0.0)
        out.push_back({h.xPath, move(h.xValue, dx, h.xLog)});
    if (!h.yPath.isEmpty() && dy != 0.0)
        out.push_back({h.yPath, move(h.yValue, dy, h.yLog)});
    return out;
}

void PotentialEditor::onMove(QMouseEvent* e) {
    const auto changes = changesFor(e->position(), e->modifiers());
    if (!changes.isEmpty())
        emit previewRequested(changes);
}

void PotentialEditor::onRelease(QMouseEvent* e) {
    const auto changes = changesFor(e->position(), e->modifiers());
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
