// Plots, drags and values as a person meets them (issue 13, items 7, 8, 10, 11, 12, 13, 15, 20,
// 22): every test drives the shown main window with mouse and key events.
#include "AnalysisRunner.h"
#include "CurveViews.h"
#include "ExpensiveRunner.h"
#include "MainWindow.h"
#include "PotentialEditor.h"
#include "Project.h"
#include "ResultsPanel.h"
#include "SweepView.h"
#include "TransmissibilityView.h"
#include "Units.h"
#include "WindowFixture.h"
#include "docks/AnalysisDocks.h"
#include "model/ParamPath.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QPushButton>
#include <QStandardPaths>
#include <QUndoStack>
#include <QtTest>
#include <qcustomplot.h>

#include <cmath>
#include <memory>

using namespace isolab;

namespace {

std::unique_ptr<MainWindow> openShown(const QString& example) {
    auto w = std::make_unique<MainWindow>();
    if (!windowfixture::showExample(*w, windowfixture::kWorkbench, example))
        return nullptr;
    // The time-domain sweep is not what these tests look at: keep them fast.
    w->analysisDocks()->expensiveRunner()->setTimeDomainEnabled(false);
    QCoreApplication::processEvents();
    w->potentialEditor()->plot()->replot();
    return w;
}

double param(const MainWindow& w, const char* path) {
    return getParameter(w.project()->design(), path);
}

/// A wheel turn over a widget, as the mouse sends it (QTest has no wheel helper in Qt 6.4).
void wheel(QWidget* target, QPoint pos, int delta) {
    QWheelEvent e(pos, target->mapToGlobal(pos), QPoint(), QPoint(0, delta), Qt::NoButton,
                  Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(target, &e);
}

/// Every point of every visible graph lies inside the plot's ranges.
bool allPointsInView(QCustomPlot* p, QString* why) {
    for (int g = 0; g < p->graphCount(); ++g) {
        QCPGraph* gr = p->graph(g);
        if (!gr->visible())
            continue;
        const QCPRange xr = gr->keyAxis()->range(), yr = gr->valueAxis()->range();
        for (auto it = gr->data()->constBegin(); it != gr->data()->constEnd(); ++it)
            if (!xr.contains(it->key) || !yr.contains(it->value)) {
                *why = QStringLiteral("%1: (%2, %3) outside x %4…%5, y %6…%7")
                           .arg(gr->name())
                           .arg(it->key)
                           .arg(it->value)
                           .arg(xr.lower)
                           .arg(xr.upper)
                           .arg(yr.lower)
                           .arg(yr.upper);
                return false;
            }
    }
    return true;
}

/// The whole text of a label is visible: one line that fits, or wrapped lines that fit.
bool textFits(const QLabel* l) {
    const QFontMetrics fm(l->font());
    const QRect r = l->contentsRect();
    if (!l->wordWrap())
        return fm.horizontalAdvance(l->text()) <= r.width();
    return fm.boundingRect(QRect(0, 0, r.width(), 100000), Qt::TextWordWrap, l->text()).height() <=
           r.height();
}

QRectF itemRect(QCPItemText* t) {
    return QRectF(t->topLeft->pixelPosition(), t->bottomRight->pixelPosition()).normalized();
}

} // namespace

class TestGuiPlots : public QObject {
    Q_OBJECT

private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    // ---- 7: drags ---------------------------------------------------------------------------
    void shiftMidDragAppliesOnlyToTheMotionAfterIt() {
        auto w = openShown("example:driver-seat");
        QVERIFY(w);
        PotentialEditor* ed = w->potentialEditor();
        QWidget* s = ed->plot();
        const QPoint p0 = windowfixture::pressHandle(ed);
        QTest::mouseMove(s, p0 + QPoint(0, 40));
        const double k40 = param(*w, "added[0].stiffness");
        QTest::mouseMove(s, p0 + QPoint(0, 41));
        const double k41 = param(*w, "added[0].stiffness");
        QVERIFY(k41 > k40);
        // Shift goes down now: the next 10 px count as 1 px.
        QTest::keyPress(s, Qt::Key_Shift);
        {
            // QTest::mouseMove carries no modifiers: send the move a person's mouse sends.
            QMouseEvent m(QEvent::MouseMove, QPointF(p0 + QPoint(0, 50)),
                          s->mapToGlobal(QPointF(p0 + QPoint(0, 50))), Qt::NoButton,
                          Qt::LeftButton, Qt::ShiftModifier);
            QApplication::sendEvent(s, &m);
        }
        const double kFine = param(*w, "added[0].stiffness");
        // No jump back toward the start (the old code applied 0.1 to the whole 50 px offset).
        QVERIFY2(kFine >= k40, qPrintable(QString("%1 after %2").arg(kFine).arg(k40)));
        QVERIFY2(std::abs(kFine - k41) <= 0.01 * k41,
                 qPrintable(QString("fine %1, expected about %2").arg(kFine).arg(k41)));
        QTest::keyRelease(s, Qt::Key_Shift);
        QTest::mouseRelease(s, Qt::LeftButton, Qt::NoModifier, p0 + QPoint(0, 50));
        QCOMPARE(w->project()->undoStack()->count(), 1);
    }

