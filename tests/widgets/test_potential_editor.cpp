// The potential editor alone (no main window): the driver-seat curves from the core, one drag
// handle on the added curve, shown offscreen at a fixed size and driven by mouse, key and wheel
// events on its plot as a user would. The expected values come from the plot's own axes
// (pixelToCoord), not from the editor.
#include "PotentialEditor.h"
#include "model/Model.hpp"
#include "support/Designs.h"

#include <QApplication>
#include <QToolButton>
#include <QWheelEvent>
#include <QtTest>
#include <qcustomplot.h>

#include <algorithm>
#include <cmath>

using namespace isolab;

namespace {

constexpr const char* kSpan = "added[0].span";
constexpr const char* kStiffness = "added[0].stiffness";
constexpr double kStiffnessValue = 2000;
constexpr double kSpanValue = 0.0602;

/// The value a change list gives `path`, NaN when it has none.
double valueOf(const QList<ParamChange>& changes, const char* path) {
    for (const ParamChange& c : changes)
        if (c.path == path)
            return c.value;
    return NAN;
}

/// Within the three significant digits a dragged value is rounded to.
bool nearRounded(double got, double want) {
    return std::isfinite(got) && std::abs(got - want) <= 5e-3 * std::abs(want);
}

QPoint rounded(QPointF p) { return p.toPoint(); }

} // namespace

class TestPotentialEditor : public QObject {
    Q_OBJECT

    PotentialEditor* m_editor = nullptr;
    QList<QList<ParamChange>> m_previews, m_commits;
    int m_cancels = 0;

