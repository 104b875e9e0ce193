// Multi-axis projects in the workbench (SPEC §5), driven with the events a person sends: File ▸
// New ▸ 3-D project from the menu bar, a click on the x tab, a drag of a handle there, Ctrl+Z,
// Ctrl+Y, clicks on the other tabs, Axes ▸ Remove axis shown and its undo; then save and reopen:
// the project is identical, and the autosave bytes hold every axis.
#include "AxisTabs.h"
#include "MainWindow.h"
#include "Project.h"
#include "ProjectFile.h"
#include "WindowFixture.h"
#include "model/Model.hpp"

#include <QDockWidget>
#include <QFileDialog>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QProcess>
#include <QStandardPaths>
#include <QTabBar>
#include <QTemporaryDir>
#include <QTimer>
#include <QUndoStack>
#include <QtTest>

using namespace isolab;

namespace {

/// Opens the menus of `path` (texts without "&") from the menu bar with mouse clicks, as a
/// person does, and clicks the last one.
bool chooseMenu(MainWindow& w, const QStringList& path) {
    QMenuBar* bar = w.menuBar();
    QWidget* in = bar;
    QList<QAction*> actions = bar->actions();
    for (qsizetype i = 0; i < path.size(); ++i) {
        QAction* found = nullptr;
        for (QAction* a : actions)
            if (a->text().remove('&').startsWith(path[i]))
                found = a;
        if (!found) {
            qWarning("no menu entry %s", qPrintable(path[i]));
            return false;
        }
        const QRect r =
            in == bar ? bar->actionGeometry(found) : static_cast<QMenu*>(in)->actionGeometry(found);
        QTest::mouseMove(in, r.center());
        QTest::mouseClick(in, Qt::LeftButton, {}, r.center());
        if (i + 1 == path.size())
            return true;
        QMenu* sub = found->menu();
        if (!sub || !QTest::qWaitFor([sub] { return sub->isVisible(); }, 3000)) {
            qWarning("menu %s did not open", qPrintable(path[i]));
            return false;
        }
        in = sub;
        actions = sub->actions();
    }
    return false;
}

/// Clicks the tab of `axis`.
bool clickTab(MainWindow& w, const QString& axis) {
    QTabBar* tabs = w.axisTabs()->tabBar();
    for (int i = 0; i < tabs->count(); ++i)
        if (tabs->tabData(i).toString() == axis) {
            QTest::mouseClick(tabs, Qt::LeftButton, {}, tabs->tabRect(i).center());
            return true;
        }
    return false;
}

/// Drags handle 0 of the potential editor sideways by `dx` pixels.
void dragHandle(PotentialEditor* ed, int dx) {
    const QPoint p0 = windowfixture::pressHandle(ed, 0);
    for (int k = 1; k <= 5; ++k)
        QTest::mouseMove(ed->plot(), p0 + QPoint(dx * k / 5, 0));
    QTest::mouseRelease(ed->plot(), Qt::LeftButton, Qt::NoModifier, p0 + QPoint(dx, 0));
}

} // namespace