    void handleStaysUnderThePointerAndValuesAreRounded() {
        auto w = openShown("example:driver-seat");
        QVERIFY(w);
        PotentialEditor* ed = w->potentialEditor();
        QWidget* s = ed->plot();
        const QPointF h0 = ed->handlePixel(0);
        const QPoint p0 = h0.toPoint();
        const QPointF grab = QPointF(p0) - h0;
        QTest::mousePress(s, Qt::LeftButton, Qt::NoModifier, p0);
        for (int dy : {15, 37, 64}) {
            QTest::mouseMove(s, p0 + QPoint(0, dy));
            ed->plot()->replot();
            const QPointF h = ed->handlePixel(0) + grab;
            QVERIFY2(std::abs(h.y() - (p0.y() + dy)) <= 1.0 && std::abs(h.x() - p0.x()) <= 1.0,
                     qPrintable(QString("handle at %1,%2, pointer at %3,%4")
                                    .arg(h.x())
                                    .arg(h.y())
                                    .arg(p0.x())
                                    .arg(p0.y() + dy)));
        }
        // Horizontal motion moves the span: rounded to 3 significant digits (not 54.55625 mm).
        QTest::mouseMove(s, p0 + QPoint(-23, 64));
        QTest::mouseRelease(s, Qt::LeftButton, Qt::NoModifier, p0 + QPoint(-23, 64));
        const Design& d = w->project()->committedDesign();
        for (const char* path : {"added[0].stiffness", "added[0].span"}) {
            const double v = getParameter(d, path);
            QVERIFY2(units::roundSignificant(v, 3) == v, qPrintable(QString("%1 = %2").arg(path).arg(v, 0, 'g', 17)));
        }
        QVERIFY(getParameter(d, "added[0].span") < 0.0602);
        QVERIFY(getParameter(d, "added[0].stiffness") > 2000);
    }

    void hoverTooltipSaysWhatEachDirectionChanges() {
        auto w = openShown("example:driver-seat");
        QVERIFY(w);
        PotentialEditor* ed = w->potentialEditor();
        QTest::mouseMove(ed->plot(), ed->handlePixel(0).toPoint() + QPoint(40, 40));
        QVERIFY(ed->plot()->toolTip().isEmpty());
        QTest::mouseMove(ed->plot(), ed->handlePixel(0).toPoint());
        const QString tip = ed->plot()->toolTip();
        QVERIFY2(tip.contains("↕") && tip.contains("Stiffness"), qPrintable(tip));
        QVERIFY2(tip.contains("↔") && tip.contains("Span"), qPrintable(tip));
        QVERIFY2(tip.contains("Shift"), qPrintable(tip));
    }

