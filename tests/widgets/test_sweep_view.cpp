// The sweep view alone (no main window): a driver-seat design, a sweep computed by the core in
// the test, shown offscreen at a fixed size. It must plot exactly the points it was given (in
// the parameter's display unit), draw nothing for an empty or NaN result without breaking its
// axes, ask for the study its controls show when Run is clicked, and zoom / fit by the mouse.
#include "SweepView.h"
#include "model/ParamPath.hpp"
#include "support/Designs.h"

#include <QApplication>
#include <QPushButton>
#include <QWheelEvent>
#include <QtTest>
#include <qcustomplot.h>

#include <cmath>

using namespace isolab;

namespace {

const QString kPath = QStringLiteral("added[0].stiffness");
// The oblique springs' rate is shown in N/mm (a spring rate: N/m ÷ 1000).
constexpr double kShownPerSI = 1e-3;

QCPGraph* graphNamed(QCustomPlot* p, const QString& name) {
    for (int i = 0; i < p->graphCount(); ++i)
        if (p->graph(i)->name() == name)
            return p->graph(i);
    return nullptr;
}

int finitePoints(const QCPGraph* g) {
    int n = 0;
    for (auto it = g->data()->constBegin(); it != g->data()->constEnd(); ++it)
        n += std::isfinite(it->key) && std::isfinite(it->value);
    return n;
}

bool finite(const QCPRange& r) {
    return std::isfinite(r.lower) && std::isfinite(r.upper) && r.upper > r.lower;
}

} // namespace

class TestSweepView : public QObject {
    Q_OBJECT

    Design m_design = test::driverSeat();
    SweepView* m_view = nullptr;

    QCustomPlot* plot() const { return m_view->plot(); }
    QCPGraph* fn() const { return graphNamed(plot(), QStringLiteral("fn (stable)")); }
    QCPGraph* unstable() const { return graphNamed(plot(), QStringLiteral("unstable")); }

private slots:
    void init() {
        m_view = new SweepView;
        m_view->resize(900, 520);
        m_view->setDesign(m_design);
        m_view->setParameter(kPath);
        m_view->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_view));
        QVERIFY(fn() && unstable());
    }
    void cleanup() {
        delete m_view;
        m_view = nullptr;
    }

    void plotsThePointsItWasGiven() {
        // 0 N/m is no valid oblique spring: reported as not ok, drawn among the unstable.
        const SweepResult r = sweepParameter(m_design, kPath.toStdString(), 0, 3000, 7);
        std::vector<const SweepPoint*> good, bad;
        for (const SweepPoint& p : r.points)
            (p.ok && p.stable ? good : bad).push_back(&p);
        QVERIFY(good.size() >= 4 && !bad.empty());
        m_view->setSweep(r);
        QTest::qWait(20);

        QCOMPARE(fn()->data()->size(), int(good.size()));
        auto it = fn()->data()->constBegin();
        for (const SweepPoint* p : good) {
            QVERIFY(std::abs(it->key - p->value * kShownPerSI) < 1e-12 * std::max(1.0, p->value));
            QCOMPARE(it->value, p->fnHz);
            ++it;
        }
        QCOMPARE(unstable()->data()->size(), int(bad.size()));
        QCOMPARE(unstable()->data()->constBegin()->key, bad.front()->value * kShownPerSI);
        QCOMPARE(m_view->statusText(),
                 QStringLiteral("%1 values, %2 stable").arg(r.points.size()).arg(good.size()));
        // The fit shows every point.
        for (const SweepPoint* p : good) {
            QVERIFY(plot()->xAxis->range().contains(p->value * kShownPerSI));
            QVERIFY(plot()->yAxis->range().contains(p->fnHz));
        }
    }

    void emptyAndNaNDrawNothing() {
        // First a real result, so "nothing" is not simply the initial state.
        m_view->setSweep(sweepParameter(m_design, kPath.toStdString(), 1000, 3000, 3));
        QCOMPARE(fn()->data()->size(), 3);

        SweepResult empty;
        empty.param = kPath.toStdString();
        m_view->setSweep(empty);
        QCOMPARE(fn()->data()->size(), 0);
        QCOMPARE(unstable()->data()->size(), 0);
        QVERIFY(!plot()->grab().isNull()); // renders

        SweepResult nan;
        nan.param = kPath.toStdString();
        for (double v : {1000.0, 2000.0}) {
            SweepPoint p;
            p.value = v;
            p.ok = p.stable = true;
            p.fnHz = std::nan("");
            p.peakTransmissibility = std::nan("");
            nan.points.push_back(p);
        }
        m_view->setSweep(nan);
        QCOMPARE(finitePoints(fn()), 0);
        QVERIFY2(finite(plot()->xAxis->range()), "x axis stays usable");
        QVERIFY2(finite(plot()->yAxis->range()), "y axis stays usable");
        QVERIFY(!plot()->grab().isNull());
    }

    void runAsksForTheStudyTheControlsShow() {
        QList<QVariantList> asked;
        connect(m_view, &SweepView::sweepRequested, this,
                [&](const QString& path, double from, double to, int steps, bool frf) {
                    asked.push_back({path, from, to, steps, frf});
                });
        QPushButton* run = nullptr;
        for (auto* b : m_view->findChildren<QPushButton*>())
            if (b->text() == QStringLiteral("Run"))
                run = b;
        QVERIFY(run);
        QTest::mouseClick(run, Qt::LeftButton);
        QCOMPARE(asked.size(), 1);
        // By default the range spans half to twice the current value.
        const double v = getParameter(m_design, kPath.toStdString());
        QCOMPARE(asked[0][0].toString(), kPath);
        QVERIFY(std::abs(asked[0][1].toDouble() - v / 2) < 1e-9 * v);
        QVERIFY(std::abs(asked[0][2].toDouble() - v * 2) < 1e-9 * v);
        QVERIFY(asked[0][3].toInt() >= 2);
    }

    void wheelZoomsAndDoubleClickFits() {
        m_view->setSweep(sweepParameter(m_design, kPath.toStdString(), 1000, 3000, 5));
        QTest::qWait(20);
        QCPAxis* x = plot()->xAxis;
        const QCPRange fitted = x->range();
        const QRect r = plot()->axisRect()->rect();
        const QPointF cursor(r.left() + 0.7 * r.width(), r.center().y());
        const double under = x->pixelToCoord(cursor.x());
        QWheelEvent wheel(cursor, plot()->mapToGlobal(cursor), QPoint(), QPoint(0, 120),
                          Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
        QApplication::sendEvent(plot(), &wheel);
        const double factor = plot()->axisRect()->rangeZoomFactor(Qt::Horizontal);
        QVERIFY(std::abs(x->range().size() - factor * fitted.size()) < 1e-9 * fitted.size());
        QVERIFY(std::abs(x->pixelToCoord(cursor.x()) - under) < 1e-9 * fitted.size());
        // A double-click fits again.
        QTest::mouseDClick(plot(), Qt::LeftButton, {}, cursor.toPoint());
        QCOMPARE(x->range().lower, fitted.lower);
        QCOMPARE(x->range().upper, fitted.upper);
    }
};

QTEST_MAIN(TestSweepView)
#include "test_sweep_view.moc"
