#include "PlotExport.h"

#include <QDir>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QMessageBox>
#include <QSaveFile>
#include <QSettings>
#include <QSvgGenerator>
#include <QTextStream>
#include <qcustomplot.h>

#include <cmath>

#include <algorithm>

namespace isolab {

namespace {
QString csvCell(QString s) {
    if (s.contains(QLatin1Char(',')) || s.contains(QLatin1Char('"')) || s.contains(QLatin1Char('\n')))
        return QLatin1Char('"') + s.replace(QLatin1Char('"'), QStringLiteral("\"\"")) + QLatin1Char('"');
    return s;
}
QString axisName(const QCPAxis* a, const char* fallback) {
    return a && !a->label().isEmpty() ? a->label() : QString::fromLatin1(fallback);
}
QString lastDir() {
    return QSettings().value(QStringLiteral("export/lastDir"), QDir::homePath()).toString();
}
void rememberDir(const QString& file) {
    QSettings().setValue(QStringLiteral("export/lastDir"), QFileInfo(file).absolutePath());
}
} // namespace

bool PlotExport::savePlot(QCustomPlot* plot, const QString& path, QString* error, int width,
                          int height) {
    const QString suffix = QFileInfo(path).suffix().toLower();
    const int w = width > 0 ? width : std::max(plot->width(), 400);
    const int h = height > 0 ? height : std::max(plot->height(), 300);
    bool ok = false;
    if (suffix == QLatin1String("png")) {
        ok = plot->savePng(path, w, h, 2.0);
    } else if (suffix == QLatin1String("pdf")) {
        ok = plot->savePdf(path, w, h, QCP::epNoCosmetic, QStringLiteral("Isolab"),
                           plot->objectName());
    } else if (suffix == QLatin1String("svg")) {
        QSvgGenerator gen;
        gen.setFileName(path);
        gen.setSize(QSize(w, h));
        gen.setViewBox(QRect(0, 0, w, h));
        gen.setTitle(plot->objectName());
        gen.setDescription(QStringLiteral("Isolab plot"));
        QCPPainter painter;
        if (painter.begin(&gen)) {
            plot->toPainter(&painter, w, h);
            ok = painter.end();
        }
        ok = ok && QFileInfo(path).size() > 0;
    } else {
        if (error)
            *error = QObject::tr("unknown picture format \"%1\" (use .png, .svg or .pdf)")
                         .arg(suffix);
        return false;
    }
    if (!ok && error)
        *error = QObject::tr("cannot write %1").arg(path);
    return ok;
}

QString PlotExport::csv(QCustomPlot* plot) {
    struct Column {
        QString header;
        QVector<double> x, y;
    };
    QList<Column> cols;
    for (int i = 0; i < plot->graphCount(); ++i) {
        QCPGraph* g = plot->graph(i);
        if (!g->visible() || g->data()->isEmpty())
            continue;
        Column c;
        c.header = g->name().isEmpty() ? QStringLiteral("graph %1").arg(i + 1) : g->name();
        for (const QCPGraphData& p : *g->data()) {
            c.x.push_back(p.key);
            c.y.push_back(p.value);
        }
        // Keep the axis labels with the column names: x and y mean something.
        const QString xl = axisName(g->keyAxis(), "x"), yl = axisName(g->valueAxis(), "y");
        c.header = csvCell(c.header + QStringLiteral(": ") + xl) + QLatin1Char(',') +
                   csvCell(c.header + QStringLiteral(": ") + yl);
        cols.push_back(c);
    }
    // Parametric curves too (a harmonic-balance branch goes back in frequency at its folds), in
    // their own order; a NaN between pieces stays an empty row.
    for (int i = 0; i < plot->plottableCount(); ++i) {
        auto* cv = qobject_cast<QCPCurve*>(plot->plottable(i));
        if (!cv || !cv->visible() || cv->data()->isEmpty())
            continue;
        Column c;
        c.header = cv->name().isEmpty() ? QStringLiteral("curve %1").arg(i + 1) : cv->name();
        for (const QCPCurveData& p : *cv->data()) {
            c.x.push_back(p.key);
            c.y.push_back(p.value);
        }
        const QString xl = axisName(cv->keyAxis(), "x"), yl = axisName(cv->valueAxis(), "y");
        c.header = csvCell(c.header + QStringLiteral(": ") + xl) + QLatin1Char(',') +
                   csvCell(c.header + QStringLiteral(": ") + yl);
        cols.push_back(c);
    }
    auto number = [](double v) { return std::isnan(v) ? QString() : QString::number(v, 'g', 12); };
    QString out;
    QTextStream s(&out);
    QStringList head;
    qsizetype rows = 0;
    for (const Column& c : cols) {
        head << c.header;
        rows = std::max(rows, c.x.size());
    }
    s << head.join(QLatin1Char(',')) << "\n";
    for (qsizetype r = 0; r < rows; ++r) {
        QStringList cells;
        for (const Column& c : cols) {
            if (r < c.x.size()) {
                cells << number(c.x[r]) << number(c.y[r]);
            } else {
                cells << QString() << QString();
            }
        }
        s << cells.join(QLatin1Char(',')) << "\n";
    }
    return out;
}

bool PlotExport::saveCsv(QCustomPlot* plot, const QString& path, QString* error) {
    QSaveFile f(path);
    if (!f.open(QIODevice::WriteOnly | QIODevice::Text)) {
        if (error)
            *error = QObject::tr("cannot write %1: %2").arg(path, f.errorString());
        return false;
    }
    f.write(csv(plot).toUtf8());
    if (!f.commit()) {
        if (error)
            *error = QObject::tr("cannot write %1: %2").arg(path, f.errorString());
        return false;
    }
    return true;
}

void PlotExport::exportPlotDialog(QCustomPlot* plot, QWidget* parent, const QString& baseName) {
    QString selected;
    QString path = QFileDialog::getSaveFileName(
        parent, QObject::tr("Export plot"), QDir(lastDir()).filePath(baseName + QStringLiteral(".svg")),
        QObject::tr("SVG vector (*.svg);;PDF vector (*.pdf);;PNG image (*.png)"), &selected);
    if (path.isEmpty())
        return;
    if (QFileInfo(path).suffix().isEmpty())
        path += selected.contains(QLatin1String("pdf"))   ? QStringLiteral(".pdf")
                : selected.contains(QLatin1String("png")) ? QStringLiteral(".png")
                                                          : QStringLiteral(".svg");
    rememberDir(path);
    QString error;
    if (!savePlot(plot, path, &error))
        QMessageBox::warning(parent, QObject::tr("Export plot"), error);
}

void PlotExport::exportDataDialog(QCustomPlot* plot, QWidget* parent, const QString& baseName) {
    QString path = QFileDialog::getSaveFileName(
        parent, QObject::tr("Export data"), QDir(lastDir()).filePath(baseName + QStringLiteral(".csv")),
        QObject::tr("CSV (*.csv)"));
    if (path.isEmpty())
        return;
    if (QFileInfo(path).suffix().isEmpty())
        path += QStringLiteral(".csv");
    rememberDir(path);
    QString error;
    if (!saveCsv(plot, path, &error))
        QMessageBox::warning(parent, QObject::tr("Export data"), error);
}

void PlotExport::installContextMenu(QCustomPlot* plot, const QString& baseName) {
    plot->setContextMenuPolicy(Qt::CustomContextMenu);
    QObject::connect(plot, &QWidget::customContextMenuRequested, plot, [plot, baseName](QPoint pos) {
        QMenu menu(plot);
        menu.addAction(QObject::tr("Export plot (SVG, PDF, PNG)…"), plot,
                       [plot, baseName] { exportPlotDialog(plot, plot->window(), baseName); });
        menu.addAction(QObject::tr("Export data (CSV)…"), plot,
                       [plot, baseName] { exportDataDialog(plot, plot->window(), baseName); });
        menu.exec(plot->mapToGlobal(pos));
    });
}

} // namespace isolab