    // ---- 8: a drag into bistability keeps the well ------------------------------------------
    void operatingPointFollowsItsWellIntoBistability() {
        auto w = openShown("example:driver-seat");
        QVERIFY(w);
        PotentialEditor* ed = w->potentialEditor();
        QWidget* s = ed->plot();
        const QPoint p0 = windowfixture::pressHandle(ed);
        int side = 0, bistableMoves = 0, lastBistable = 0;
        QStringList trace;
        for (int dy = 4; dy <= 240; dy += 4) {
            QTest::mouseMove(s, p0 + QPoint(0, dy));
            const auto r = w->runner()->cheap();
            QVERIFY(r);
            if (!r->statics.operatingPoint) {
                trace << "none";
                continue;
            }
            const double q = r->statics.operatingPoint->q;
            trace << QString::number(q * 1e3, 'f', 2);
            if (r->statics.stability != StabilityClass::Bistable)
                continue;
            ++bistableMoves;
            lastBistable = dy;
            const int now = q > 0 ? 1 : -1;
            if (side == 0)
                side = now;
            QVERIFY2(now == side, qPrintable("operating point (mm) per move: " + trace.join(' ')));
        }
        QVERIFY2(bistableMoves >= 10, qPrintable(trace.join(' ')));
        // Back into bistability (past designs without a stable equilibrium) and release there:
        // still the same well, and the committed design keeps it.
        QTest::mouseMove(s, p0 + QPoint(0, lastBistable));
        QTest::mouseRelease(s, Qt::LeftButton, Qt::NoModifier, p0 + QPoint(0, lastBistable));
        const auto r = w->runner()->cheap();
        QVERIFY2(r->statics.operatingPoint && (r->statics.operatingPoint->q > 0 ? 1 : -1) == side,
                 qPrintable(trace.join(' ')));
    }

    // ---- 10: studies ------------------------------------------------------------------------
    void studiesOfferNamedParametersAroundTheCurrentValue() {
        auto w = openShown("example:driver-seat");
        QVERIFY(w);
        QVERIFY(w->openFile("example:carrella-qzs", true)); // same paths, other values
        QCoreApplication::processEvents();
        SweepView* sv = w->analysisDocks()->sweepView();
        auto* combo = sv->findChild<QComboBox*>("parameter");
        QVERIFY(combo);
        QVERIFY2(!combo->currentText().contains("added["), qPrintable(combo->currentText()));
        QCOMPARE(combo->currentText(), QString("oblique springs ko · Stiffness (N/mm)"));
        for (int i = 0; i < combo->count(); ++i)
            QVERIFY2(!combo->itemText(i).contains('[') && !combo->itemText(i).contains("(SI)"),
                     qPrintable(combo->itemText(i)));
        // 4950 N/m = 4.95 N/mm lies inside the default range, which is in N/mm.
        QVERIFY2(sv->rangeFrom() < 4950 && sv->rangeTo() > 4950,
                 qPrintable(QString("%1 … %2").arg(sv->rangeFrom()).arg(sv->rangeTo())));
        // Pick the span with the keyboard: the range follows, in mm.
        combo->setFocus();
        const int span = combo->findData("added[0].span");
        QVERIFY(span >= 0);
        while (combo->currentIndex() != span) {
            const int before = combo->currentIndex();
            QTest::keyClick(combo, before < span ? Qt::Key_Down : Qt::Key_Up);
            QVERIFY(combo->currentIndex() != before);
        }
        QCOMPARE(sv->parameter(), QString("added[0].span"));
        QVERIFY(sv->rangeFrom() < 0.05 && sv->rangeTo() > 0.05);
        QList<QDoubleSpinBox*> boxes;
        for (auto* b : sv->findChildren<QDoubleSpinBox*>())
            if (b->suffix() == " mm")
                boxes << b;
        QCOMPARE(boxes.size(), 2);
        QPushButton* run = nullptr;
        for (auto* b : sv->findChildren<QPushButton*>())
            if (b->text() == "Run")
                run = b;
        QVERIFY(run);
        w->analysisDocks()->docks()[2]->raise();
        QSignalSpy done(w->analysisDocks()->expensiveRunner(), &ExpensiveRunner::sweepFinished);
        QTest::mouseClick(run, Qt::LeftButton);
        QVERIFY(done.wait(20000));
        QCoreApplication::processEvents();
        QCustomPlot* p = sv->plot();
        QCOMPARE(p->xAxis->label(), QString("oblique springs ko · Span (mm)"));
        const QCPRange xr = p->xAxis->range();
        QVERIFY2(xr.contains(50.0) && xr.lower >= 24 && xr.upper <= 101,
                 qPrintable(QString("%1 … %2").arg(xr.lower).arg(xr.upper)));
        // The current value is marked on the plot.
        bool marked = false;
        for (int i = 0; i < p->itemCount(); ++i)
            if (auto* l = qobject_cast<QCPItemStraightLine*>(p->item(i)))
                marked = marked || (l->visible() && std::abs(l->point1->coords().x() - 50.0) < 1e-9);
        QVERIFY(marked);
    }

