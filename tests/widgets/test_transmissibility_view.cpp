// The transmissibility view alone (no main window): a harmonic-balance branch that folds is drawn
// as stable (solid) and unstable (dashed) pieces that meet, its folds marked, its stroke under
// it; the readout lists every stable response at a frequency; dB and the force label follow the
// user's clicks. The branch is made up in the test, so every expected value is known exactly.
#include "ExcitationBar.h"
#include "StrokePlot.h"
#include "TransmissibilityView.h"

#include <QCheckBox>
#include <QComboBox>
#include <QSignalSpy>
#include <QtTest>
#include <qcustomplot.h>

#include <cmath>

using namespace isolab;
using Series = TransmissibilityView::Series;

namespace {
/// A hardening resonance that folds: up to 3 Hz on the resonant branch (stable), back to 2 Hz on
/// the middle branch (unstable), then on up the low branch (stable).
FrfResult foldingBranch() {
    FrfResult r;
    r.method = FrfMethod::HarmonicBalance;
    r.up.frequencyHz = {1.0, 2.0, 3.0, 2.5, 2.0, 2.5, 4.0};
    r.up.transmissibility = {1.5, 4.0, 8.0, 3.0, 1.0, 0.6, 0.2};
    r.up.responseAmplitude = {1e-3, 3e-3, 6e-3, 2.5e-3, 1.2e-3, 1.0e-3, 0.9e-3};
    r.up.stable = {true, true, true, false, false, true, true};
    r.up.converged.assign(7, true);
    r.folds = {FrfFold{3.0, 8.0, 6e-3, true, 2}, FrfFold{2.0, 1.0, 1.2e-3, false, 4}};
    r.summary.jumpDownHz = 3.0;
    r.summary.jumpUpHz = 2.0;
    return r;
}

/// The points of a polyline without its NaN separators, and the number of pieces.
std::pair<QVector<QPointF>, int> pieces(const QVector<QPointF>& p) {
    QVector<QPointF> out;
    int n = 0;
    bool inPiece = false;
    for (const QPointF& q : p) {
        if (std::isnan(q.x())) {
            inPiece = false;
            continue;
        }
        if (!inPiece)
            ++n;
        inPiece = true;
        out << q;
    }
    return {out, n};
}
} // namespace

class TestTransmissibilityView : public QObject {
    Q_OBJECT
private slots:
    void foldingBranchIsSplitByStability() {
        TransmissibilityView v;
        v.resize(900, 600);
        v.show();
        QVERIFY(QTest::qWaitForWindowExposed(&v));
        v.setHarmonicBalance(foldingBranch());
        // Stable: points 0-2 and 4→5 (the segment into a stable point is stable), 5-6.
        const auto [stable, nStable] = pieces(v.series(Series::HbStable));
        QCOMPARE(nStable, 2);
        QCOMPARE(stable, (QVector<QPointF>{{1, 1.5}, {2, 4}, {3, 8}, {2, 1}, {2.5, 0.6}, {4, 0.2}}));
        // Unstable: from the fold point 2 down to point 4, one piece.
        const auto [unstable, nUnstable] = pieces(v.series(Series::HbUnstable));
        QCOMPARE(nUnstable, 1);
        QCOMPARE(unstable, (QVector<QPointF>{{3, 8}, {2.5, 3}, {2, 1}}));
        // Folds marked in frequency order with their jump direction.
        const auto m = v.markers();
        QCOMPARE(m.size(), std::size_t(2));
        QCOMPARE(m[0].first, 2.0);
        QVERIFY2(m[0].second.startsWith(QString::fromUtf8("jump up ↑ 2 Hz")), qPrintable(m[0].second));
        QCOMPARE(m[1].first, 3.0);
        QVERIFY2(m[1].second.startsWith(QString::fromUtf8("jump down ↓ 3 Hz")), qPrintable(m[1].second));
        // Between the folds two stable responses: the readout gives both (log-log interpolated),
        // not the unstable one.
        const double tLow = std::exp(std::log(1.0) + std::log(2.25 / 2) / std::log(2.5 / 2) * std::log(0.6 / 1));
        const QString r = v.readoutAt(2.25);
        const double tRes225 = std::exp(std::log(4.0) + std::log(2.25 / 2) / std::log(3.0 / 2) * std::log(8.0 / 4));
        QVERIFY2(r.contains(QString("HB %1 / %2").arg(tRes225, 0, 'g', 3).arg(tLow, 0, 'g', 3)), qPrintable(r));
        // The stroke plot: the same split, in mm.
        const auto [sStable, nS] = pieces(v.strokePlot()->curve(StrokePlot::Curve::HbStable));
        QCOMPARE(nS, 2);
        QCOMPARE(sStable.size(), 6);
        QCOMPARE(sStable[2], QPointF(3, 6.0));
        const auto [sUnstable, nU] = pieces(v.strokePlot()->curve(StrokePlot::Curve::HbUnstable));
        QCOMPARE(nU, 1);
        QCOMPARE(sUnstable[1], QPointF(2.5, 2.5));
    }

