// The Studies dock's Optimise page driven as a person does: open the tab, pick the oblique
// springs' stiffness, type a bound, add the constraint fn >= 0.8 Hz, Run (on a worker thread,
// with progress), Apply (one undo step: the value `solve` gives), Ctrl+Z restores it. Cancel
// stops a long run. The run reaches the report's optimisation section.
#include "GuiDriver.h"
#include "MainWindow.h"
#include "Project.h"
#include "WindowFixture.h"
#include "analysis/Studies.hpp"
#include "docks/OptimisePanel.h"
#include "docks/StudiesDock.h"
#include "model/ParamPath.hpp"
#include "report/ReportOptimise.h"

#include <QComboBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTabBar>
#include <QTabWidget>
#include <QTableWidget>
#include <QUndoStack>
#include <QtTest>

using namespace isolab;

namespace {

/// Clicks the bottom tab titled `title`; false when there is none.
bool clickTab(MainWindow& w, const QString& title) {
    for (auto* bar : w.findChildren<QTabBar*>())
        for (int i = 0; i < bar->count(); ++i)
            if (bar->tabText(i) == title && bar->isVisible()) {
                QTest::mouseClick(bar, Qt::LeftButton, {}, bar->tabRect(i).center());
                return true;
            }
    return false;
}

/// Sets up the one-parameter problem with events: stiffness from the combo, low bound typed,
/// the fn >= 0.8 constraint chosen with the keyboard and its limit typed.
void setUpFnProblem(OptimisePanel* op) {
    QTest::keyClicks(op->parameterCombo(), "added[0].sti");
    QCOMPARE(op->parameterCombo()->currentData().toString(), QString("added[0].stiffness"));
    guidriver::click(op->addParameterButton());
    QCOMPARE(op->parameterTable()->rowCount(), 1);
    auto* lo = qobject_cast<QDoubleSpinBox*>(op->parameterTable()->cellWidget(0, 1));
    auto* hi = qobject_cast<QDoubleSpinBox*>(op->parameterTable()->cellWidget(0, 2));
    QVERIFY(lo && hi);
    guidriver::typeInto(lo, "1200");
    QCOMPARE(lo->value(), 1200.0);
    QCOMPARE(hi->value(), 3000.0); // the default: 1.5 × the value
    QTest::keyClick(op->constraintKindCombo(), Qt::Key_Down);
    QCOMPARE(op->constraintKindCombo()->currentData().toString(), QString("fn>="));
    guidriver::typeInto(op->constraintLimitEdit(), "0.8"); // Enter adds it
    QCOMPARE(op->constraintTable()->rowCount(), 1);
    QCOMPARE(op->constraintTable()->item(0, 0)->text(), QString("fn>=0.8"));
}

} // namespace

class TestOptimisePanel : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { windowfixture::isolateSettings("test_optimise_panel"); }

    void runApplyUndo() {
        MainWindow w;
        QVERIFY(windowfixture::showExample(w, windowfixture::kWorkbench,
                                           QStringLiteral("example:driver-seat"), true));
        QVERIFY(clickTab(w, "Design studies"));
        StudiesDock* sd = w.studiesDock();
        QVERIFY(sd);
        QTRY_VERIFY(sd->dock()->isVisible());
        // Two pages: Optimise (shown first) and Tolerance.
        QCOMPARE(sd->tabs()->count(), 2);
        QCOMPARE(sd->tabs()->tabText(0), QString("Optimise"));
        QCOMPARE(sd->tabs()->tabText(1), QString("Tolerance"));
        OptimisePanel* op = sd->optimise();
        QTRY_VERIFY(op->isVisible());
        QVERIFY(!op->runButton()->isEnabled()); // nothing to vary yet
        setUpFnProblem(op);
        QVERIFY(op->runButton()->isEnabled());

        guidriver::click(op->runButton());
        QTRY_VERIFY_WITH_TIMEOUT(!op->isRunning() && op->lastRun().has_value(), 60000);
        const OptimizeResult& r = op->lastRun()->result;
        QVERIFY2(r.status == Status::Ok, r.reason.c_str());
        QVERIFY2(op->statusLabel()->text().startsWith("ok"), qPrintable(op->statusLabel()->text()));
        // The result beside the design as it was: the parameter, the objective, the constraint.
        QCOMPARE(op->resultTable()->rowCount(), 3);
        QCOMPARE(op->resultTable()->item(0, 1)->text(), QString("2000"));

        const double before = getParameter(w.project()->design(), "added[0].stiffness");
        const SolveResult s = solveForFn(w.project()->design(), "added[0].stiffness", 0.8);
        QVERIFY(s.ok);
        const int steps = w.project()->undoStack()->count();
        guidriver::click(op->applyButton());
        const double applied = getParameter(w.project()->design(), "added[0].stiffness");
        QVERIFY2(std::abs(applied - s.value) < 1e-6 * s.value,
                 qPrintable(QString("%1 vs %2").arg(applied).arg(s.value)));
        QCOMPARE(w.project()->undoStack()->count(), steps + 1); // one undo step
        QVERIFY(w.project()->isDirty());

        w.activateWindow();
        QTest::keyClick(&w, Qt::Key_Z, Qt::ControlModifier);
        QCOMPARE(getParameter(w.project()->design(), "added[0].stiffness"), before);

        // The report's section shows the set-up and the optimum.
        ReportData data;
        data.design = w.project()->design();
        data.options.optimisation = op->lastRun();
        const report::HtmlTable t = report::optimisationTable(data, 4);
        QVERIFY(t.before.contains("Optimisation") && t.before.contains("fn"));
        QVERIFY(t.rows.join("").contains(QString::number(r.values[0], 'g', 8)));
        QVERIFY(t.rows.join("").contains("fn&gt;=0.8") || t.rows.join("").contains("fn>=0.8"));
        if (const QString shot = qEnvironmentVariable("ISOLAB_OPTIMISE_SHOT"); !shot.isEmpty())
            w.grab().save(shot); // a look at the panel, for a person (not a check)
    }

    void cancelStopsALongRun() {
        MainWindow w;
        QVERIFY(windowfixture::showExample(w, windowfixture::kWorkbench,
                                           QStringLiteral("example:driver-seat"), true));
        QVERIFY(clickTab(w, "Design studies"));
        OptimisePanel* op = w.studiesDock()->optimise();
        QTRY_VERIFY(op->isVisible());
        setUpFnProblem(op);
        // peak T (harmonic balance at every evaluation) with a large budget: long enough.
        QTest::keyClick(op->objectiveCombo(), Qt::Key_Down);
        QCOMPARE(op->objectiveCombo()->currentData().toString(), QString("peak_t"));
        auto* budget = op->findChild<QSpinBox*>();
        QVERIFY(budget);
        guidriver::typeInto(budget, "100000");
        QCOMPARE(budget->value(), 100000);
        guidriver::click(op->runButton());
        QVERIFY(op->isRunning());
        QVERIFY(op->cancelButton()->isEnabled());
        QTest::qWait(30); // a few evaluations (each ~5 ms); the whole search takes ~0.5 s
        guidriver::click(op->cancelButton());
        QTRY_VERIFY_WITH_TIMEOUT(!op->isRunning(), 20000);
        QCOMPARE(op->lastRun()->result.status, Status::Cancelled);
        QVERIFY(op->lastRun()->result.evaluations < 100000);
        QVERIFY(op->statusLabel()->text().startsWith("cancelled"));
    }
};

QTEST_MAIN(TestOptimisePanel)
#include "test_optimise_panel.moc"
