// The "Comfort & criteria" view in the workbench, driven as a person would: its figures are the
// core's for the design shown, they follow a drag preview, the time-domain run arrives in the
// background (and Cancel stops it), a spectrum edit typed into the table is one undo step, a
// refused value is explained, and the report gains the comfort section.
#include "support/StatusCompare.h"
#include "AnalysisRunner.h"
#include "ComfortView.h"
#include "MainWindow.h"
#include "Project.h"
#include "WindowFixture.h"
#include "docks/ComfortDock.h"
#include "model/Model.hpp"
#include "report/ReportWriter.h"

#include <QDockWidget>
#include <QLabel>
#include <QProcess>
#include <QPushButton>
#include <QTabBar>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>

using namespace isolab;

namespace {
ComfortResult coreLinear(const Design& d) {
    const Model m = Model::build(d);
    return linearComfort(m, analyzeStatics(m), defaultWeighting(d));
}

/// Types `text` into a table cell as a person does: click the cell, F2, select all, type, Enter.
void typeInto(QTableWidget* t, int row, int column, const QString& text) {
    t->scrollToItem(t->item(row, column));
    const QRect r = t->visualItemRect(t->item(row, column));
    QTest::mouseClick(t->viewport(), Qt::LeftButton, {}, r.center());
    QCOMPARE(t->currentRow(), row);
    QCOMPARE(t->currentColumn(), column);
    QTest::keyClick(t, Qt::Key_F2);
    QWidget* editor = QApplication::focusWidget();
    QVERIFY2(editor && editor->inherits("QLineEdit") && editor->parentWidget() == t->viewport(),
             editor ? editor->metaObject()->className() : "no focus");
    QTest::keyClick(editor, Qt::Key_A, Qt::ControlModifier);
    QTest::keyClicks(editor, text);
    QTest::keyClick(editor, Qt::Key_Return);
    // The delegate commits and closes its editor through a queued call.
    QTRY_VERIFY(QApplication::focusWidget() != editor);
}
} // namespace

