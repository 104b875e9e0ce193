// Input in the workbench as a person gives it (issue 13, items 1, 2, 6, 15, 17): clicks on the
// shown widgets, keys to whatever has the focus, text typed key by key. Offscreen.
#include "GuiDriver.h"
#include "MainWindow.h"
#include "Project.h"
#include "WindowFixture.h"
#include "docks/DesignTreeDock.h"
#include "docks/ParameterDock.h"
#include "model/ParamPath.hpp"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QTemporaryDir>
#include <QLabel>
#include <QScrollArea>
#include <QStandardPaths>
#include <QUndoStack>
#include <QtTest>

using namespace isolab;
using namespace guidriver;

class TestGuiInput : public QObject {
    Q_OBJECT

    static double param(const MainWindow& w, const char* path) {
        return getParameter(w.project()->committedDesign(), path);
    }
    [[nodiscard]] static bool showDriverSeat(MainWindow& w) {
        const bool shown = windowfixture::showExample(w, windowfixture::kWorkbench,
                                                      QStringLiteral("example:driver-seat"), true);
        QCoreApplication::processEvents();
        return shown;
    }
    /// Selects an element in the design tree by clicking its row.
    static void clickElement(MainWindow& w, const QString& name) {
        QTreeWidgetItem* item = findItem(w.designTree()->tree(), name);
        QVERIFY2(item, qPrintable(name));
        clickItem(w.designTree()->tree(), item);
        QCoreApplication::processEvents();
    }

private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    // Item 1: Enter in a parameter spin box commits (it crashed: the panel rebuilt itself from
    // the spin box's own editingFinished).
    void enterInSpinBoxCommits() {
        MainWindow w;
        QVERIFY(showDriverSeat(w));
        clickElement(w, "oblique springs");
        ParameterDock* pd = w.parameterDock();
        QDoubleSpinBox* spin = pd->spinBox("added[0].stiffness");
        QVERIFY(spin);
        typeInto(spin, "2.5", Qt::Key_Return);
        QCoreApplication::processEvents();
        QCOMPARE(param(w, "added[0].stiffness"), 2500.0); // 2.5 N/mm
        QCOMPARE(w.project()->undoStack()->count(), 1);
        QVERIFY2(pd->errorText().isEmpty(), qPrintable(pd->errorText()));
        // The panel kept its widgets: a second Enter edit in the same box works too.
        QCOMPARE(pd->spinBox("added[0].stiffness"), spin);
        typeInto(spin, "2.25", Qt::Key_Enter);
        QCoreApplication::processEvents();
        QCOMPARE(param(w, "added[0].stiffness"), 2250.0);
        // And in a row of another element (the seat spring's stiffness), then undo both.
        clickElement(w, "seat spring");
        QDoubleSpinBox* seat = pd->spinBox("original[0].stiffness");
        QVERIFY(seat);
        typeInto(seat, "9.5", Qt::Key_Return);
        QCoreApplication::processEvents();
        QCOMPARE(param(w, "original[0].stiffness"), 9500.0);
        QCOMPARE(w.project()->undoStack()->count(), 3);
        w.project()->undoStack()->undo();
        QCOMPARE(param(w, "original[0].stiffness"), 9128.0);
    }

    // Item 2: the enabled check box of an element toggles it (it crashed: the tree was rebuilt
    // while the view was still inside the item's setData). Under ASan the old code reports a
    // heap use after free here; the item identity check fails on it in any build.
    void checkBoxTogglesElementInPlace() {
        MainWindow w;
        QVERIFY(showDriverSeat(w));
        QTreeWidget* tree = w.designTree()->tree();
        QTreeWidgetItem* item = findItem(tree, "seat spring");
        QVERIFY(item);
        item->setData(0, Qt::UserRole + 50, QStringLiteral("the same item"));
        const QRect box = checkBoxRect(tree, item);
        QVERIFY(!box.isEmpty());
        QTest::mouseClick(tree->viewport(), Qt::LeftButton, {}, box.center());
        QCoreApplication::processEvents();
        QVERIFY(!w.project()->committedDesign().original[0].enabled);
        QCOMPARE(w.project()->undoStack()->count(), 1);
        item = findItem(tree, "seat spring");
        QVERIFY(item);
        QCOMPARE(item->checkState(0), Qt::Unchecked);
        QCOMPARE(item->data(0, Qt::UserRole + 50).toString(), QStringLiteral("the same item"));
        // Space on the current item toggles it back.
        tree->setFocus();
        tree->setCurrentItem(item);
        QTest::keyClick(tree, Qt::Key_Space);
        QCoreApplication::processEvents();
        QVERIFY(w.project()->committedDesign().original[0].enabled);
        QCOMPARE(w.project()->undoStack()->count(), 2);
        // Undo goes through the same in-place update.
        w.project()->undoStack()->undo();
        QCoreApplication::processEvents();
        QCOMPARE(findItem(tree, "seat spring")->checkState(0), Qt::Unchecked);
    }

