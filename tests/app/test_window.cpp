// The main window as a new user meets it (issue 13): it fits a small screen, long results wrap
// instead of widening it, a layout that does not fit is discarded, the shortcuts people press
// work, the menus and undo texts read as words, the time-domain sweep is not restarted for
// nothing, and crash recovery names the design it recovers. Events as a person sends them.
#include "Autosave.h"
#include "ExpensiveRunner.h"
#include "MainWindow.h"
#include "PotentialEditor.h"
#include "Project.h"
#include "WindowFixture.h"
#include "ProjectFile.h"
#include "ResultsPanel.h"
#include "docks/AnalysisDocks.h"
#include "docks/DesignTreeDock.h"
#include "docks/ParameterDock.h"
#include "model/ParamPath.hpp"

#include <QAbstractButton>
#include <QDockWidget>
#include <QFileDialog>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QScreen>
#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTreeWidget>
#include <QUndoStack>
#include <QtTest>
#include <qcustomplot.h>

#include <functional>

using namespace isolab;
using namespace windowfixture;

namespace {

/// What a menu shows for an action text: '&' marks the mnemonic, "&&" is a literal '&'.
QString shownText(QString t) {
    t.replace(QStringLiteral("&&"), QStringLiteral("\x01"));
    t.remove(QLatin1Char('&'));
    t.replace(QLatin1Char('\x01'), QLatin1Char('&'));
    return t;
}

/// Runs `act` on the next modal dialog once it is shown (QMessageBox::exec, file dialogs).
/// A dialog still open after 10 s is closed, so a failure cannot hang the test.
void onNextModal(std::function<void(QWidget*)> act) {
    auto* timer = new QTimer;
    timer->setInterval(20);
    auto waited = std::make_shared<int>(0);
    QObject::connect(timer, &QTimer::timeout, [timer, act, waited] {
        QWidget* w = QApplication::activeModalWidget();
        if (w && w->isVisible() && *waited >= 0) {
            *waited = -1;
            act(w);
        } else if (*waited >= 0 && ++*waited > 500) {
            *waited = -1;
        }
        if (*waited < 0) {
            timer->stop();
            timer->deleteLater();
            QTimer::singleShot(10000, [] {
                if (QWidget* left = QApplication::activeModalWidget())
                    left->close();
            });
        }
    });
    timer->start();
}

void clearSettings() {
    QSettings s;
    s.remove("window");
}

} // namespace