class TestMultiAxisGui : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { windowfixture::isolateSettings("test_multiaxis_gui"); }

    void createDragUndoSwitchSaveReopen() {
        MainWindow w;
        QVERIFY(windowfixture::showExample(w));
        Project* project = w.project();
        QVERIFY(!project->isMultiAxis());
        QVERIFY(!w.axisTabs()->isVisible()); // a one-axis design has no tabs
        QVERIFY(!w.axisTabs()->summaryLabel()->isVisible()); // nor a 3-D summary

        QVERIFY(chooseMenu(w, {"File", "New", "3-D project"}));
        QTRY_VERIFY(project->isMultiAxis());
        QTRY_VERIFY(w.axisTabs()->isVisible());
        QTabBar* tabs = w.axisTabs()->tabBar();
        QCOMPARE(tabs->count(), 3);
        QVERIFY(project->currentAxis() == Axis::Z);
        QVERIFY(w.axisTabs()->summaryLabel()->text().contains("57 kg")); // x carries 57 kg
        // The 3-D summary is with the other results, in the Results dock.
        auto* resultsDock = w.findChild<QDockWidget*>("ResultsDock");
        QVERIFY(resultsDock && resultsDock->isAncestorOf(w.axisTabs()->summaryLabel()));
        QVERIFY(w.axisTabs()->summaryLabel()->isVisibleTo(resultsDock));
        QVERIFY(w.axisTabs()->summaryLabel()->text().contains("3-D summary"));
        const MultiAxisDesign created = *project->multiAxisProject();

        // The x tab: the editor shows the horizontal stage with its supported mass.
        QVERIFY(clickTab(w, "x"));
        QTRY_VERIFY(project->currentAxis() == Axis::X);
        QCOMPARE(project->design().payload.mass, 57.0);
        QVERIFY(project->design().payload.orientation == Orientation::Horizontal);
        QVERIFY(!project->isDirty()); // switching axes is not an edit

        dragHandle(w.potentialEditor(), 40);
        QTRY_COMPARE(project->undoStack()->count(), 1);
        const MultiAxisDesign dragged = *project->multiAxisProject();
        QVERIFY(!(dragged.axes.at(Axis::X) == created.axes.at(Axis::X)));
        QVERIFY(dragged.axes.at(Axis::Z) == created.axes.at(Axis::Z));
        // y is the same design as x: it follows, with its own supported mass.
        QVERIFY(axisDesign(dragged, Axis::Y).added == dragged.axes.at(Axis::X).design.added);
        QCOMPARE(axisDesign(dragged, Axis::Y).payload.mass, 53.0);

        // Undo from another tab goes back to x and restores it.
        QVERIFY(clickTab(w, "z"));
        QTRY_VERIFY(project->currentAxis() == Axis::Z);
        QTest::keyClick(&w, Qt::Key_Z, Qt::ControlModifier);
        QTRY_VERIFY(project->currentAxis() == Axis::X);
        QVERIFY(*project->multiAxisProject() == created);
        QTest::keyClick(&w, Qt::Key_Y, Qt::ControlModifier);
        QVERIFY(*project->multiAxisProject() == dragged);

        // Remove axis y from the Axes menu, undo it.
        QVERIFY(clickTab(w, "y"));
        QTRY_VERIFY(project->currentAxis() == Axis::Y);
        QVERIFY(chooseMenu(w, {"Axes", "Remove axis shown"}));
        QTRY_COMPARE(tabs->count(), 2);
        QVERIFY(project->multiAxisProject()->stack == (std::vector<Axis>{Axis::X, Axis::Z}));
        QTest::keyClick(&w, Qt::Key_Z, Qt::ControlModifier);
        QTRY_COMPARE(tabs->count(), 3);
        QVERIFY(*project->multiAxisProject() == dragged);

        // The autosave holds every axis.
        const ProjectDocument autosaved = ProjectFile::fromJson(project->toBytes(), "autosave");
        QVERIFY(autosaved.multiAxis && *autosaved.multiAxis == dragged);

        // Save, reopen: identical.
        QVERIFY(clickTab(w, "z"));
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const QString path = dir.filePath("table.isolab");
        QVERIFY(w.saveTo(path, true));
        QVERIFY(!project->isDirty());
        QVERIFY(w.openFile(path, true));
        QVERIFY(project->isMultiAxis());
        QCOMPARE(tabs->count(), 3);
        QVERIFY(*project->multiAxisProject() == dragged);
        QCOMPARE(project->toBytes(), ProjectFile::toJson(ProjectFile::read(path)));
        QVERIFY(!ProjectFile::read(path).view.contains("axis")); // z, the first: not written

        // Saved on the x tab, it opens on the x tab (the monkey: it came back showing z).
        QVERIFY(clickTab(w, "x"));
        QTRY_VERIFY(project->currentAxis() == Axis::X);
        const Design shown = project->committedDesign();
        QVERIFY(w.saveTo(path, true));
        QCOMPARE(ProjectFile::read(path).view.value("axis").toString(), QString("x"));
        QVERIFY(w.openFile(path, true));
        QVERIFY(project->currentAxis() == Axis::X);
        QTRY_COMPARE(tabs->tabData(tabs->currentIndex()).toString(), QString("x"));
        QVERIFY(project->committedDesign() == shown);
        QVERIFY(*project->multiAxisProject() == dragged);
    }

    void addAnAxisToAOneAxisDesign() {
        MainWindow w;
        QVERIFY(windowfixture::showExample(w, windowfixture::kWorkbench,
                                           "example:horizontal-pendulum"));
        Project* project = w.project();
        const Design before = project->committedDesign();
        QVERIFY(chooseMenu(w, {"Axes", "Add axis z"}));
        QTRY_VERIFY(project->isMultiAxis());
        QCOMPARE(w.axisTabs()->tabBar()->count(), 2);
        QVERIFY(project->currentAxis() == Axis::Z);
        QVERIFY(project->design().payload.orientation == Orientation::Vertical);
        QTest::keyClick(&w, Qt::Key_Z, Qt::ControlModifier);
        QTRY_VERIFY(!project->isMultiAxis());
        QVERIFY(project->committedDesign() == before);
        QVERIFY(!w.axisTabs()->isVisible());
    }

    void exportReportFromTheMenuCoversEveryAxis() {
        // File ▸ Export Report on a 3-D project writes what `isolab report` writes: the summary
        // and every axis, not only the tab shown.
        if (QStandardPaths::findExecutable("pdftotext").isEmpty())
            QFAIL("pdftotext (poppler-utils, installed by installer/setup.sh) is needed");
        MainWindow w;
        QVERIFY(windowfixture::showExample(w, windowfixture::kWorkbench, "example:3d-table"));
        QVERIFY(clickTab(w, "x"));
        QTRY_VERIFY(w.project()->currentAxis() == Axis::X);
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const QString pdf = dir.filePath("table.pdf");
        QString told;
        QTimer answer; // the file dialog, then the "Wrote … (N pages)" box; not the progress
        answer.setInterval(20);
        connect(&answer, &QTimer::timeout, [&] {
            QWidget* modal = QApplication::activeModalWidget();
            if (auto* dlg = qobject_cast<QFileDialog*>(modal); dlg && dlg->isVisible()) {
                if (dlg->property("answered").toBool())
                    return;
                dlg->setProperty("answered", true);
                dlg->selectFile(pdf);
                // Qt's own dialog (offscreen): what a person types into the name field.
                if (auto* name = dlg->findChild<QLineEdit*>("fileNameEdit"))
                    name->setText(pdf);
                QMetaObject::invokeMethod(dlg, "accept", Qt::QueuedConnection);
            } else if (auto* box = qobject_cast<QMessageBox*>(modal)) {
                told = box->text();
                box->close();
            }
        });
        answer.start();
        QVERIFY(chooseMenu(w, {"File", "Export Report (PDF)…"}));
        QTRY_VERIFY_WITH_TIMEOUT(!told.isEmpty(), 120000);
        answer.stop();
        QVERIFY2(told.startsWith("Wrote"), qPrintable(told));
        QVERIFY2(QFile::exists(pdf), qPrintable(told));
        QProcess text;
        text.start("pdftotext", {"-layout", pdf, "-"});
        QVERIFY(text.waitForFinished(60000));
        const QString all = QString::fromUtf8(text.readAllStandardOutput());
        QVERIFY2(all.contains("3-D summary"), qPrintable(all.left(1500)));
        const qsizetype z = all.indexOf("Axis z"), x = all.indexOf("Axis x"),
                        y = all.indexOf("Axis y");
        QVERIFY2(z > 0 && z < x && x < y, qPrintable(all.left(1500)));
    }

    void everyExampleTakesEveryAxisAndOpensAgain() {
        // A new axis starts from the shown design turned; it must build, or the file would not
        // open again (the monkey, seed 17: euler-spring's balanced precompression has no load
        // to carry on a horizontal axis).
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        for (const QString& name : ProjectFile::exampleNames()) {
            Project project;
            project.open("example:" + name);
            for (const Axis a : allAxes())
                project.addAxis(a); // false for the axes it has
            QVERIFY2(project.isMultiAxis(), qPrintable(name));
            for (const Axis a : project.axes()) {
                QString why;
                try {
                    Model::build(axisDesign(*project.multiAxisProject(), a));
                } catch (const DesignError& e) {
                    why = QString::fromUtf8(e.what());
                }
                QVERIFY2(why.isEmpty(), qPrintable(name + " axis " + toString(a).data() + ": " + why));
            }
            const QString path = dir.filePath(name + ".isolab");
            project.save(path);
            const ProjectDocument back = ProjectFile::read(path); // throws if it cannot be read
            QVERIFY2(back.multiAxis && *back.multiAxis == *project.multiAxisProject(),
                     qPrintable(name));
        }
    }
};

QTEST_MAIN(TestMultiAxisGui)
#include "test_multiaxis_gui.moc"