    // ---- 11: potentials relative to the operating point ------------------------------------
    void potentialsAreDrawnRelativeToTheOperatingPoint() {
        for (const char* ex : {"example:lacoste", "example:horizontal-zero-length"}) {
            auto w = openShown(ex);
            QVERIFY(w);
            PotentialEditor* ed = w->potentialEditor();
            const auto r = w->runner()->cheap();
            QVERIFY(r->statics.operatingPoint);
            const double qop = r->statics.operatingPoint->q;
            QCOMPARE(ed->referenceQ(), qop);
            QCPGraph* total = ed->plot()->graph(2);
            double lo = 1e300, hi = -1e300;
            for (auto it = total->data()->constBegin(); it != total->data()->constEnd(); ++it) {
                lo = std::min(lo, it->value);
                hi = std::max(hi, it->value);
            }
            // The total's minimum is the operating point: 0 there (not an offset of joules).
            QVERIFY2(std::abs(lo) <= 1e-3 * (hi - lo), qPrintable(QString("%1: min %2 of %3").arg(ex).arg(lo).arg(hi)));
            // The view is fitted on the total (and the handles, when they are near): the well
            // is not squashed into a line.
            const QCPRange yr = ed->plot()->yAxis->range();
            QVERIFY2(yr.size() < 6.0 * (hi - lo) && yr.contains(lo) && yr.contains(hi),
                     qPrintable(QString("%1: y %2…%3, total %4…%5").arg(ex).arg(yr.lower).arg(yr.upper).arg(lo).arg(hi)));
            // The handle is on screen, where it can be grabbed.
            for (int i = 0; i < ed->handles().size(); ++i)
                QVERIFY(ed->plot()->axisRect()->rect().contains(ed->handlePixel(i).toPoint()));
        }
    }

    // ---- 12: auto-range follows the design until the user zooms ---------------------------
    void autoRangeFollowsTheDesignUntilTheUserZooms() {
        auto w = openShown("example:driver-seat");
        QVERIFY(w);
        Project* p = w->project();
        QCustomPlot* pot = w->potentialEditor()->plot();
        QCustomPlot* fs = w->forceStiffnessView()->plot();
        QVERIFY(p->setParameters({{"range[0]", -0.005}, {"range[1]", 0.005}}));
        QCoreApplication::processEvents();
        for (QCustomPlot* plot : {pot, fs}) {
            const QCPRange x = plot->xAxis->range();
            QVERIFY2(std::abs(x.lower + 5) < 1e-9 && std::abs(x.upper - 5) < 1e-9,
                     qPrintable(QString("%1 … %2").arg(x.lower).arg(x.upper)));
        }
        // An extreme value and its undo: the y-axis comes back.
        const QCPRange y0 = pot->yAxis->range();
        QVERIFY(p->setParameter("added[0].stiffness", 1e12));
        QCoreApplication::processEvents();
        QVERIFY(pot->yAxis->range().size() > 1e3 * y0.size());
        p->undoStack()->undo();
        QCoreApplication::processEvents();
        QVERIFY2(std::abs(pot->yAxis->range().lower - y0.lower) <= 1e-9 * y0.size() &&
                     std::abs(pot->yAxis->range().upper - y0.upper) <= 1e-9 * y0.size(),
                 qPrintable(QString("%1 … %2 vs %3 … %4")
                                .arg(pot->yAxis->range().lower)
                                .arg(pot->yAxis->range().upper)
                                .arg(y0.lower)
                                .arg(y0.upper)));
        // A click on the background is not a zoom: still following.
        const QPoint mid = pot->axisRect()->rect().center() + QPoint(0, 60);
        QTest::mouseClick(pot, Qt::LeftButton, Qt::NoModifier, mid);
        QVERIFY(w->potentialEditor()->isAutoFit());
        // The wheel zooms by hand: design changes keep that view.
        for (QCustomPlot* plot : {pot, fs})
            wheel(plot, plot->axisRect()->rect().center(), 120);
        const QCPRange zoomedPot = pot->xAxis->range(), zoomedFs = fs->xAxis->range();
        QVERIFY(zoomedPot.size() < 9.99);
        QVERIFY(p->setParameters({{"range[0]", -0.006}, {"range[1]", 0.006}}));
        QCoreApplication::processEvents();
        QCOMPARE(pot->xAxis->range().lower, zoomedPot.lower);
        QCOMPARE(fs->xAxis->range().upper, zoomedFs.upper);
        // A double-click fits again and follows from then on.
        for (QCustomPlot* plot : {pot, fs})
            QTest::mouseDClick(plot, Qt::LeftButton, Qt::NoModifier, plot->axisRect()->rect().center() + QPoint(0, 60));
        QCoreApplication::processEvents();
        for (QCustomPlot* plot : {pot, fs})
            QVERIFY2(std::abs(plot->xAxis->range().upper - 6) < 1e-9,
                     qPrintable(QString::number(plot->xAxis->range().upper)));
    }