    void everyPointInViewAndDbFollowsTheCheckBox() {
        TransmissibilityView v;
        v.resize(900, 600);
        v.show();
        QVERIFY(QTest::qWaitForWindowExposed(&v));
        v.setHarmonicBalance(foldingBranch());
        v.plot()->replot();
        const QCPRange x = v.plot()->xAxis->range(), y = v.plot()->yAxis->range();
        QVERIFY(x.lower <= 1.0 && x.upper >= 4.0);
        QVERIFY(y.lower <= 0.2 && y.upper >= 8.0);
        QCheckBox* db = nullptr;
        for (auto* c : v.findChildren<QCheckBox*>())
            if (c->text() == "dB")
                db = c;
        QVERIFY(db);
        QTest::mouseClick(db, Qt::LeftButton);
        QVERIFY(v.isDb());
        // Plotted in dB, reported in T: the stable curve's top is 20 log10 8.
        const QCPCurve* stable = nullptr;
        for (int i = 0; i < v.plot()->plottableCount(); ++i)
            if (auto* c = qobject_cast<QCPCurve*>(v.plot()->plottable(i)); c && c->name().contains("harmonic"))
                stable = c;
        QVERIFY(stable);
        double top = -1e9;
        for (auto it = stable->data()->constBegin(); it != stable->data()->constEnd(); ++it)
            if (!std::isnan(it->value))
                top = std::max(top, it->value);
        QCOMPARE(top, 20 * std::log10(8.0));
        QCOMPARE(pieces(v.series(Series::HbStable)).first[2].y(), 8.0);
        QVERIFY(v.plot()->yAxis->label().contains("dB"));
    }

    void forceKindChangesTheLabelAndEmits() {
        TransmissibilityView v;
        v.resize(900, 600);
        v.show();
        QVERIFY(QTest::qWaitForWindowExposed(&v));
        Excitation e;
        v.setExcitation(e, Coordinate::Translation);
        QVERIFY(v.plot()->yAxis->label().startsWith("Transmissibility"));
        QSignalSpy kind(&v, &TransmissibilityView::kindEdited);
        auto* box = v.findChild<QComboBox*>("excitationKind");
        QVERIFY(box);
        box->setFocus(Qt::TabFocusReason);
        QTest::keyClick(box, Qt::Key_Down);
        QCOMPARE(kind.count(), 1);
        QCOMPARE(kind.at(0).at(0).value<ExcitationKind>(), ExcitationKind::Force);
        // The owner commits the edit and sets the excitation back: the label follows.
        e.kind = ExcitationKind::Force;
        e.force = 25;
        v.setExcitation(e, Coordinate::Translation);
        QVERIFY2(v.plot()->yAxis->label().startsWith("Force transmissibility"),
                 qPrintable(v.plot()->yAxis->label()));
        QCOMPARE(kind.count(), 1); // setExcitation emits nothing
        QVERIFY(v.findChild<QWidget*>("force")->isVisible());
    }
};

QTEST_MAIN(TestTransmissibilityView)
#include "test_transmissibility_view.moc"
