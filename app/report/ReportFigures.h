#pragma once
// The figures of the design report (SPEC §6), each an offscreen QCustomPlot (the GUI's own
// views where they exist) with its caption. Needs a QApplication; never shown on screen.
#include "report/ReportData.h"

#include <QString>
#include <QWidget>

#include <memory>
#include <vector>

class QCustomPlot;

namespace isolab::report {

struct Figure {
    QString caption;                 ///< rich text without the "Figure N." prefix
    std::unique_ptr<QWidget> owner;  ///< the view (or the plot itself)
    QCustomPlot* plot = nullptr;     ///< what is drawn
    int width = 0, height = 0;       ///< drawing size in report pixels
};

/// A figure of `plot` (drawn by `owner`, which it keeps alive) at w × h report pixels.
Figure makeFigure(std::unique_ptr<QWidget> owner, QCustomPlot* plot, const QString& caption,
                  int w, int h);

/// Potentials, force & stiffness, fn vs amplitude, transmissibility, free response: those the
/// data allows (an invalid design has none). `width`/`height` in pixels of the PDF device.
std::vector<Figure> buildFigures(const ReportData& d, int width, int height);

} // namespace isolab::report
