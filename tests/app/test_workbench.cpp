// The workbench as a user drives it (offscreen): drag a handle, edit in the panel, edit the
// tree, undo everything, save and reopen, autosave.
#include "AnalysisRunner.h"
#include "Autosave.h"
#include "MainWindow.h"
#include "PotentialEditor.h"
#include "Project.h"
#include "ProjectFile.h"
#include "ResultsPanel.h"
#include "Units.h"
#include "WindowFixture.h"
#include "docks/DesignTreeDock.h"
#include "docks/ParameterDock.h"
#include "model/ParamPath.hpp"

#include <QDoubleSpinBox>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>
#include <qcustomplot.h>

using namespace isolab;
using namespace windowfixture;

class TestWorkbench : public QObject {
    Q_OBJECT
    static double stiffness(const Project* p) {
        return getParameter(p->committedDesign(), "added[0].stiffness");
    }
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void dragHandleChangesParameterWithOneUndoStep() {
        MainWindow w;
        QVERIFY(showExample(w));
        QCoreApplication::processEvents();
        PotentialEditor* ed = w.potentialEditor();
        QCOMPARE(ed->handles().size(), 1);
        QCOMPARE(ed->handles()[0].yPath, QString("added[0].stiffness"));
        ed->plot()->replot();
        const double k0 = stiffness(w.project());
        const QString fn0 = w.resultsPanel()->text("fn");
        const auto total0 = w.runner()->cheap()->curves.total.U;
        const QPoint p0 = ed->handlePixel(0).toPoint();
        // Where the pointer will be 40 px below the press, in plotted energy (the view does not
        // move during a drag).
        const QCPAxis* ya = ed->plot()->yAxis;
        const double y0 = ya->pixelToCoord(ed->handlePixel(0).y());
        const double target = y0 + ya->pixelToCoord(p0.y() + 40) - ya->pixelToCoord(p0.y());
        QWidget* surface = ed->plot();
        QTest::mousePress(surface, Qt::LeftButton, Qt::NoModifier, p0);
        QVERIFY(ed->isDragging());
        // The added curve is negative there: dragging down deepens it (more stiffness).
        QTest::mouseMove(surface, p0 + QPoint(0, 20));
        QVERIFY(w.project()->isPreviewing());
        const QString fnLive = w.resultsPanel()->text("fn");
        QVERIFY2(fnLive != fn0, qPrintable(fnLive));
        QVERIFY(w.runner()->cheap()->curves.total.U != total0);
        QCOMPARE(w.project()->undoStack()->count(), 0); // live preview, no command yet
        QTest::mouseMove(surface, p0 + QPoint(0, 40));
        // Documentation image of a drag in progress, when asked for.
        if (!qEnvironmentVariableIsEmpty("ISOLAB_SHOT_DIR")) {
            QCoreApplication::processEvents();
            w.grab().save(qEnvironmentVariable("ISOLAB_SHOT_DIR") + "/drag-in-progress.png");
        }
        QTest::mouseRelease(surface, Qt::LeftButton, Qt::NoModifier, p0 + QPoint(0, 40));
        QVERIFY(!ed->isDragging());
        QCOMPARE(w.project()->undoStack()->count(), 1);
        const double k1 = stiffness(w.project());
        QVERIFY2(k1 > k0, qPrintable(QString("%1 -> %2").arg(k0).arg(k1)));
        // The added potential is proportional to the stiffness: the drag scales it so the curve
        // follows the pointer at the handle, and the value is rounded to 3 significant digits.
        QCOMPARE(k1, units::roundSignificant(k0 * target / y0, 3));
        QVERIFY(w.resultsPanel()->text("fn") != fn0);
        w.project()->undoStack()->undo();
        QCOMPARE(stiffness(w.project()), k0); // exact value restored
        QCOMPARE(w.resultsPanel()->text("fn"), fn0);
    }

    void escapeCancelsADrag() {
        MainWindow w;
        w.show();
        QVERIFY(w.openFile("example:driver-seat", true));
        PotentialEditor* ed = w.potentialEditor();
        ed->plot()->replot();
        const double k0 = stiffness(w.project());
        const QPoint p0 = ed->handlePixel(0).toPoint();
        QTest::mousePress(ed->plot(), Qt::LeftButton, Qt::NoModifier, p0);
        QTest::mouseMove(ed->plot(), p0 + QPoint(0, 30));
        QVERIFY(w.project()->isPreviewing());
        QTest::keyClick(ed->plot(), Qt::Key_Escape);
        QVERIFY(!w.project()->isPreviewing());
        QCOMPARE(stiffness(w.project()), k0);
        QCOMPARE(w.project()->undoStack()->count(), 0);
    }

