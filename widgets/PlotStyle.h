#pragma once
// Shared look of every Isolab plot: one palette for original / added / total, legible fonts.
#include <QColor>
#include <QPen>
#include <QSize>
#include <QString>

class QCustomPlot;
class QWidget;

namespace isolab::plot {

/// Colours of the three potentials (thesis Fig. 2.4) and of markers, used everywhere.
QColor originalColor();
QColor addedColor();
QColor totalColor();
QColor stableColor();
QColor unstableColor();

/// Common axis, grid, font and interaction setup of a QCustomPlot.
void applyStyle(QCustomPlot* plot);

/// A new styled plot (the PlotView of the architecture sketch): parent, object name (tests and
/// exports find it by that name) and the smallest size it stays readable at.
QCustomPlot* createPlot(QWidget* parent, const QString& objectName, QSize minimum = {300, 180});

/// Moves the legend out of the axis rect into a row above it, `columns` entries a line, so it
/// never covers data. (After this the legend is no longer in the axis rect's inset layout.)
void legendAbove(QCustomPlot* plot, int columns);

} // namespace isolab::plot
