#pragma once
// Shared look of every Isolab plot: one palette for original / added / total, legible fonts.
#include <QColor>
#include <QPen>

class QCustomPlot;

namespace isolab::plot {

/// Colours of the three potentials (thesis Fig. 2.4) and of markers, used everywhere.
QColor originalColor();
QColor addedColor();
QColor totalColor();
QColor stableColor();
QColor unstableColor();

/// Common axis, grid, font and interaction setup of a QCustomPlot.
void applyStyle(QCustomPlot* plot);

/// Moves the legend out of the axis rect into a row above it, `columns` entries a line, so it
/// never covers data. (After this the legend is no longer in the axis rect's inset layout.)
void legendAbove(QCustomPlot* plot, int columns);

} // namespace isolab::plot
