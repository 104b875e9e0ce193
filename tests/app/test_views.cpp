// The analysis views in the workbench: the transmissibility view shows the core's FRF for the
// design (linear and time), a design change during a time-domain sweep cancels it and the view
// ends with the new design's curve, exports parse, the solve is one undo step.
#include "support/StatusCompare.h"
#include "AnalysisRunner.h"
#include "ExpensiveRunner.h"
#include "FreeResponseView.h"
#include "MainWindow.h"
#include "PlotExport.h"
#include "PotentialEditor.h"
#include "Project.h"
#include "ResultsPanel.h"
#include "SweepView.h"
#include "TransmissibilityView.h"
#include "WindowFixture.h"
#include "docks/AnalysisDocks.h"
#include "model/Model.hpp"
#include "model/ParamPath.hpp"

#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QSpinBox>
#include <QElapsedTimer>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QXmlStreamReader>
#include <QtTest>

using namespace isolab;
using Series = TransmissibilityView::Series;

namespace {
/// driver-seat on a small grid (fast enough for a test).
Design smallDesign(const Design& d, int points = 14) {
    Design s = d;
    s.excitation.points = points;
    s.excitation.fMin = 0.4;
    s.excitation.fMax = 3.0;
    return s;
}

void compareBranch(const QVector<QPointF>& shown, const FrfBranch& core, const char* what) {
    QVERIFY2(shown.size() == static_cast<qsizetype>(core.frequencyHz.size()), what);
    for (qsizetype i = 0; i < shown.size(); ++i) {
        const auto k = static_cast<std::size_t>(i);
        QVERIFY2(std::abs(shown[i].x() - core.frequencyHz[k]) <= 1e-12 * core.frequencyHz[k], what);
        QVERIFY2(std::abs(shown[i].y() - core.transmissibility[k]) <=
                     1e-9 * std::max(1.0, core.transmissibility[k]),
                 qPrintable(QStringLiteral("%1 at %2 Hz: view %3, core %4")
                                .arg(what)
                                .arg(shown[i].x())
                                .arg(shown[i].y())
                                .arg(core.transmissibility[k])));
    }
}

FrfResult coreTime(const Design& d) {
    const Model m = Model::build(d);
    const StaticResult st = analyzeStatics(m);
    FrfOptions o;
    o.method = FrfMethod::Time;
    return timeFrf(m, st, o);
}
} // namespace

class TestViews : public QObject {
    Q_OBJECT
    QTemporaryDir m_dir;

private slots:
    void initTestCase() {
        windowfixture::isolateSettings("test_views");
    }

    void combinedCurveEqualsCore() {
        MainWindow w;
        w.show();
        QVERIFY(w.openFile("example:driver-seat", true));
        Project* p = w.project();
        p->editDesign(smallDesign(p->committedDesign()), "small grid");
        AnalysisDocks* a = w.analysisDocks();
        ExpensiveRunner* r = a->expensiveRunner();
        QElapsedTimer clock;
        clock.start();
        QTRY_VERIFY_WITH_TIMEOUT(r->timeResult() != nullptr, 60000);
        qInfo("time-domain FRF (14 points, up and down): %.2f s in the job, %.2f s from the edit",
              r->timeResult()->seconds, static_cast<double>(clock.elapsed()) / 1000);

        const Design d = p->design();
        const Model m = Model::build(d);
        const StaticResult st = analyzeStatics(m);
        const FrfResult lin = linearFrf(m, st, FrfOptions{});
        TransmissibilityView* v = a->transmissibilityView();
        compareBranch(v->series(Series::CombinedLinear), lin.up, "linear");

        Design alone = d;
        alone.added.clear();
        const Model mo = Model::build(alone);
        const FrfResult linO = linearFrf(mo, analyzeStatics(mo), FrfOptions{});
        compareBranch(v->series(Series::OriginalLinear), linO.up, "original alone");

        const FrfResult t = coreTime(d);
        QCOMPARE(t.status, Status::Ok);
        compareBranch(v->series(Series::TimeUp), t.up, "time up");
        compareBranch(v->series(Series::TimeDown), t.down, "time down");

        // Results rows.
        ResultsPanel* rp = w.resultsPanel();
        QVERIFY2(rp->text("peakT").contains("Hz"), qPrintable(rp->text("peakT")));
        QVERIFY(!rp->text("jumps").isEmpty());
        QVERIFY2(rp->text("onset").contains("Hz"), qPrintable(rp->text("onset")));
        QCOMPARE(rp->text("tExc"), QString("—")); // 5 Hz is outside this grid
        v->findChild<QDoubleSpinBox*>("evaluationFrequency")->setValue(2.0);
        QVERIFY2(rp->text("tExc").contains("at 2 Hz"), qPrintable(rp->text("tExc")));
        qInfo("free response (both systems): %.1f ms", a->freeResponseMs());
    }

