#pragma once
// Export of any QCustomPlot: the picture (PNG raster, SVG and PDF vector) and its data (CSV),
// from a context menu on the plot or from the File menu.
#include <QString>

class QCustomPlot;
class QWidget;

namespace isolab {

class PlotExport {
public:
    /// Writes the plot to `path`; the format follows the suffix (png, svg, pdf). Size in pixels
    /// (0: the widget's size). Returns false with the reason in *error.
    static bool savePlot(QCustomPlot* plot, const QString& path, QString* error = nullptr,
                         int width = 0, int height = 0);
    /// Writes every graph's data as CSV: two columns (x, y) per graph, headed
    /// "<graph name>: <axis label>", rows padded with empty cells where a graph is shorter.
    static bool saveCsv(QCustomPlot* plot, const QString& path, QString* error = nullptr);
    /// The CSV text saveCsv writes.
    static QString csv(QCustomPlot* plot);

    /// Asks for a file name and exports (picture or data). `baseName` suggests the file name.
    static void exportPlotDialog(QCustomPlot* plot, QWidget* parent, const QString& baseName);
    static void exportDataDialog(QCustomPlot* plot, QWidget* parent, const QString& baseName);

    /// Adds "Export plot…" and "Export data…" to the plot's right-click menu.
    static void installContextMenu(QCustomPlot* plot, const QString& baseName);
};

} // namespace isolab