class TestWindow : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        windowfixture::isolateSettings("isolab-test-window");
    }
    void init() { clearSettings(); }

    void usableAt1024x700() {
        MainWindow w;
        QVERIFY(showExample(w, {1024, 700}));
        QTest::qWait(50);
        const QSize min = w.minimumSizeHint().expandedTo(w.minimumSize());
        QVERIFY2(min.width() <= 1024 && min.height() <= 700,
                 qPrintable(QString("minimum %1x%2").arg(min.width()).arg(min.height())));
        QCOMPARE(w.size(), QSize(1024, 700));
        // Every part still has room to be used.
        QVERIFY2(w.designTree()->width() >= 180, qPrintable(QString::number(w.designTree()->width())));
        QVERIFY(w.designTree()->height() >= 120);
        QVERIFY(w.parameterDock()->height() >= 150);
        QVERIFY(w.potentialEditor()->width() >= 300 && w.potentialEditor()->height() >= 200);
        QVERIFY(w.resultsPanel()->width() >= 180);
        if (!qEnvironmentVariableIsEmpty("ISOLAB_SHOT_DIR"))
            w.grab().save(qEnvironmentVariable("ISOLAB_SHOT_DIR") + "/window-1024x700.png");
    }

    void longResultTextWraps() {
        MainWindow w;
        QVERIFY(showExample(w, {1024, 700}));
        QTest::qWait(50);
        const int treeWidth = w.designTree()->width();
        // Far too much negative stiffness: no stable equilibrium, and a long reason why.
        QVERIFY(w.project()->setParameter("added[0].stiffness", 2e6));
        QTest::qWait(50);
        const QString q = w.resultsPanel()->text("q");
        QVERIFY2(q.size() > 60, qPrintable(q));
        QCOMPARE(w.size(), QSize(1024, 700));
        QVERIFY(w.minimumSizeHint().width() <= 1024);
        QVERIFY2(w.designTree()->width() >= treeWidth - 5,
                 qPrintable(QString("%1 -> %2").arg(treeWidth).arg(w.designTree()->width())));
        // A broken design's message (opened from a file, say) wraps too.
        Design broken = w.project()->committedDesign();
        broken.payload.mass = -1;
        w.project()->editDesign(broken, "break it");
        QTest::qWait(50);
        QVERIFY(!w.resultsPanel()->text("error").isEmpty());
        QCOMPARE(w.size(), QSize(1024, 700));
    }

    void layoutThatDoesNotFitTheScreenIsDiscarded() {
        const QSize avail = QGuiApplication::primaryScreen()->availableSize();
        {
            MainWindow w;
            w.show();
            QVERIFY(QTest::qWaitForWindowExposed(&w));
            w.resize(avail.width() + 900, avail.height() + 700); // a window that ran away
            QTest::qWait(20);
            w.close(); // saves the layout
        }
        MainWindow again;
        QVERIFY2(again.width() <= avail.width() && again.height() <= avail.height(),
                 qPrintable(QString("%1x%2 on %3x%4")
                                .arg(again.width())
                                .arg(again.height())
                                .arg(avail.width())
                                .arg(avail.height())));
    }

    void ctrlYRedoes() {
        MainWindow w;
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QVERIFY(w.openFile("example:driver-seat", true));
        QVERIFY(w.project()->setParameter("added[0].stiffness", 2100.0));
        QTest::keyClick(&w, Qt::Key_Z, Qt::ControlModifier);
        QCOMPARE(getParameter(w.project()->committedDesign(), "added[0].stiffness"), 2000.0);
        QTest::keyClick(&w, Qt::Key_Y, Qt::ControlModifier);
        QCOMPARE(getParameter(w.project()->committedDesign(), "added[0].stiffness"), 2100.0);
        QTest::keyClick(&w, Qt::Key_Z, Qt::ControlModifier);
        QTest::keyClick(&w, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier); // also redo
        QCOMPARE(getParameter(w.project()->committedDesign(), "added[0].stiffness"), 2100.0);
    }

    void ctrlShiftSSavesAs() {
        QTemporaryDir dir;
        const QString path = dir.filePath("seat-copy.isolab");
        MainWindow w;
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QVERIFY(w.openFile("example:driver-seat", true));
        bool dialogSeen = false;
        onNextModal([&](QWidget* modal) {
            auto* dlg = qobject_cast<QFileDialog*>(modal);
            dialogSeen = dlg != nullptr;
            if (!dlg) {
                modal->close();
                return;
            }
            dlg->selectFile(path);
            QMetaObject::invokeMethod(dlg, "accept", Qt::QueuedConnection);
        });
        QTest::keyClick(&w, Qt::Key_S, Qt::ControlModifier | Qt::ShiftModifier);
        QTRY_VERIFY_WITH_TIMEOUT(dialogSeen, 5000);
        QTRY_VERIFY_WITH_TIMEOUT(QFile::exists(path), 5000);
        QCOMPARE(w.project()->filePath(), path);
    }

    void viewMenuShowsDockTitles() {
        MainWindow w;
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QTest::keyClick(&w, Qt::Key_V, Qt::AltModifier);
        QMenu* menu = nullptr;
        QTRY_VERIFY((menu = qobject_cast<QMenu*>(QApplication::activePopupWidget())));
        QStringList shown;
        for (QAction* a : menu->actions())
            shown << shownText(a->text());
        QTest::keyClick(menu, Qt::Key_Escape);
        int docks = 0;
        for (QDockWidget* d : w.findChildren<QDockWidget*>()) {
            QVERIFY2(shown.contains(d->windowTitle()),
                     qPrintable(d->windowTitle() + " not in " + shown.join(" | ")));
            ++docks;
        }
        QVERIFY(shown.contains("Force & stiffness"));
        QVERIFY(docks >= 5);
    }

    void undoTextNamesElementAndParameter() {
        MainWindow w;
        QVERIFY(showExample(w));
        PotentialEditor* ed = w.potentialEditor();
        const QPoint p0 = pressHandle(ed);
        QTest::mouseMove(ed->plot(), p0 + QPoint(0, 20));
        QTest::mouseRelease(ed->plot(), Qt::LeftButton, Qt::NoModifier, p0 + QPoint(0, 20));
        QCOMPARE(w.project()->undoStack()->count(), 1);
        // The Edit menu's undo entry, as the user reads it.
        QAction* undo = nullptr;
        for (QAction* a : w.menuBar()->actions())
            if (shownText(a->text()) == "Edit")
                for (QAction* e : a->menu()->actions())
                    if (shownText(e->text()).startsWith("Undo"))
                        undo = e;
        QVERIFY(undo);
        QCOMPARE(shownText(undo->text()), QString("Undo Drag oblique springs: Stiffness"));

        // Refusals in display units: the range in mm, not metres.
        QString error;
        QVERIFY(!w.project()->setParameter("operating_point", 0.1, &error));
        QVERIFY2(error.contains("Operating point") && error.contains("60.00") && error.contains("mm]") &&
                     !error.contains("0.06"),
                 qPrintable(error));
    }

    void timeDomainIsNotRestartedForNothing() {
        MainWindow w;
        QVERIFY(showExample(w));
        ExpensiveRunner* runner = w.analysisDocks()->expensiveRunner();
        QTRY_VERIFY_WITH_TIMEOUT(runner->timeResult() != nullptr, 60000);
        const int jobs = runner->jobsStarted();

        // A drag cancelled with Esc: the design is back as it was.
        PotentialEditor* ed = w.potentialEditor();
        const QPoint p0 = pressHandle(ed);
        QTest::mouseMove(ed->plot(), p0 + QPoint(0, 30));
        QVERIFY(w.project()->isPreviewing());
        QTest::keyClick(ed->plot(), Qt::Key_Escape);
        QVERIFY(!w.project()->isPreviewing());
        QTest::qWait(500); // longer than the debounce
        QCOMPARE(runner->jobsStarted(), jobs);
        QVERIFY(runner->timeResult() != nullptr);
        QVERIFY(!runner->isBusy());

        // A rename in the design tree (F2, type, Enter): names are not physics.
        QTreeWidget* tree = w.designTree()->tree();
        w.designTree()->select({DesignSelection::Element, true, 0});
        tree->setFocus();
        QTest::keyClick(tree, Qt::Key_F2);
        auto* editor = qobject_cast<QLineEdit*>(QApplication::focusWidget());
        QVERIFY(editor);
        editor->selectAll();
        QTest::keyClicks(editor, "side springs");
        QTest::keyClick(editor, Qt::Key_Return);
        QTRY_COMPARE(QString::fromStdString(w.project()->committedDesign().added[0].name),
                     QString("side springs"));
        QTest::qWait(500);
        QCOMPARE(runner->jobsStarted(), jobs);
        QVERIFY(runner->timeResult() != nullptr);

        // A real change restarts it.
        QVERIFY(w.project()->setParameter("added[0].stiffness", 2100.0));
        QTRY_VERIFY_WITH_TIMEOUT(runner->jobsStarted() == jobs + 1, 5000);
    }

    void recoveryNamesTheDesignAndKeepsTheExampleName() {
        // What a crashed session left: an autosave of the edited example, no live lock.
        QDir().mkpath(Autosave::folder());
        const QString file = Autosave::folder() + "/session-999999.isolab";
        ProjectDocument doc = ProjectFile::read("example:driver-seat");
        setParameter(doc.design, "added[0].stiffness", 2345.0);
        {
            QFile f(file);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write(ProjectFile::toJson(doc));
            QFile o(file + ".origin");
            QVERIFY(o.open(QIODevice::WriteOnly));
            o.write("example:driver-seat");
        }
        MainWindow w;
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QString text;
        onNextModal([&](QWidget* modal) {
            auto* box = qobject_cast<QMessageBox*>(modal);
            if (!box) {
                modal->close();
                return;
            }
            text = box->text();
            QTest::mouseClick(box->button(QMessageBox::Yes), Qt::LeftButton);
        });
        QVERIFY(w.offerRecovery());
        QVERIFY2(text.contains("driver-seat.isolab"), qPrintable(text));
        QVERIFY2(text.contains(QString::fromStdString(doc.design.title).toHtmlEscaped()),
                 qPrintable(text));
        QCOMPARE(getParameter(w.project()->committedDesign(), "added[0].stiffness"), 2345.0);
        QCOMPARE(w.project()->displayName(), QString("driver-seat.isolab"));
        QVERIFY(w.windowTitle().startsWith("driver-seat.isolab"));
        QVERIFY(w.project()->isDirty());
        QVERIFY(!QFile::exists(file));
    }
};

QTEST_MAIN(TestWindow)
#include "test_window.moc"
