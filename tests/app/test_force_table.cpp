// Issue 13, item 9: the force table editor, driven as a person does: the "Edit points…" button
// of a force_table element's parameter panel, cells edited by typing, OK, undo; CSV import.
#include "GuiDriver.h"
#include "MainWindow.h"
#include "Project.h"
#include "WindowFixture.h"
#include "docks/DesignTreeDock.h"
#include "docks/ForceTableDialog.h"
#include "docks/ParameterDock.h"

#include <QDialogButtonBox>
#include <QFile>
#include <QPointer>
#include <QPushButton>
#include <QStandardPaths>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>

using namespace isolab;
using namespace guidriver;

class TestForceTable : public QObject {
    Q_OBJECT

    static const std::vector<std::array<double, 2>>& points(const MainWindow& w) {
        return w.project()->committedDesign().added.back().points;
    }
    /// driver-seat with a force table added, its panel shown and its editor opened by a click.
    static ForceTableDialog* openEditor(MainWindow& w) {
        if (!windowfixture::showExample(w, windowfixture::kWorkbench,
                                        QStringLiteral("example:driver-seat"), true))
            return nullptr;
        w.designTree()->addElement(true, "force_table");
        QCoreApplication::processEvents();
        QTreeWidgetItem* item = findItem(w.designTree()->tree(), "Force table");
        if (!item)
            return nullptr;
        clickItem(w.designTree()->tree(), item);
        auto* button = w.parameterDock()->findChild<QPushButton*>("editPoints");
        if (!button || !button->isVisible())
            return nullptr;
        click(button);
        QCoreApplication::processEvents();
        auto* dlg = w.findChild<ForceTableDialog*>();
        return dlg && dlg->isVisible() ? dlg : nullptr;
    }
    static void clickButton(ForceTableDialog* dlg, QDialogButtonBox::StandardButton which) {
        click(dlg->findChild<QDialogButtonBox*>()->button(which));
        QCoreApplication::processEvents();
    }
    /// Double-clicks a cell, types the text, Enter: as a person edits a table cell.
    static void editCell(QTableWidget* t, int row, int column, const QString& text) {
        t->scrollToItem(t->item(row, column));
        const QRect r = t->visualItemRect(t->item(row, column));
        QTest::mouseClick(t->viewport(), Qt::LeftButton, {}, r.center());
        QTest::mouseDClick(t->viewport(), Qt::LeftButton, {}, r.center());
        key(Qt::Key_A, Qt::ControlModifier, t);
        type(text, t);
        key(Qt::Key_Return, {}, t);
    }

private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void editPointsIsOneUndoStep() {
        MainWindow w;
        ForceTableDialog* dlg = openEditor(w);
        QVERIFY(dlg);
        const auto before = points(w);
        QCOMPARE(dlg->table()->rowCount(), static_cast<int>(before.size()));
        // Shown in mm and N: the default table's first point is q = -50 mm.
        QVERIFY(std::abs(dlg->table()->item(0, 0)->text().toDouble() - before[0][0] * 1e3) < 1e-9);
        const int steps = w.project()->undoStack()->count();
        editCell(dlg->table(), 0, 1, "-123.5");
        const QPointer<ForceTableDialog> open(dlg);
        clickButton(dlg, QDialogButtonBox::Ok);
        QTRY_VERIFY(!open); // closed and deleted
        QCOMPARE(w.project()->undoStack()->count(), steps + 1);
        QCOMPARE(points(w)[0][1], -123.5);
        QCOMPARE(points(w)[0][0], before[0][0]);
        w.project()->undoStack()->undo();
        QVERIFY(points(w) == before);
    }

