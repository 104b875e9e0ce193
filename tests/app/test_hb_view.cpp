// The nonlinear transmissibility follows the mouse (issue 16): the harmonic-balance branch is a
// cheap result, redrawn on every move of a drag, with its folds marked; the time domain draws
// over it as its check; the excitation editor switches to a force. Real mouse and key events on
// the shown window, offscreen.
#include "docks/AnalysisDocks.h"
#include "AnalysisRunner.h"
#include "ExcitationBar.h"
#include "ExpensiveRunner.h"
#include "Project.h"
#include "ResultsPanel.h"
#include "StrokePlot.h"
#include "TransmissibilityView.h"
#include "WindowFixture.h"
#include "analysis/Dynamics.hpp"
#include "model/Model.hpp"
#include "model/ParamPath.hpp"

#include <QComboBox>
#include <QUndoStack>
#include <QtTest>
#include <qcustomplot.h>

#include <cmath>

using namespace isolab;
using namespace windowfixture;
using Series = TransmissibilityView::Series;

namespace {
/// The harmonic-balance branch of a design, computed here from the core (what the view must show).
/// `stepScale` 4 is what a drag uses (the coarser continuation step, refined on release).
FrfResult coreHb(const Design& d, double stepScale = 1) {
    const Model m = Model::build(d);
    const StaticResult st = analyzeStatics(m);
    FrfOptions o;
    o.method = FrfMethod::HarmonicBalance;
    o.harmonics = d.excitation.harmonics;
    o.hbStepScale = stepScale;
    return harmonicBalanceFrf(m, st, o);
}

QVector<QPointF> points(const FrfBranch& b) {
    QVector<QPointF> out;
    for (std::size_t i = 0; i < b.frequencyHz.size(); ++i)
        out.push_back({b.frequencyHz[i], b.transmissibility[i]});
    return out;
}

/// Oblique-spring stiffness of carrella-qzs below which its 1 mm response has no fold (found by
/// the core in the test, not assumed): the largest of a few trial values without folds.
double foldFreeStiffness(const Design& d0) {
    for (double k : {4000.0, 3000.0, 2000.0, 1000.0, 500.0, 250.0}) {
        Design d = d0;
        setParameter(d, "added[0].stiffness", k);
        if (coreHb(d).folds.empty())
            return k;
    }
    return 0;
}
} // namespace

