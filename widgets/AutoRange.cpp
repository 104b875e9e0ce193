#include "AutoRange.h"

#include <QMouseEvent>
#include <qcustomplot.h>

namespace isolab {

AutoRange::AutoRange(QCustomPlot* plot, std::function<void()> fit)
    : QObject(plot), m_plot(plot), m_fit(std::move(fit)) {
    plot->installEventFilter(this);
}

void AutoRange::dataChanged() {
    if (m_auto)
        m_fit();
    m_plot->replot(QCustomPlot::rpQueuedReplot);
}

void AutoRange::reset() {
    m_auto = true;
    m_fit();
    m_plot->replot(QCustomPlot::rpQueuedReplot);
}

bool AutoRange::eventFilter(QObject* watched, QEvent* event) {
    if (watched != m_plot)
        return QObject::eventFilter(watched, event);
    switch (event->type()) {
    case QEvent::Wheel:
        m_auto = false; // QCustomPlot zooms
        break;
    case QEvent::MouseButtonPress: {
        auto* me = static_cast<QMouseEvent*>(event);
        m_pressed = me->button() == Qt::LeftButton;
        m_pressPos = me->position();
        break;
    }
    case QEvent::MouseMove: {
        // A click is not a pan: only a drag of a few pixels moves the range.
        auto* me = static_cast<QMouseEvent*>(event);
        if (m_pressed && (me->buttons() & Qt::LeftButton) &&
            (me->position() - m_pressPos).manhattanLength() > 3)
            m_auto = false;
        break;
    }
    case QEvent::MouseButtonRelease:
        m_pressed = false;
        break;
    case QEvent::MouseButtonDblClick:
        reset();
        break;
    default:
        break;
    }
    return QObject::eventFilter(watched, event);
}

} // namespace isolab