    void panelEditUpdatesViewsAndRefusesInvalid() {
        MainWindow w;
        w.show();
        QVERIFY(w.openFile("example:driver-seat", true));
        w.designTree()->select({DesignSelection::Element, true, 0});
        ParameterDock* pd = w.parameterDock();
        QVERIFY(pd->spinBox("added[0].span"));
        const QString fn0 = w.resultsPanel()->text("fn");
        // span is shown in mm: 0.0602 m = 60.2 mm
        QVERIFY(std::abs(pd->spinBox("added[0].span")->value() - 60.2) < 1e-9);
        QVERIFY(pd->enter("added[0].span", 62.0));
        QVERIFY(std::abs(getParameter(w.project()->committedDesign(), "added[0].span") - 0.062) <
                1e-12);
        QVERIFY(w.resultsPanel()->text("fn") != fn0);
        QCOMPARE(w.project()->undoStack()->count(), 1);
        // 0 mm span is not physical: refused, the reason shown, nothing pushed.
        QVERIFY(!pd->enter("added[0].span", 0.0));
        QVERIFY2(pd->errorText().contains("span"), qPrintable(pd->errorText()));
        QCOMPARE(w.project()->undoStack()->count(), 1);
        QVERIFY(std::abs(getParameter(w.project()->committedDesign(), "added[0].span") - 0.062) <
                1e-12);
    }

    void treeEditsUndoAndRoundTrip() {
        MainWindow w;
        QVERIFY(w.openFile("example:driver-seat", true));
        const Design original = w.project()->committedDesign();
        DesignTreeDock* t = w.designTree();
        t->addElement(true, "magnets");
        QCOMPARE(w.project()->committedDesign().added.size(), std::size_t(2));
        t->select({DesignSelection::Element, true, 1});
        t->moveSelected(-1);
        QCOMPARE(w.project()->committedDesign().added[0].type, std::string("magnets"));
        t->duplicateSelected();
        QCOMPARE(w.project()->committedDesign().added.size(), std::size_t(3));
        t->renameSelected("pair of magnets");
        t->setSelectedEnabled(false);
        t->select({DesignSelection::Element, true, 0});
        t->removeSelected();
        QCOMPARE(w.project()->committedDesign().added.size(), std::size_t(2));
        QVERIFY(w.project()->isDirty());

        QTemporaryDir dir;
        const QString path = dir.filePath("edited.isolab");
        QVERIFY(w.saveTo(path, true));
        QVERIFY(!w.project()->isDirty());
        const Design saved = w.project()->committedDesign();
        MainWindow w2;
        QVERIFY(w2.openFile(path, true));
        QVERIFY(w2.project()->committedDesign() == saved);

        while (w.project()->undoStack()->canUndo())
            w.project()->undoStack()->undo();
        QVERIFY(w.project()->committedDesign() == original);
    }

    void balanceToggleIsOneUndoStep() {
        MainWindow w;
        QVERIFY(w.openFile("example:driver-seat", true));
        Project* p = w.project();
        QVERIFY(isBalanced(p->committedDesign(), "original[0].preload"));
        // Fixing a balanced preload keeps its solved value (80 kg · 9.81 m/s²).
        QVERIFY(p->setBalanced("original[0].preload", false));
        QVERIFY(!isBalanced(p->committedDesign(), "original[0].preload"));
        QVERIFY(std::abs(getParameter(p->committedDesign(), "original[0].preload") - 784.8) < 1e-9);
        p->undoStack()->undo();
        QVERIFY(isBalanced(p->committedDesign(), "original[0].preload"));
        p->undoStack()->redo();
        QVERIFY(!isBalanced(p->committedDesign(), "original[0].preload"));
    }

    void autosaveWritesTheDesign() {
        MainWindow w;
        QVERIFY(w.openFile("example:driver-seat", true));
        QVERIFY(w.project()->setParameter("added[0].stiffness", 2100.0));
        QVERIFY(w.autosave()->saveNow());
        const ProjectDocument doc = ProjectFile::read(w.autosave()->sessionFile());
        QCOMPARE(getParameter(doc.design, "added[0].stiffness"), 2100.0);
        // A clean save removes the autosave: nothing to recover.
        QTemporaryDir dir;
        QVERIFY(w.saveTo(dir.filePath("x.isolab"), true));
        QVERIFY(!QFile::exists(w.autosave()->sessionFile()));
    }
};

QTEST_MAIN(TestWorkbench)
#include "test_workbench.moc"
