#include "PlotStyle.h"

#include <qcustomplot.h>

namespace isolab::plot {

// Colour-blind-safe (Okabe-Ito): blue original, vermillion added, black total.
QColor originalColor() { return QColor(0, 114, 178); }
QColor addedColor() { return QColor(213, 94, 0); }
QColor totalColor() { return QColor(20, 20, 20); }
QColor stableColor() { return QColor(0, 158, 115); }
QColor unstableColor() { return QColor(204, 0, 0); }

void applyStyle(QCustomPlot* plot) {
    QFont f = plot->font();
    f.setPointSizeF(9.5);
    for (QCPAxis* ax : {plot->xAxis, plot->yAxis}) {
        ax->setTickLabelFont(f);
        ax->setLabelFont(f);
        ax->grid()->setPen(QPen(QColor(220, 220, 220), 0, Qt::DotLine));
        ax->grid()->setSubGridVisible(false);
    }
    plot->legend->setFont(f);
    plot->legend->setBrush(QColor(255, 255, 255, 220));
    plot->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
    // Polylines in one call: several times faster for the 600-point curves redrawn on every
    // mouse move of a drag.
    plot->setPlottingHint(QCP::phFastPolylines, true);
}

void legendAbove(QCustomPlot* plot, int columns) {
    QCPLegend* legend = plot->legend;
    if (plot->axisRect()->insetLayout()->take(legend))
        plot->axisRect()->insetLayout()->simplify();
    plot->plotLayout()->insertRow(0);
    plot->plotLayout()->addElement(0, 0, legend);
    plot->plotLayout()->setRowStretchFactor(0, 0.001);
    legend->setWrap(columns);
    legend->setFillOrder(QCPLayoutGrid::foColumnsFirst, true); // rearranges with the wrap
    legend->setBorderPen(Qt::NoPen);
    legend->setBrush(Qt::NoBrush);
    legend->setMargins(QMargins(4, 2, 4, 0));
    legend->setMaximumSize(QWIDGETSIZE_MAX, QWIDGETSIZE_MAX);
    legend->setLayer(QStringLiteral("legend"));
}

QCustomPlot* createPlot(QWidget* parent, const QString& objectName, QSize minimum) {
    auto* p = new QCustomPlot(parent);
    p->setObjectName(objectName);
    applyStyle(p);
    p->setMinimumSize(minimum);
    return p;
}

} // namespace isolab::plot