class TestHbView : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { isolateSettings("test_hb_view"); }

    void dragAcrossTheJumpMovesTheFolds() {
        MainWindow w;
        QVERIFY(showExample(w, kWorkbench, QStringLiteral("example:carrella-qzs")));
        w.analysisDocks()->expensiveRunner()->setTimeDomainEnabled(false);
        Project* p = w.project();
        TransmissibilityView* t = w.analysisDocks()->transmissibilityView();
        // Start where the response has no fold; the example's own stiffness has two.
        QVERIFY2(!coreHb(p->committedDesign()).folds.empty(), "carrella-qzs should have folds");
        const double kLow = foldFreeStiffness(p->committedDesign());
        QVERIFY2(kLow > 0, "no fold-free stiffness found");
        QVERIFY(p->setParameter("added[0].stiffness", kLow));
        QCoreApplication::processEvents();
        QVERIFY(t->markers().empty());
        const QVector<QPointF> before = t->series(Series::Hb);
        QCOMPARE(before, points(coreHb(p->committedDesign()).up));
        const int undoBefore = p->undoStack()->count();

        PotentialEditor* ed = w.potentialEditor();
        QCOMPARE(ed->handles()[0].yPath, QString("added[0].stiffness"));
        const QPoint p0 = pressHandle(ed);
        QVERIFY(ed->isDragging());
        // The drag scales the added potential (∝ stiffness) so it follows the pointer: the pixel
        // of energy y0·k/kLow gives stiffness k. Move in steps up to 3 kLow, where it folds.
        const QCPAxis* ya = ed->plot()->yAxis;
        const double y0 = ya->pixelToCoord(ed->handlePixel(0).y());
        const double dy = ya->pixelToCoord(p0.y()) - y0; // the press is the handle's pixel
        QList<double> firstFold;
        int withFolds = 0;
        const int steps = 12;
        for (int i = 1; i <= steps; ++i) {
            const double k = kLow + 2 * kLow * i / steps;
            const QPoint at(p0.x(), int(std::lround(ya->coordToPixel(y0 * k / kLow + dy))));
            QTest::mouseMove(ed->plot(), at);
            QVERIFY(p->isPreviewing());
            // The view shows the branch of the previewed design, whatever it is, at the drag's
            // coarser step: the nonlinear curve, never the linear one.
            const auto hb = coreHb(p->design(), 4);
            QCOMPARE(t->series(Series::Hb), points(hb.up));
            const auto m = t->markers();
            QCOMPARE(m.size(), hb.folds.size());
            if (!m.empty()) {
                ++withFolds;
                firstFold << m.front().first;
                QVERIFY2(m.front().second.startsWith("jump"), qPrintable(m.front().second));
                // Documentation image of the drag (README), when asked for: the nonlinear curve
                // with its folds, mid-drag.
                if (i == steps - 2 && !qEnvironmentVariableIsEmpty("ISOLAB_SHOT_DIR")) {
                    QCoreApplication::processEvents();
                    w.grab().save(qEnvironmentVariable("ISOLAB_SHOT_DIR") + "/drag-hb-carrella-qzs.png");
                }
            }
        }
        QVERIFY2(withFolds >= 2, qPrintable(QString("folds in %1 of %2 steps").arg(withFolds).arg(steps)));
        // They move with the mouse: the lowest fold frequency differs between the last steps.
        QVERIFY2(firstFold.front() != firstFold.back(),
                 qPrintable(QString("fold stayed at %1 Hz").arg(firstFold.front())));
        QTest::mouseRelease(ed->plot(), Qt::LeftButton, Qt::NoModifier,
                            QPoint(p0.x(), int(std::lround(ya->coordToPixel(3 * y0 + dy)))));
        QCOMPARE(p->undoStack()->count(), undoBefore + 1);
        QVERIFY(!t->markers().empty());
        // Refined on release: the full-step branch of the committed design.
        QCOMPARE(t->series(Series::Hb), points(coreHb(p->committedDesign()).up));
        p->undoStack()->undo();
        QCoreApplication::processEvents();
        QCOMPARE(getParameter(p->committedDesign(), "added[0].stiffness"), kLow);
        QCOMPARE(t->series(Series::Hb), before);
        QVERIFY(t->markers().empty());
    }

    void timeDomainOverlayAgreesWithTheCurve() {
        MainWindow w;
        QVERIFY(showExample(w, kWorkbench, QStringLiteral("example:carrella-qzs")));
        ExpensiveRunner* r = w.analysisDocks()->expensiveRunner();
        r->setDebounceMs(0);
        r->startNow();
        QTRY_VERIFY_WITH_TIMEOUT(r->timeResult() != nullptr, 120000);
        const FrfResult& time = r->timeResult()->frf;
        QCOMPARE(time.status, Status::Ok);
        const auto& hb = w.analysisDocks()->harmonicBalance();
        QVERIFY(hb);
        TransmissibilityView* t = w.analysisDocks()->transmissibilityView();
        QVERIFY(!t->series(Series::TimeUp).isEmpty());
        QVERIFY(!t->series(Series::HbStable).isEmpty());
        QVERIFY(!t->series(Series::HbUnstable).isEmpty()); // the middle branch, dashed
        for (auto [h, s] : {std::pair{hb->summary.jumpDownHz, time.summary.jumpDownHz},
                            std::pair{hb->summary.jumpUpHz, time.summary.jumpUpHz}}) {
            QVERIFY(h && s);
            QVERIFY2(std::abs(*h / *s - 1) < 3e-3, qPrintable(QString("HB %1 Hz, time %2 Hz").arg(*h).arg(*s)));
        }
        // The results panel gives both, labelled.
        QVERIFY2(w.resultsPanel()->text("jumpsHb").contains("↓"), qPrintable(w.resultsPanel()->text("jumpsHb")));
        QVERIFY2(w.resultsPanel()->text("jumps").contains("↓"), qPrintable(w.resultsPanel()->text("jumps")));
        QVERIFY(w.resultsPanel()->text("strokePeak").contains("mm"));
        // The stroke plot shows the same branch's stroke, and the design's limit.
        const auto stroke = t->strokePlot()->curve(StrokePlot::Curve::HbStable);
        QVERIFY(!stroke.isEmpty());
        QVERIFY(t->strokePlot()->limitShown().has_value());
    }

    void forceExcitationChosenInTheEditor() {
        MainWindow w;
        QVERIFY(showExample(w, kWorkbench, QStringLiteral("example:carrella-qzs")));
        w.analysisDocks()->expensiveRunner()->setTimeDomainEnabled(false);
        Project* p = w.project();
        TransmissibilityView* t = w.analysisDocks()->transmissibilityView();
        QVERIFY(t->plot()->yAxis->label().startsWith("Transmissibility"));
        const QVector<QPointF> base = t->series(Series::Hb);
        auto* kind = t->findChild<QComboBox*>("excitationKind");
        QVERIFY(kind && kind->isVisible());
        const int undo0 = p->undoStack()->count();
        // The user tabs to the combo box and picks "Force" with the arrow key.
        kind->setFocus(Qt::TabFocusReason);
        QTest::keyClick(kind, Qt::Key_Down);
        QCoreApplication::processEvents();
        QCOMPARE(p->design().excitation.kind, ExcitationKind::Force);
        QCOMPARE(p->undoStack()->count(), undo0 + 1);
        QVERIFY(p->design().excitation.force > 0);
        QVERIFY2(t->plot()->yAxis->label().startsWith("Force transmissibility"),
                 qPrintable(t->plot()->yAxis->label()));
        // The curve is the force transmissibility of the core's branch for that force.
        QCOMPARE(t->series(Series::Hb), points(coreHb(p->design()).up));
        QVERIFY(t->series(Series::Hb) != base);
        // The force box replaces the amplitude box.
        QVERIFY(t->findChild<QWidget*>("force")->isVisible());
        QVERIFY(!t->findChild<QWidget*>("amplitude")->isVisible());
        p->undoStack()->undo();
        QCoreApplication::processEvents();
        QCOMPARE(p->design().excitation.kind, ExcitationKind::Base);
        QVERIFY(t->plot()->yAxis->label().startsWith("Transmissibility"));
        QCOMPARE(t->series(Series::Hb), base);
        QCOMPARE(kind->currentIndex(), 0);
    }

    void harmonicsAreAnUndoableEdit() {
        MainWindow w;
        QVERIFY(showExample(w, kWorkbench, QStringLiteral("example:carrella-qzs")));
        w.analysisDocks()->expensiveRunner()->setTimeDomainEnabled(false);
        Project* p = w.project();
        auto* h = w.analysisDocks()->transmissibilityView()->findChild<QSpinBox*>("harmonics");
        QVERIFY(h);
        QCOMPARE(h->value(), kDefaultHarmonics);
        h->setFocus();
        h->selectAll();
        QTest::keyClicks(h, "3");
        QTest::keyClick(h, Qt::Key_Return);
        QCOMPARE(p->design().excitation.harmonics, 3);
        QCOMPARE(w.analysisDocks()->harmonicBalance()->harmonics, 3);
        p->undoStack()->undo();
        QCOMPARE(p->design().excitation.harmonics, kDefaultHarmonics);
        QCOMPARE(h->value(), kDefaultHarmonics);
    }
};

QTEST_MAIN(TestHbView)
#include "test_hb_view.moc"
