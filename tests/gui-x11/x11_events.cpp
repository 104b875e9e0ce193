// Issue 13, items 1 and 2 with real X events: the window runs on a real X server (Xvfb with the
// openbox window manager, started by run_x11.sh) and the mouse and keyboard are driven from
// outside the program with xdotool, so the events take the path a person's events take (xcb,
// the window manager, focus, the item view's own event handlers). Offscreen QTest clicks did
// not reproduce the check box crash; this does on the old code.
#include "GuiDriver.h"
#include "MainWindow.h"
#include "Project.h"
#include "docks/DesignTreeDock.h"
#include "docks/ParameterDock.h"
#include "model/ParamPath.hpp"

#include <QDoubleSpinBox>
#include <QProcess>
#include <QStandardPaths>
#include <QUndoStack>
#include <QtTest>

using namespace isolab;

class TestX11Events : public QObject {
    Q_OBJECT

    /// Runs xdotool with `args`; the events reach the program through the X server.
    static void xdotool(const QStringList& args) {
        QProcess p;
        p.start(QStringLiteral("xdotool"), args);
        QVERIFY2(p.waitForFinished(10000), "xdotool did not finish");
        QVERIFY2(p.exitCode() == 0, p.readAllStandardError().constData());
    }
    static void clickAt(QPoint global) {
        xdotool({"mousemove", "--sync", QString::number(global.x()), QString::number(global.y())});
        QTest::qWait(100);
        xdotool({"click", "1"});
        QTest::qWait(400); // the events arrive through the X server
    }
    static void showDriverSeat(MainWindow& w) {
        QVERIFY(w.openFile("example:driver-seat", true));
        w.resize(1400, 900);
        w.show();
        // The first window of a fresh openbox can take seconds to be mapped on a loaded machine
        // (the package test runs beside this one): wait up to 30 s, not QTest's default 5 s.
        QVERIFY(QTest::qWaitForWindowExposed(&w, 30000));
        QTest::qWait(500); // mapped and placed by the window manager
    }

private slots:
    void initTestCase() {
        QStandardPaths::setTestModeEnabled(true);
        QVERIFY2(QApplication::platformName() == "xcb",
                 qPrintable("needs a real X server, got " + QApplication::platformName()));
    }

    void clickSeatSpringCheckBox() {
        MainWindow w;
        showDriverSeat(w);
        QTreeWidget* tree = w.designTree()->tree();
        QTreeWidgetItem* item = guidriver::findItem(tree, "seat spring");
        QVERIFY(item);
        const QRect box = guidriver::checkBoxRect(tree, item);
        clickAt(tree->viewport()->mapToGlobal(box.center()));
        QVERIFY(!w.project()->committedDesign().original[0].enabled);
        QCOMPARE(w.project()->undoStack()->count(), 1);
        // Space on the item (selected by a click on its text) toggles it back.
        item = guidriver::findItem(tree, "seat spring");
        clickAt(tree->viewport()->mapToGlobal(tree->visualItemRect(item).center()));
        QCOMPARE(tree->currentItem(), item);
        xdotool({"key", "space"});
        QTest::qWait(400);
        QVERIFY(w.project()->committedDesign().original[0].enabled);
        // And the click again, on the item as it is now.
        item = guidriver::findItem(tree, "seat spring");
        clickAt(tree->viewport()->mapToGlobal(guidriver::checkBoxRect(tree, item).center()));
        QVERIFY(!w.project()->committedDesign().original[0].enabled);
        QCOMPARE(w.project()->undoStack()->count(), 3);
    }

    void enterInStiffnessSpinBox() {
        MainWindow w;
        showDriverSeat(w);
        QTreeWidget* tree = w.designTree()->tree();
        QTreeWidgetItem* item = guidriver::findItem(tree, "oblique springs");
        QVERIFY(item);
        clickAt(tree->viewport()->mapToGlobal(tree->visualItemRect(item).center()));
        QDoubleSpinBox* spin = w.parameterDock()->spinBox("added[0].stiffness");
        QVERIFY(spin);
        clickAt(spin->mapToGlobal(spin->rect().center()));
        xdotool({"key", "ctrl+a"});
        xdotool({"type", "--delay", "30", "2.5"});
        xdotool({"key", "Return"});
        QTest::qWait(400);
        QCOMPARE(getParameter(w.project()->committedDesign(), "added[0].stiffness"), 2500.0);
        QCOMPARE(w.project()->undoStack()->count(), 1);
    }
};

QTEST_MAIN(TestX11Events)
#include "x11_events.moc"