    QCustomPlot* plot() const { return m_editor->plot(); }

private slots:
    void init() {
        const Design d = test::driverSeat();
        const Model m = Model::build(d);
        const Curves c = computeCurves(m);
        const StaticResult st = analyzeStatics(m, c);
        QVERIFY(st.operatingPoint);
        m_editor = new PotentialEditor;
        m_editor->resize(800, 600);
        m_editor->setData(c, st, d.payload.coordinate);
        HandleSpec h;
        h.label = QStringLiteral("oblique springs");
        h.xLabel = QStringLiteral("Span");
        h.yLabel = QStringLiteral("Stiffness");
        h.q = 0.04;
        h.xPath = QString::fromLatin1(kSpan);
        h.yPath = QString::fromLatin1(kStiffness);
        h.xValue = kSpanValue;
        h.yValue = kStiffnessValue;
        h.yLog = true;
        m_editor->setHandles({h});
        m_previews.clear();
        m_commits.clear();
        m_cancels = 0;
        connect(m_editor, &PotentialEditor::previewRequested, this,
                [this](const QList<ParamChange>& changes) { m_previews << changes; });
        connect(m_editor, &PotentialEditor::commitRequested, this,
                [this](const QList<ParamChange>& changes) { m_commits << changes; });
        connect(m_editor, &PotentialEditor::dragCancelled, this, [this] { ++m_cancels; });
        m_editor->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_editor));
        QTest::qWait(30); // the queued replot lays out the axis rect
        QVERIFY(plot()->axisRect()->rect().contains(rounded(m_editor->handlePixel(0))));
    }

    void cleanup() {
        delete m_editor;
        m_editor = nullptr;
    }

    void verticalDragPreviewsTheValueUnderThePointer() {
        const QPointF handle = m_editor->handlePixel(0);
        const QPoint press = rounded(handle);
        const QCPAxis* y = plot()->yAxis;
        // The added curve at the handle, read back through the axis, must be well away from
        // U = 0 (else the editor moves by pixels, not by the curve).
        const double y0 = y->pixelToCoord(handle.y());
        QVERIFY2(std::abs(handle.y() - y->coordToPixel(0.0)) > 20, "handle away from U = 0");

        QTest::mousePress(plot(), Qt::LeftButton, {}, press);
        QVERIFY(m_editor->isDragging());
        const QPoint to = press + QPoint(0, y0 > 0 ? -90 : 90); // away from U = 0
        QTest::mouseMove(plot(), press + QPoint(0, (to.y() - press.y()) / 2));
        QTest::mouseMove(plot(), to);
        QVERIFY(!m_previews.isEmpty());

        // The added potential scales with the spring rate: the curve passes through the pointer.
        const double target = y0 + y->pixelToCoord(to.y()) - y->pixelToCoord(press.y());
        const double want = kStiffnessValue * target / y0;
        const double got = valueOf(m_previews.last(), kStiffness);
        QVERIFY2(nearRounded(got, want), qPrintable(QString("got %1, want %2").arg(got).arg(want)));
        QVERIFY2(got > 1.1 * kStiffnessValue, "away from zero is more stiffness");
        QVERIFY(std::isnan(valueOf(m_previews.last(), kSpan))); // no horizontal motion

        QTest::mouseRelease(plot(), Qt::LeftButton, {}, to);
        QVERIFY(!m_editor->isDragging());
        QCOMPARE(m_commits.size(), 1);
        QVERIFY(m_commits.first() == m_previews.last()); // one undo step: what was previewed
        QCOMPARE(m_cancels, 0);
    }

    void horizontalDragMovesTheSpanOnly() {
        const QPoint press = rounded(m_editor->handlePixel(0));
        QTest::mousePress(plot(), Qt::LeftButton, {}, press);
        QTest::mouseMove(plot(), press + QPoint(60, 0));
        QVERIFY(!m_previews.isEmpty());
        const double right = valueOf(m_previews.last(), kSpan);
        QVERIFY2(right > 1.05 * kSpanValue, qPrintable(QString::number(right)));
        QVERIFY(std::isnan(valueOf(m_previews.last(), kStiffness)));
        QTest::mouseMove(plot(), press + QPoint(-60, 0));
        const double left = valueOf(m_previews.last(), kSpan);
        QVERIFY2(left < 0.95 * kSpanValue, qPrintable(QString::number(left)));
        QTest::mouseRelease(plot(), Qt::LeftButton, {}, press + QPoint(-60, 0));
        QCOMPARE(m_commits.size(), 1);
        QVERIFY(nearRounded(valueOf(m_commits.first(), kSpan), left));
    }

    void escapeCancelsTheDrag() {
        const QPoint press = rounded(m_editor->handlePixel(0));
        QTest::mousePress(plot(), Qt::LeftButton, {}, press);
        QTest::mouseMove(plot(), press + QPoint(40, -40));
        QVERIFY(!m_previews.isEmpty());
        QTest::keyClick(plot(), Qt::Key_Escape);
        QVERIFY(!m_editor->isDragging());
        QCOMPARE(m_cancels, 1);
        // The release after Esc commits nothing, and later moves preview nothing.
        const auto previews = m_previews.size();
        QTest::mouseMove(plot(), press + QPoint(80, -80));
        QTest::mouseRelease(plot(), Qt::LeftButton, {}, press + QPoint(80, -80));
        QCOMPARE(m_commits.size(), 0);
        QCOMPARE(m_previews.size(), previews);
    }

    void pressAwayFromTheHandleDragsNothing() {
        const QPoint handle = rounded(m_editor->handlePixel(0));
        const QPoint away = handle + QPoint(handle.x() > 400 ? -150 : 150, 0);
        QTest::mousePress(plot(), Qt::LeftButton, {}, away);
        QVERIFY(!m_editor->isDragging());
        QTest::mouseRelease(plot(), Qt::LeftButton, {}, away);
        QVERIFY(m_previews.isEmpty() && m_commits.isEmpty());
    }

    void wheelZoomsAroundTheCursorAndFitRestores() {
        QCPAxis* x = plot()->xAxis;
        const QCPRange fitted = x->range(), fittedY = plot()->yAxis->range();
        QVERIFY(m_editor->isAutoFit());
        const QRect r = plot()->axisRect()->rect();
        const QPointF cursor(r.left() + 0.3 * r.width(), r.top() + 0.6 * r.height());
        const double under = x->pixelToCoord(cursor.x());
        QWheelEvent wheel(cursor, plot()->mapToGlobal(cursor), QPoint(), QPoint(0, 120),
                          Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
        QApplication::sendEvent(plot(), &wheel);

        // One notch scales the range by the axis rect's zoom factor about the cursor: the q
        // under the cursor stays under it.
        const double factor = plot()->axisRect()->rangeZoomFactor(Qt::Horizontal);
        QVERIFY(factor < 1);
        const QCPRange zoomed = x->range();
        QVERIFY2(std::abs(zoomed.size() - factor * fitted.size()) < 1e-9 * fitted.size(),
                 qPrintable(QString("%1 vs %2").arg(zoomed.size()).arg(factor * fitted.size())));
        QVERIFY(std::abs(x->pixelToCoord(cursor.x()) - under) < 1e-9 * fitted.size());
        QVERIFY(std::abs(zoomed.lower - (under + factor * (fitted.lower - under))) <
                1e-9 * fitted.size());
        QVERIFY(!m_editor->isAutoFit());

        auto* fit = m_editor->findChild<QToolButton*>();
        QVERIFY(fit && fit->text() == QStringLiteral("Fit"));
        QTest::mouseClick(fit, Qt::LeftButton);
        QVERIFY(m_editor->isAutoFit());
        QCOMPARE(x->range().lower, fitted.lower);
        QCOMPARE(x->range().upper, fitted.upper);
        QCOMPARE(plot()->yAxis->range().lower, fittedY.lower);
        QCOMPARE(plot()->yAxis->range().upper, fittedY.upper);
    }

    void doubleClickOnTheBackgroundFits() {
        QCPAxis* x = plot()->xAxis;
        const QCPRange fitted = x->range();
        const QRect r = plot()->axisRect()->rect();
        const QPoint cursor(r.left() + r.width() / 5, r.top() + r.height() / 5);
        QWheelEvent wheel(cursor, plot()->mapToGlobal(cursor), QPoint(), QPoint(0, -240),
                          Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
        QApplication::sendEvent(plot(), &wheel);
        QVERIFY(x->range().size() > fitted.size() * 1.1); // zoomed out
        QTest::mouseDClick(plot(), Qt::LeftButton, {}, cursor);
        QVERIFY(m_editor->isAutoFit());
        QCOMPARE(x->range().lower, fitted.lower);
        QCOMPARE(x->range().upper, fitted.upper);
    }
};

QTEST_MAIN(TestPotentialEditor)
#include "test_potential_editor.moc"