    // ---- 13: transmissibility shows every curve point ---------------------------------------
    void transmissibilityShowsEveryPointOfABistableDesign() {
        auto w = openShown("example:driver-seat");
        QVERIFY(w);
        QVERIFY(w->project()->setParameter("added[0].stiffness", 4000));
        QCoreApplication::processEvents();
        QCOMPARE(w->runner()->cheap()->statics.stability, StabilityClass::Bistable);
        TransmissibilityView* t = w->analysisDocks()->transmissibilityView();
        t->plot()->replot();
        QString why;
        QVERIFY2(allPointsInView(t->plot(), &why), qPrintable(why));
        QCheckBox* db = nullptr;
        for (auto* c : t->findChildren<QCheckBox*>())
            if (c->text() == "dB")
                db = c;
        QVERIFY(db);
        QTest::mouseClick(db, Qt::LeftButton);
        QVERIFY(t->isDb());
        QVERIFY2(allPointsInView(t->plot(), &why), qPrintable(why));
    }

    // ---- 15: no clipped or covered text ---------------------------------------------------
    void textIsNeitherClippedNorCovered() {
        auto w = openShown("example:carrella-qzs");
        QVERIFY(w);
        TransmissibilityView* t = w->analysisDocks()->transmissibilityView();
        t->clearTime("time domain: waiting for the drag to end · 12 points not converged · "
                     "no jump in range");
        // The readout with all four curves, at the hover position.
        QTest::mouseMove(t->plot(), t->plot()->axisRect()->rect().center());
        QCoreApplication::processEvents();
        for (const char* name : {"readout", "status"}) {
            auto* l = t->findChild<QLabel*>(name);
            QVERIFY(l && !l->text().isEmpty());
            QVERIFY2(textFits(l), qPrintable(QString("%1 cut: %2 (%3 px wide)").arg(name, l->text()).arg(l->width())));
        }
        QCustomPlot* tp = t->plot();
        tp->replot();
        QCPItemText* onset = nullptr;
        for (int i = 0; i < tp->itemCount(); ++i)
            if (auto* x = qobject_cast<QCPItemText*>(tp->item(i)); x && x->text().startsWith("isolation from"))
                onset = x;
        QVERIFY(onset && onset->visible());
        QVERIFY(!itemRect(onset).intersects(tp->legend->outerRect()));
        // Jump labels near the top of the frequency range stay inside the axes ("jump u").
        FrfResult time = *w->analysisDocks()->linearCombined();
        time.method = FrfMethod::Time;
        time.hasDown = true;
        time.down = time.up;
        time.summary.jumpUpHz = 18.0;
        time.summary.jumpDownHz = 0.21;
        t->setTime(time);
        tp->replot();
        for (int i = 0; i < tp->itemCount(); ++i)
            if (auto* x = qobject_cast<QCPItemText*>(tp->item(i)); x && x->visible() && x->text().startsWith("jump"))
                QVERIFY2(QRectF(tp->axisRect()->rect()).contains(itemRect(x)),
                         qPrintable(x->text()));
        // Legends beside the data, not over it.
        QCustomPlot* fs = w->forceStiffnessView()->plot();
        fs->replot();
        QVERIFY(!fs->legend->outerRect().intersects(fs->axisRect()->rect()));
        // Every entry whole, side by side without overlap ("Stiffness K (total" was cut).
        for (QCustomPlot* plot : {fs, w->fnAmplitudeView()->plot()}) {
            plot->replot();
            QList<QRect> seen;
            for (QCPLayoutElement* e : plot->legend->elements(false)) {
                if (!e)
                    continue; // an empty cell of the grid
                const QRect r = e->outerRect();
                QVERIFY(plot->rect().contains(r));
                QVERIFY(!r.intersects(plot->axisRect()->rect()));
                for (const QRect& o : seen)
                    QVERIFY(!r.intersects(o));
                seen << r;
            }
            int entries = 0; // itemCount() counts the grid's cells, empty ones too
            for (int g = 0; g < plot->graphCount(); ++g)
                entries += plot->legend->itemWithPlottable(plot->graph(g)) != nullptr;
            QCOMPARE(seen.size(), entries);
        }
        SweepView* sv = w->analysisDocks()->sweepView();
        sv->setMode(SweepView::Mode::Load);
        QSignalSpy loaded(w->analysisDocks()->expensiveRunner(), &ExpensiveRunner::loadFinished);
        sv->setRange(15, 25, 5);
        sv->run();
        QVERIFY(loaded.wait(20000));
        sv->plot()->replot();
        QVERIFY(sv->plot()->legend->visible());
        QVERIFY(!sv->plot()->legend->outerRect().intersects(sv->plot()->axisRect()->rect()));
    }