class TestComfortView : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        windowfixture::isolateSettings("test_comfort_view");
    }

    /// A new window shows the transmissibility tab first, and the comfort tab's title has no
    /// '&' that a tab bar would turn into a mnemonic ("Comfort _criteria").
    void newWindowShowsTransmissibilityFirst() {
        MainWindow w;
        w.resize(1400, 900);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QTabBar* bottom = nullptr;
        for (auto* bar : w.findChildren<QTabBar*>())
            for (int i = 0; i < bar->count(); ++i)
                if (bar->tabText(i) == "Transmissibility")
                    bottom = bar;
        QVERIFY(bottom);
        QCOMPARE(bottom->tabText(bottom->currentIndex()), QString("Transmissibility"));
        for (int i = 0; i < bottom->count(); ++i)
            QVERIFY2(!bottom->tabText(i).contains('&'), qPrintable(bottom->tabText(i)));
    }

    void figuresFollowTheDesignAndEdits() {
        MainWindow w;
        w.resize(1400, 900);
        w.show();
        w.activateWindow(); // keyboard focus goes where a person clicks
        QVERIFY(QTest::qWaitForWindowActive(&w));
        QVERIFY(w.openFile("example:driver-seat", true));
        auto* cd = w.findChild<ComfortDock*>();
        QVERIFY(cd);
        cd->setDebounceMs(0);
        cd->dock()->raise();
        QTRY_VERIFY(cd->dock()->isVisible());
        Project* p = w.project();
        ComfortView* v = cd->view();

        // The linear figures are the core's.
        QTRY_VERIFY(cd->linear().has_value());
        const ComfortResult core = coreLinear(p->design());
        QCOMPARE(cd->linear()->seatPercent, core.seatPercent);
        QVERIFY2(v->figuresText().contains(QString::number(core.seatPercent, 'g', 3)),
                 qPrintable(v->figuresText()));
        qInfo("linear comfort figures: %.2f ms", cd->linearMs());

        // A preview (what a drag does) updates them at once and holds the time domain back.
        p->preview({{"added[0].stiffness", 1500}});
        QVERIFY(p->isPreviewing());
        const ComfortResult dragged = coreLinear(p->design());
        QCOMPARE(cd->linear()->payloadWeightedRms, dragged.payloadWeightedRms);
        QVERIFY(dragged.payloadWeightedRms != core.payloadWeightedRms);
        QVERIFY2(v->timeText().contains("drag"), qPrintable(v->timeText()));
        p->cancelPreview();

        // The time-domain run arrives in the background.
        QElapsedTimer clock;
        clock.start();
        QTRY_VERIFY_WITH_TIMEOUT(cd->time().has_value(), 60000);
        qInfo("time-domain comfort run (driver-seat, 300 s): %.2f s from the change",
              double(clock.elapsed()) / 1000);
        QCOMPARE(cd->time()->status, Status::Ok);
        QVERIFY2(v->timeText().contains("VDV"), qPrintable(v->timeText()));
        if (const QString shot = qEnvironmentVariable("ISOLAB_COMFORT_SHOT"); !shot.isEmpty())
            w.grab().save(shot); // a look at the view, for a person (not a check)

        // Editing a cell is one undo step, and the figures follow it.
        QTableWidget* t = v->table();
        const int steps = p->undoStack()->count();
        const double before = p->design().excitation.random->psd[3][1];
        typeInto(t, 3, 1, "0.03");
        QTRY_COMPARE(p->undoStack()->count(), steps + 1);
        QCOMPARE(p->design().excitation.random->psd[3][1], 0.03);
        QCOMPARE(cd->linear()->payloadWeightedRms, coreLinear(p->design()).payloadWeightedRms);
        p->undoStack()->undo();
        QCOMPARE(p->design().excitation.random->psd[3][1], before);
        QCOMPARE(t->item(3, 1)->text().toDouble(), before);

        // A refused value: nothing changes, the reason is shown with the path.
        typeInto(t, 2, 0, "50");
        QCOMPARE(p->undoStack()->count(), steps + 1); // the undone step is still on the stack
        QCOMPARE(p->undoStack()->index(), steps);
        auto* msg = v->findChild<QLabel*>("comfortEditMessage");
        QVERIFY2(msg->text().contains("psd[3][0]"), qPrintable(msg->text()));

        // Cancel stops a running job.
        QTest::mouseClick(v->findChild<QPushButton*>("comfortRun"), Qt::LeftButton);
        QVERIFY(cd->isRunning());
        QTest::mouseClick(v->findChild<QPushButton*>("comfortCancel"), Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(!cd->isRunning(), 10000);
        QCOMPARE(cd->time()->status, Status::Cancelled);

        // Remove and add the spectrum back: two undo steps, and the view says why it is empty.
        QTest::mouseClick(v->findChild<QPushButton*>("comfortRemoveSpectrum"), Qt::LeftButton);
        QVERIFY(!p->design().excitation.random);
        QVERIFY(!cd->linear());
        QVERIFY2(v->figuresText().contains("No random excitation"), qPrintable(v->figuresText()));
        auto* add = v->findChild<QPushButton*>("comfortAddSpectrum");
        QVERIFY(add->isVisible());
        QTest::mouseClick(add, Qt::LeftButton);
        QVERIFY(p->design().excitation.random);
        QVERIFY(cd->linear());
        p->undoStack()->undo();
        p->undoStack()->undo();
        QCOMPARE(p->design().excitation.random->psd.size(), std::size_t(9));
    }

    void reportHasTheComfortSection() {
        QTemporaryDir dir;
        const QString pdf = dir.filePath("seat.pdf");
        ReportOptions o;
        o.frfPoints = 12;
        o.timeDomain = false;
        QString error;
        int pages = 0;
        QVERIFY2(writeReport(ProjectFile::read("example:driver-seat"), pdf, o, &error, {}, &pages),
                 qPrintable(error));
        QProcess text;
        text.start("pdftotext", {pdf, "-"});
        if (!text.waitForStarted())
            QFAIL("pdftotext is needed (poppler-utils, installer/setup.sh)");
        text.waitForFinished();
        const QString body = QString::fromUtf8(text.readAllStandardOutput());
        QVERIFY2(body.contains("Comfort and vibration criteria"), qPrintable(body.left(400)));
        QVERIFY(body.contains("SEAT"));
        const ComfortResult core = coreLinear(ProjectFile::read("example:driver-seat").design);
        QVERIFY2(body.contains(QString::number(core.seatPercent, 'g', 4)), "the SEAT value");
        QVERIFY(body.contains("One-third-octave band"));
        // A design without a random excitation has no such section.
        const QString pdf2 = dir.filePath("qzs.pdf");
        QVERIFY(writeReport(ProjectFile::read("example:carrella-qzs"), pdf2, o, &error));
        QProcess text2;
        text2.start("pdftotext", {pdf2, "-"});
        text2.waitForFinished();
        QVERIFY(!QString::fromUtf8(text2.readAllStandardOutput()).contains("Comfort and vibration"));
    }
};

QTEST_MAIN(TestComfortView)
#include "test_comfort_view.moc"
