// Drag latency: synthetic mouse moves on the potential editor's handle; each move previews the
// design, recomputes every cheap result (curves, statics, fn vs amplitude at 40 amplitudes,
// original alone, the linear FRFs and the harmonic-balance branch with its stability) and
// replots every cheap view (potentials, force & stiffness, fn vs amplitude, transmissibility and
// stroke, results panel); the time domain waits for the release. Run: QT_QPA_PLATFORM=offscreen build/tests/bench/isolab_gui_bench [example]
#include "docks/AnalysisDocks.h"
#include "MainWindow.h"
#include "PotentialEditor.h"
#include "CurveViews.h"

#include <QApplication>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QTest>
#include <qcustomplot.h>

#include <algorithm>
#include <cstdio>
#include <vector>

int main(int argc, char** argv) {
    qputenv("QT_QPA_PLATFORM", qgetenv("QT_QPA_PLATFORM").isEmpty() ? "offscreen"
                                                                     : qgetenv("QT_QPA_PLATFORM"));
    QApplication app(argc, argv);
    const QString example = argc > 1 ? QString::fromLocal8Bit(argv[1]) : "example:driver-seat";
    isolab::MainWindow w;
    w.resize(1400, 900);
    w.show();
    if (!w.openFile(example, true)) {
        std::fprintf(stderr, "cannot open %s\n", qPrintable(example));
        return 2;
    }
    QApplication::processEvents();
    // Which tabs are shown matters (a hidden tab waits): say so with the figures.
    QStringList shown;
    for (auto* d : w.findChildren<QDockWidget*>())
        if (d->isVisible() && !d->visibleRegion().isEmpty())
            shown << d->windowTitle();
    std::printf("docks shown: %s\n", qPrintable(shown.join(", ")));
    auto* ed = w.potentialEditor();
    ed->plot()->replot();
    if (ed->handles().isEmpty()) {
        std::fprintf(stderr, "%s has no drag handle\n", qPrintable(example));
        return 2;
    }
    const QPoint p0 = ed->handlePixel(0).toPoint();
    QWidget* surface = ed->plot();
    QTest::mousePress(surface, Qt::LeftButton, Qt::NoModifier, p0);
    std::vector<double> ms, hbMs;
    const int moves = 200;
    for (int i = 1; i <= moves; ++i) {
        QElapsedTimer t;
        t.start();
        // Up and down by up to 40 px: the stiffness changes by up to ±19 %.
        const int dy = static_cast<int>(40.0 * std::sin(i * 0.07));
        QTest::mouseMove(surface, p0 + QPoint(0, dy));
        // The views queue their replots; processing events draws them (each plot once).
        QApplication::processEvents();
        ms.push_back(t.nsecsElapsed() / 1e6);
        hbMs.push_back(w.analysisDocks()->harmonicBalanceMs());
    }
    QTest::mouseRelease(surface, Qt::LeftButton, Qt::NoModifier, p0);
    std::sort(ms.begin(), ms.end());
    std::sort(hbMs.begin(), hbMs.end());
    std::printf("%s: %d moves with the harmonic-balance branch in every move, median %.2f ms, "
                "p95 %.2f ms, max %.2f ms (of which HB median %.2f ms)\n",
                qPrintable(example), moves, ms[ms.size() / 2], ms[ms.size() * 95 / 100], ms.back(),
                hbMs[hbMs.size() / 2]);
    return 0;
}