    // Item 6: a negative value where only positive ones make sense is refused with the reason.
    void negativeValueRefusedWithReason() {
        MainWindow w;
        QVERIFY(showDriverSeat(w));
        clickElement(w, "oblique springs");
        ParameterDock* pd = w.parameterDock();
        typeInto(pd->spinBox("added[0].span"), "-5", Qt::Key_Tab);
        QCoreApplication::processEvents();
        QVERIFY2(pd->errorText().contains("Span") && pd->errorText().contains("-5"),
                 qPrintable(pd->errorText()));
        QCOMPARE(w.project()->undoStack()->count(), 0);
        QCOMPARE(param(w, "added[0].span"), 0.0602);
        QVERIFY(std::abs(pd->spinBox("added[0].span")->value() - 60.2) < 1e-9); // the value in force
        // A good value afterwards clears the message.
        typeInto(pd->spinBox("added[0].span"), "61", Qt::Key_Return);
        QCoreApplication::processEvents();
        QVERIFY2(pd->errorText().isEmpty(), qPrintable(pd->errorText()));
        QCOMPARE(param(w, "added[0].span"), 0.061);
    }

    // Item 6: 1e99 is refused with the reason, not clamped to 1e15 and saved as 1e18.
    void hugeValueRefusedNotClamped() {
        MainWindow w;
        QVERIFY(showDriverSeat(w));
        clickElement(w, "oblique springs");
        ParameterDock* pd = w.parameterDock();
        typeInto(pd->spinBox("added[0].stiffness"), "1e99", Qt::Key_Return);
        QCoreApplication::processEvents();
        QVERIFY2(pd->errorText().contains("out of range") && pd->errorText().contains("1e+99"),
                 qPrintable(pd->errorText()));
        QCOMPARE(param(w, "added[0].stiffness"), 2000.0);
        QCOMPARE(w.project()->undoStack()->count(), 0);
        // Text that is no number ("1e", empty) says so instead of reverting silently.
        typeInto(pd->spinBox("added[0].stiffness"), "1e", Qt::Key_Return);
        QVERIFY2(pd->errorText().contains("not a number"), qPrintable(pd->errorText()));
        QCOMPARE(w.project()->undoStack()->count(), 0);
    }

    // Item 6: a broken expression is refused with the reason and is not an undo step; the typed
    // text stays in the field so nothing is lost.
    void brokenExpressionRefused() {
        MainWindow w;
        QVERIFY(showDriverSeat(w));
        w.designTree()->addElement(true, "expression");
        QCoreApplication::processEvents();
        const int steps = w.project()->undoStack()->count();
        clickElement(w, "Expression");
        ParameterDock* pd = w.parameterDock();
        QLineEdit* expr = pd->textField(tr("Energy U(q)"));
        QVERIFY(expr);
        typeInto(expr, "q^^2 + sin(", Qt::Key_Return);
        QCoreApplication::processEvents();
        QVERIFY2(pd->errorText().startsWith("Refused"), qPrintable(pd->errorText()));
        QCOMPARE(w.project()->undoStack()->count(), steps);
        QCOMPARE(w.project()->committedDesign().added.back().expression, std::string("0.5*k*q^2"));
        QCOMPARE(pd->textField(tr("Energy U(q)")), expr);
        QCOMPARE(expr->text(), QStringLiteral("q^^2 + sin("));
        // Repaired: committed as one step.
        typeInto(expr, "0.5*k*q^2 + q^4", Qt::Key_Return);
        QCoreApplication::processEvents();
        QCOMPARE(w.project()->committedDesign().added.back().expression,
                 std::string("0.5*k*q^2 + q^4"));
        QCOMPARE(w.project()->undoStack()->count(), steps + 1);
    }