    void changeDuringSweepRestartsWithNewDesign() {
        MainWindow w;
        w.show();
        QVERIFY(w.openFile("example:driver-seat", true));
        Project* p = w.project();
        AnalysisDocks* a = w.analysisDocks();
        ExpensiveRunner* r = a->expensiveRunner();
        r->setDebounceMs(0);
        // A longer grid so the first job is surely still running when the design changes.
        p->editDesign(smallDesign(p->committedDesign(), 60), "grid");
        QTRY_VERIFY_WITH_TIMEOUT(r->isRunning(), 5000);
        const int started = r->jobsStarted();
        const quint64 oldGen = r->generation();
        QString error;
        QVERIFY2(p->setParameter("added[0].stiffness", 1500, &error), qPrintable(error));
        QVERIFY(!r->isRunning() || r->generation() != oldGen);
        QVERIFY(r->timeResult() == nullptr);
        // Shrink the grid too, so the restarted job is quick.
        p->editDesign(smallDesign(p->committedDesign(), 12), "grid");
        QTRY_VERIFY_WITH_TIMEOUT(r->timeResult() != nullptr, 60000);
        QVERIFY(r->jobsStarted() > started);
        QCOMPARE(r->timeResult()->generation, r->generation());
        QCOMPARE(r->timeResult()->frf.status, Status::Ok);
        // Let any cancelled job finish: nothing may overwrite the view.
        QTest::qWait(300);
        const Design d = p->design();
        QCOMPARE(getParameter(d, "added[0].stiffness"), 1500.0);
        const FrfResult t = coreTime(d);
        TransmissibilityView* v = a->transmissibilityView();
        compareBranch(v->series(Series::TimeUp), t.up, "time up after change");
        compareBranch(v->series(Series::TimeDown), t.down, "time down after change");
    }

    void cancelButtonStopsTheSweep() {
        MainWindow w;
        QVERIFY(w.openFile("example:driver-seat", true));
        ExpensiveRunner* r = w.analysisDocks()->expensiveRunner();
        r->setDebounceMs(0);
        w.project()->editDesign(smallDesign(w.project()->committedDesign(), 400), "grid");
        QTRY_VERIFY_WITH_TIMEOUT(r->isRunning(), 5000);
        QElapsedTimer clock;
        clock.start();
        r->cancel();
        QTRY_VERIFY_WITH_TIMEOUT(r->timeResult() != nullptr, 10000);
        QCOMPARE(r->timeResult()->frf.status, Status::Cancelled);
        qInfo("cancel took %lld ms", static_cast<long long>(clock.elapsed()));
        QVERIFY(w.analysisDocks()->transmissibilityView()->statusText().contains("cancel"));
    }

    void excitationEditsAreUndoSteps() {
        MainWindow w;
        QVERIFY(w.openFile("example:driver-seat", true));
        Project* p = w.project();
        w.analysisDocks()->expensiveRunner()->setTimeDomainEnabled(false);
        TransmissibilityView* v = w.analysisDocks()->transmissibilityView();
        const int before = p->undoStack()->count();
        auto* fMax = v->findChild<QDoubleSpinBox*>("fMax");
        QVERIFY(fMax);
        fMax->setValue(12.0);
        QCOMPARE(p->design().excitation.fMax, 12.0);
        auto* pts = v->findChild<QSpinBox*>("points");
        pts->setValue(33);
        QCOMPARE(p->design().excitation.points, 33);
        QCOMPARE(p->undoStack()->count(), before + 2);
        QCOMPARE(v->series(Series::CombinedLinear).size(), 33);
        QCOMPARE(v->series(Series::CombinedLinear).back().x(), 12.0);
        p->undoStack()->undo();
        QCOMPARE(p->design().excitation.points, 200);
    }

    void solveIsOneUndoStep() {
        MainWindow w;
        QVERIFY(w.openFile("example:driver-seat", true));
        Project* p = w.project();
        AnalysisDocks* a = w.analysisDocks();
        a->expensiveRunner()->setTimeDomainEnabled(false);
        SweepView* s = a->sweepView();
        s->setParameter("added[0].stiffness");
        QCOMPARE(s->parameter(), QString("added[0].stiffness"));
        const int before = p->undoStack()->count();
        s->setTargetFn(1.2);
        s->solve();
        QTRY_VERIFY_WITH_TIMEOUT(p->undoStack()->count() == before + 1, 10000);
        const auto& op = w.runner()->cheap()->statics.operatingPoint;
        QVERIFY(op);
        QVERIFY2(std::abs(op->fnHz - 1.2) < 1e-6, qPrintable(QString::number(op->fnHz)));

        s->setRange(1000, 3000, 9);
        s->setWithFrf(true);
        QSignalSpy done(a->expensiveRunner(), &ExpensiveRunner::sweepFinished);
        s->run();
        QVERIFY(done.wait(10000));
        QVERIFY2(s->statusText().contains("9 values"), qPrintable(s->statusText()));

        s->setMode(SweepView::Mode::Load);
        QSignalSpy loaded(a->expensiveRunner(), &ExpensiveRunner::loadFinished);
        s->setRange(60, 100, 5);
        s->run();
        QVERIFY(loaded.wait(10000));
        QVERIFY2(s->statusText().contains("5 masses"), qPrintable(s->statusText()));
    }

