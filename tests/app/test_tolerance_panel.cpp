// The Studies tab's Tolerance panel driven as a person does (clicks and keys on the shown
// widget): a row added, its parameter picked and distribution typed, samples set, Run; the
// stable fraction of a design on the edge of stability checked sample by sample against
// K(0) = k − mp g/l, the histogram holding the stable samples, the worst sample opened as a
// design; Cancel stops a long study.
#include "GuiDriver.h"
#include "analysis/Statics.hpp"
#include "docks/TolerancePanel.h"
#include "model/Catalogue.hpp"
#include "model/Model.hpp"
#include "model/ParamPath.hpp"

#include <QComboBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTableWidget>
#include <QtTest>

#include <qcustomplot.h>

using namespace isolab;
using namespace guidriver;

namespace {

constexpr double mp = 10, len = 1, g0 = 9.81;

/// 10 kg, horizontal, spring k = 100 N/m with an inverted pendulum (10 kg, 1 m): stable exactly
/// when k > kc = mp g/l = 98.1 N/m.
Design edgeDesign() {
    Design d;
    d.title = "edge";
    d.payload.mass = 10;
    d.payload.orientation = Orientation::Horizontal;
    d.gravity = g0;
    ElementData s = defaultElement("linear_spring");
    s.numbers = {{"stiffness", 100}, {"preload", 0}};
    s.balance.clear();
    d.original.push_back(s);
    ElementData p = defaultElement("inverted_pendulum");
    p.numbers["mass"] = mp;
    p.numbers["length"] = len;
    d.added.push_back(p);
    d.range = {-0.5, 0.5};
    return d;
}

/// Clicks a table cell, opens its editor with F2, selects its text and types `text` + Enter.
void editCell(QTableWidget* t, int row, int col, const QString& text) {
    const QRect r = t->visualRect(t->model()->index(row, col));
    QTest::mouseClick(t->viewport(), Qt::LeftButton, {}, r.center());
    key(Qt::Key_F2);
    QWidget* editor = QApplication::focusWidget();
    QVERIFY2(qobject_cast<QLineEdit*>(editor), "a line editor opened in the cell");
    key(Qt::Key_A, Qt::ControlModifier);
    type(text);
    key(Qt::Key_Return);
    QTRY_COMPARE(t->item(row, col)->text(), text); // the delegate commits on the next event loop
}

/// The panel on edgeDesign(), shown at a size where every control is visible.
bool showOnEdgeDesign(TolerancePanel& panel) {
    panel.setDesign(edgeDesign());
    panel.resize(520, 820);
    panel.show();
    return QTest::qWaitForWindowActive(&panel);
}

} // namespace

class TestTolerancePanel : public QObject {
    Q_OBJECT
private slots:
    void runFromTheWidgets() {
        TolerancePanel panel;
        QVERIFY(showOnEdgeDesign(panel));
        QVERIFY(!panel.runButton()->isEnabled()); // nothing varied yet

        click(panel.addButton());
        QCOMPARE(panel.table()->rowCount(), 1);
        auto* box = qobject_cast<QComboBox*>(panel.table()->cellWidget(0, 0));
        QVERIFY(box);
        click(box); // opens the list; typing finds the entry, Return picks it
        QTRY_VERIFY(QApplication::activePopupWidget());
        type("original[0].st");
        key(Qt::Key_Return);
        QTRY_VERIFY(!QApplication::activePopupWidget());
        QCOMPARE(box->currentText(), QString("original[0].stiffness"));
        editCell(panel.table(), 0, 1, "normal:2%");
        typeInto(panel.samplesBox(), "300");
        typeInto(panel.seedBox(), "9");
        click(panel.peakBox()); // fn only: fast
        QVERIFY(!panel.peakBox()->isChecked());

        QSignalSpy done(&panel, &TolerancePanel::studyFinished);
        click(panel.runButton());
        QVERIFY(done.wait(60000));
        QVERIFY(panel.lastStudy());
        const ToleranceStudy& s = *panel.lastStudy();
        QCOMPARE(s.status, Status::Ok);
        QCOMPARE(s.options.samples, std::int64_t(300));
        QCOMPARE(s.options.seed, std::uint64_t(9));
        QCOMPARE(s.samples.size(), std::size_t(300));
        const double kc = mp * g0 / len;
        int stable = 0;
        for (const auto& x : s.samples) {
            QCOMPARE(x.stable, x.values[0] > kc);
            stable += x.stable;
        }
        QVERIFY(stable > 200 && stable < 300); // Φ(0.95) ≈ 0.83
        QCOMPARE(s.summary.stableCount, std::int64_t(stable));
        QVERIFY2(panel.statusLabel()->text().contains(QString("%1 of 300").arg(stable)),
                 qPrintable(panel.statusLabel()->text()));
        // The fn histogram counts every stable sample.
        QCPBars* bars = qobject_cast<QCPBars*>(panel.fnPlot()->plottable(0));
        QVERIFY(bars);
        double total = 0;
        for (auto it = bars->data()->constBegin(); it != bars->data()->constEnd(); ++it)
            total += it->value;
        QCOMPARE(total, double(stable));

        if (qEnvironmentVariableIsSet("ISOLAB_SHOT_DIR")) // to look at it
            panel.grab().save(qEnvironmentVariable("ISOLAB_SHOT_DIR") + "/tolerance-panel.png");

        // The worst sample is unstable; opened, its design has no stable operating point.
        QSignalSpy open(&panel, &TolerancePanel::openDesignRequested);
        QVERIFY(panel.openWorstButton()->isEnabled());
        click(panel.openWorstButton());
        QCOMPARE(open.size(), 1);
        const Design worst = open.at(0).at(0).value<Design>();
        const std::int64_t w = s.summary.worst.front();
        QCOMPARE(getParameter(worst, "original[0].stiffness"), s.samples[std::size_t(w)].values[0]);
        QVERIFY(getParameter(worst, "original[0].stiffness") < kc);
        QVERIFY(!analyzeStatics(Model::build(worst)).operatingPoint);
        QVERIFY(open.at(0).at(1).toString().contains(QString::number(w)));
    }

    void badDistribution_saysWhy() {
        TolerancePanel panel;
        QVERIFY(showOnEdgeDesign(panel));
        click(panel.addButton());
        editCell(panel.table(), 0, 1, "gauss:2%");
        QSignalSpy done(&panel, &TolerancePanel::studyFinished);
        click(panel.runButton());
        QCOMPARE(done.size(), 0);
        QVERIFY2(panel.statusLabel()->text().contains("gauss:2%"),
                 qPrintable(panel.statusLabel()->text()));
        QVERIFY(!panel.isRunning());
    }

    void cancel_stopsALongStudy() {
        TolerancePanel panel;
        QVERIFY(showOnEdgeDesign(panel));
        click(panel.addButton());
        typeInto(panel.samplesBox(), "1000000");
        QSignalSpy done(&panel, &TolerancePanel::studyFinished);
        click(panel.runButton());
        QVERIFY(panel.isRunning());
        QVERIFY(panel.cancelButton()->isEnabled());
        QVERIFY(!panel.runButton()->isEnabled());
        QTest::qWait(200);
        click(panel.cancelButton());
        QVERIFY(done.wait(30000));
        QCOMPARE(panel.lastStudy()->status, Status::Cancelled);
        QVERIFY(panel.lastStudy()->samples.size() < 1000000);
        QVERIFY(panel.runButton()->isEnabled());
    }
};

QTEST_MAIN(TestTolerancePanel)
#include "test_tolerance_panel.moc"