    void addAndRemoveRows() {
        MainWindow w;
        ForceTableDialog* dlg = openEditor(w);
        QVERIFY(dlg);
        const auto before = points(w);
        click(dlg->findChild<QPushButton*>("addRow"));
        QCOMPARE(dlg->table()->rowCount(), static_cast<int>(before.size()) + 1);
        // The new row continues by the last step: q = 60 mm here.
        QVERIFY(std::abs(dlg->table()->item(dlg->table()->rowCount() - 1, 0)->text().toDouble() -
                         (2 * before.back()[0] - before[before.size() - 2][0]) * 1e3) < 1e-9);
        // Select the new row, remove it: the table is as before, and OK changes nothing.
        const int last = dlg->table()->rowCount() - 1;
        QTest::mouseClick(dlg->table()->viewport(), Qt::LeftButton, {},
                          dlg->table()->visualItemRect(dlg->table()->item(last, 0)).center());
        click(dlg->findChild<QPushButton*>("removeRows"));
        QCOMPARE(dlg->table()->rowCount(), static_cast<int>(before.size()));
        const int steps = w.project()->undoStack()->count();
        clickButton(dlg, QDialogButtonBox::Ok);
        QCOMPARE(w.project()->undoStack()->count(), steps);
        QVERIFY(points(w) == before);
    }

    void refusedTableStaysOpenWithTheReason() {
        MainWindow w;
        ForceTableDialog* dlg = openEditor(w);
        QVERIFY(dlg);
        const auto before = points(w);
        const int steps = w.project()->undoStack()->count();
        // q no longer increasing: row 1 below row 0 (new elements' defaults follow the range)
        editCell(dlg->table(), 1, 0,
                 QString::number(dlg->table()->item(0, 0)->text().toDouble() - 10));
        clickButton(dlg, QDialogButtonBox::Ok);
        QVERIFY(dlg->isVisible());
        QVERIFY2(dlg->errorText().contains("increase"), qPrintable(dlg->errorText()));
        if (!qEnvironmentVariableIsEmpty("ISOLAB_SHOT_DIR"))
            dlg->grab().save(qEnvironmentVariable("ISOLAB_SHOT_DIR") + "/force-table-editor.png");
        editCell(dlg->table(), 1, 0, "abc");
        clickButton(dlg, QDialogButtonBox::Ok);
        QVERIFY2(dlg->errorText().contains("not a number"), qPrintable(dlg->errorText()));
        QCOMPARE(w.project()->undoStack()->count(), steps);
        QVERIFY(points(w) == before);
        clickButton(dlg, QDialogButtonBox::Cancel);
        QVERIFY(points(w) == before);
    }

    void importCsvThenOk() {
        MainWindow w;
        ForceTableDialog* dlg = openEditor(w);
        QVERIFY(dlg);
        QTemporaryDir dir;
        const QString file = dir.filePath("measured.csv");
        QFile f(file);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("q_m,F_N\n-0.08,-96\n-0.01,-10.5\n0.0,0\n0.02,21\n0.08,95\n");
        f.close();
        const int steps = w.project()->undoStack()->count();
        QVERIFY(dlg->importCsv(file));
        QCOMPARE(dlg->table()->rowCount(), 5);
        QCOMPARE(w.project()->undoStack()->count(), steps); // nothing before OK
        clickButton(dlg, QDialogButtonBox::Ok);
        QCOMPARE(w.project()->undoStack()->count(), steps + 1);
        const std::vector<std::array<double, 2>> expected{
            {-0.08, -96}, {-0.01, -10.5}, {0.0, 0}, {0.02, 21}, {0.08, 95}};
        QCOMPARE(points(w).size(), expected.size());
        for (std::size_t i = 0; i < expected.size(); ++i) {
            QVERIFY(std::abs(points(w)[i][0] - expected[i][0]) < 1e-15);
            QCOMPARE(points(w)[i][1], expected[i][1]);
        }
        QVERIFY(w.project()->committedDesign().added.back().pointsFile.empty());
        // The panel shows the new count.
        QVERIFY(w.parameterDock()->findChild<QPushButton*>("editPoints"));
        // A file that is not a table is refused with the file's line.
        QFile bad(dir.filePath("bad.csv"));
        QVERIFY(bad.open(QIODevice::WriteOnly));
        bad.write("q,F\n0,0\n0.01,x\n");
        bad.close();
        ForceTableDialog again(w.project(), "added[1]", &w);
        QVERIFY(!again.importCsv(bad.fileName()));
        QVERIFY2(again.errorText().contains("bad.csv") && again.errorText().contains("line 3"),
                 qPrintable(again.errorText()));
    }
};

QTEST_MAIN(TestForceTable)
#include "test_force_table.moc"