    void exportsParse() {
        MainWindow w;
        w.show();
        QVERIFY(w.openFile("example:driver-seat", true));
        w.analysisDocks()->expensiveRunner()->setTimeDomainEnabled(false);
        QTest::qWait(50);
        QCustomPlot* t = w.analysisDocks()->transmissibilityView()->plot();
        const QList<QCustomPlot*> all = {t, w.analysisDocks()->freeResponseView()->plot(),
                                         w.potentialEditor()->plot()};
        int i = 0;
        for (QCustomPlot* plot : all) {
            const QString base = m_dir.filePath(QString("plot%1").arg(i++));
            QString error;
            QVERIFY2(PlotExport::savePlot(plot, base + ".svg", &error), qPrintable(error));
            QFile svg(base + ".svg");
            QVERIFY(svg.open(QIODevice::ReadOnly));
            QXmlStreamReader xml(&svg);
            while (!xml.atEnd())
                xml.readNext();
            QVERIFY2(!xml.hasError(), qPrintable(xml.errorString()));
            QVERIFY2(PlotExport::savePlot(plot, base + ".pdf", &error), qPrintable(error));
            QFile pdf(base + ".pdf");
            QVERIFY(pdf.open(QIODevice::ReadOnly));
            QVERIFY(pdf.read(4) == "%PDF");
            QVERIFY2(PlotExport::savePlot(plot, base + ".png", &error), qPrintable(error));
            QVERIFY(!QImage(base + ".png").isNull());
            QVERIFY2(PlotExport::saveCsv(plot, base + ".csv", &error), qPrintable(error));
            QFile csv(base + ".csv");
            QVERIFY(csv.open(QIODevice::ReadOnly | QIODevice::Text));
            const QStringList lines = QString::fromUtf8(csv.readAll()).split('\n', Qt::SkipEmptyParts);
            QVERIFY(lines.size() > 2);
            const int cols = static_cast<int>(lines[0].count(',')) + 1;
            QVERIFY(cols >= 2);
            QCOMPARE(static_cast<int>(lines[1].count(',')) + 1, cols);
        }
        // Transmissibility: two linear curves of 200 points and the harmonic-balance branch (its
        // stable pieces; the rows run to the longest column).
        QFile csv(m_dir.filePath("plot0.csv"));
        QVERIFY(csv.open(QIODevice::ReadOnly | QIODevice::Text));
        const QStringList lines = QString::fromUtf8(csv.readAll()).split('\n', Qt::SkipEmptyParts);
        const auto& hb = w.analysisDocks()->harmonicBalance();
        QVERIFY(hb);
        const auto stable = w.analysisDocks()->transmissibilityView()->series(
            TransmissibilityView::Series::HbStable);
        QCOMPARE(lines.size(), 1 + std::max<qsizetype>(200, stable.size()));
        QVERIFY(lines[0].startsWith("Original alone (linear): Frequency (Hz)"));
        QVERIFY2(lines[0].contains("Combined (harmonic balance): Frequency (Hz)"), qPrintable(lines[0]));
    }

    /// Not a test of behaviour: with ISOLAB_SHOT_DIR set, screenshots after the time domain ends.
    void screenshots() {
        const QString dir = qEnvironmentVariable("ISOLAB_SHOT_DIR");
        if (dir.isEmpty())
            QSKIP("set ISOLAB_SHOT_DIR for screenshots");
        const QStringList files = {"example:driver-seat", ISOLAB_EXAMPLES_DIR "/carrella-qzs.isolab"};
        for (const QString& f : files) {
            MainWindow w;
            w.resize(1400, 900);
            w.show();
            if (!w.openFile(f, true))
                continue;
            ExpensiveRunner* r = w.analysisDocks()->expensiveRunner();
            QElapsedTimer clock;
            clock.start();
            QTRY_VERIFY_WITH_TIMEOUT(r->timeResult() != nullptr, 300000);
            qInfo("%s: time-domain FRF %.1f s (job), %.1f s wall", qPrintable(f), r->timeResult()->seconds,
                  static_cast<double>(clock.elapsed()) / 1000);
            QTest::qWait(200);
            const QString name = QFileInfo(f).baseName().section(':', -1);
            w.grab().save(dir + "/" + name + ".png");
            for (QDockWidget* d : w.analysisDocks()->docks()) {
                d->raise();
                QTest::qWait(100);
                d->grab().save(dir + "/" + name + "-" + d->objectName() + ".png");
            }
        }
    }
};

QTEST_MAIN(TestViews)
#include "test_views.moc"