    // ---- 20: a click on the transmissibility plot sets the "T at" box ------------------------
    void clickOnTheTransmissibilityPlotSetsTheTAtBox() {
        auto w = openShown("example:driver-seat");
        QVERIFY(w);
        TransmissibilityView* t = w->analysisDocks()->transmissibilityView();
        QCustomPlot* p = t->plot();
        p->replot();
        auto* box = t->findChild<QDoubleSpinBox*>("evaluationFrequency");
        QVERIFY(box);
        for (Qt::MouseButton b : {Qt::RightButton, Qt::LeftButton}) {
            const QPoint at(int(p->xAxis->coordToPixel(b == Qt::RightButton ? 2.0 : 0.7)),
                            p->axisRect()->rect().center().y());
            // The frequency under the pointer, to 3 significant digits.
            const double f = units::roundSignificant(p->xAxis->pixelToCoord(at.x()), 3);
            QTest::mouseMove(p, at);
            QTest::mouseClick(p, b, Qt::NoModifier, at);
            QVERIFY2(std::abs(box->value() - f) <= 1e-6 * f, qPrintable(QString("%1 vs %2").arg(box->value()).arg(f)));
            // Leaving the plot: the readout shows the box's frequency.
            QTest::mouseMove(p, QPoint(2, 2));
            QVERIFY2(t->readoutText().startsWith(QString("T at %1 Hz").arg(box->value(), 0, 'g', 4)),
                     qPrintable(t->readoutText()));
            // The results panel reads T at that frequency.
            QVERIFY2(w->resultsPanel()->text("tExc").contains(QString("%1 Hz").arg(box->value(), 0, 'g', 3)),
                     qPrintable(w->resultsPanel()->text("tExc")));
        }
    }

    // ---- 22: round-off prints as 0 ----------------------------------------------------------
    void roundOffPrintsAsZero() {
        QCOMPARE(units::format(1.255e-13 * M_PI / 180, units::forCoordinate(Coordinate::Rotation), 4,
                               1e-9),
                 QString("0°"));
        QCOMPARE(units::format(3.469e-18, {"mm", 1e3}, 4, 1e-10), QString("0\u202Fmm"));
        QCOMPARE(units::format(2.5e-6, {"mm", 1e3}, 4, 1e-10), QString("0.002500\u202Fmm"));
        QCOMPARE(units::roundSignificant(0.05455625, 3), 0.0546);
        QCOMPARE(units::roundSignificant(2378.41, 3), 2380.0);
        QCOMPARE(units::roundSignificant(-0.0012345, 2), -0.0012);
        for (const char* ex : {"example:horizontal-pendulum", "example:driver-seat",
                               "example:carrella-qzs", "example:lacoste"}) {
            auto w = openShown(ex);
            QVERIFY(w);
            for (const char* row : {"q", "qzs", "escape"}) {
                const QString text = w->resultsPanel()->text(row);
                QVERIFY2(!text.contains("e-"), qPrintable(QString("%1 %2: %3").arg(ex, row, text)));
            }
        }
    }
};

QTEST_MAIN(TestGuiPlots)
#include "test_gui_plots.moc"