    // Found by the monkey (seed 7, ISOLAB_MONKEY_SECONDS=150): "balance" ticked on the preload
    // of a spring inside a series chain was committed; the design no longer built, and the saved
    // file could not be opened again. Now refused with the reason.
    void balanceInsideSeriesChainRefused() {
        MainWindow w;
        w.resize(1400, 900);
        w.show();
        w.activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(&w));
        QVERIFY(w.openFile("example:series-negative-stiffness", true));
        clickElement(w, "K1 in series");
        QCheckBox* balance = nullptr;
        for (QCheckBox* c : w.parameterDock()->findChildren<QCheckBox*>())
            if (c->text() == "balance" && c->isVisible() && !balance)
                balance = c; // the first: the series' first element's preload
        QVERIFY(balance);
        click(balance);
        QCoreApplication::processEvents();
        QVERIFY2(w.parameterDock()->errorText().startsWith("Refused"),
                 qPrintable(w.parameterDock()->errorText()));
        QCOMPARE(w.project()->undoStack()->count(), 0);
        QVERIFY(!isBalanced(w.project()->committedDesign(), "added[0].elements[0].preload"));
        QVERIFY(!balance->isChecked());
        // What is saved opens again.
        QTemporaryDir dir;
        const QString path = dir.filePath("series.isolab");
        QVERIFY(w.saveTo(path, true));
        QVERIFY(w.openFile(path, true));
    }

    // Item 15: a long element name is not clipped in the Name field.
    void longNameFitsTheNameField() {
        MainWindow w;
        QVERIFY(showDriverSeat(w));
        clickElement(w, "oblique springs");
        ParameterDock* pd = w.parameterDock();
        const QString name = QStringLiteral("oblique springs, front pair under the seat");
        typeInto(pd->textField(tr("Name")), name, Qt::Key_Return);
        QCoreApplication::processEvents();
        QCOMPARE(w.project()->committedDesign().added[0].name, name.toStdString());
        QLineEdit* field = pd->textField(tr("Name"));
        QVERIFY(field);
        QCOMPARE(field->text(), name);
        const int needed = field->fontMetrics().horizontalAdvance(name) + 12;
        QTRY_VERIFY2(field->contentsRect().width() >= needed,
                     qPrintable(QString("%1 < %2").arg(field->contentsRect().width()).arg(needed)));
        // A picture of the panel for looking at it, when asked for.
        if (!qEnvironmentVariableIsEmpty("ISOLAB_SHOT_DIR"))
            w.grab().save(qEnvironmentVariable("ISOLAB_SHOT_DIR") + "/parameter-panel.png");
    }

    // Item 17: Tab from the design tree reaches the parameter panel.
    void tabReachesTheParameterPanel() {
        MainWindow w;
        QVERIFY(showDriverSeat(w));
        clickElement(w, "oblique springs");
        QTreeWidget* tree = w.designTree()->tree();
        QCOMPARE(QApplication::focusWidget(), static_cast<QWidget*>(tree));
        bool reached = false;
        for (int i = 0; i < 6 && !reached; ++i) {
            key(Qt::Key_Tab);
            reached = w.parameterDock()->isAncestorOf(QApplication::focusWidget());
        }
        QVERIFY2(reached, QApplication::focusWidget()
                              ? QApplication::focusWidget()->metaObject()->className()
                              : "no focus");
        // Backtab from the panel's first field goes back to the tree.
        key(Qt::Key_Backtab, Qt::ShiftModifier);
        QCOMPARE(QApplication::focusWidget(), static_cast<QWidget*>(tree));
    }
};

QTEST_MAIN(TestGuiInput)
#include "test_gui_input.moc"
