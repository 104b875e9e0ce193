// The GUI monkey (issue 13): seeded random events on the shown main window — clicks, double
// clicks, right clicks, drags (some cancelled with Esc), wheel turns, keys (Enter, Esc, Space,
// Tab, Delete, arrows, F2, shortcuts) and typed text (numbers, letters, 1e99, -0, empty, broken
// formulas) on the widgets it finds — across every bundled example, with undo/redo storms and
// save/open round trips (into a temporary folder) in between. Menus and dialogs that open are
// used for a few events and then closed by a timer, so nothing blocks.
//
// The CTest run is bounded (ISOLAB_MONKEY_EVENTS, default 1500 events, seed 13); a long run:
// `installer/dev.sh monkey SECONDS` (ISOLAB_MONKEY_SECONDS, ISOLAB_MONKEY_SEED). A crash it
// finds becomes a regression test with its seed (see regressionSeeds below, once there are any).
#include "MainWindow.h"
#include "Project.h"
#include "ProjectFile.h"

#include <QAbstractButton>
#include <QAbstractItemView>
#include <QAbstractSlider>
#include <QAbstractSpinBox>
#include <QApplication>
#include <QComboBox>
#include <QDialog>
#include <QDir>
#include <QFileInfo>
#include <QElapsedTimer>
#include <QLineEdit>
#include <QMenu>
#include <QStandardPaths>
#include <QTabBar>
#include <QTemporaryDir>
#include <QTimer>
#include <QUndoStack>
#include <QWheelEvent>
#include <QtTest>

#include <random>

using namespace isolab;

namespace {

class Monkey {
public:
    Monkey(MainWindow& w, quint64 seed, const QString& dir) : m_w(w), m_rng(seed), m_dir(dir) {}
    long events() const { return m_events; }
    long roundTrips() const { return m_roundTrips; }

    /// One random action; false when a check failed (the message says which).
    bool step(QString* failure) {
        ++m_events;
        if (m_events % 150 == 0)
            undoStorm();
        if (m_events % 200 == 0 && !roundTrip(failure))
            return false;
        QWidget* target = pickWidget();
        if (!target)
            return true;
        const QPoint p = randomPoint(target);
        switch (pick(12)) {
        case 0:
        case 1:
        case 2:
            QTest::mouseClick(target, Qt::LeftButton, modifiers(), p);
            break;
        case 3:
            QTest::mouseDClick(target, Qt::LeftButton, {}, p);
            break;
        case 4:
            if (pick(3) == 0) // a context menu (the closer closes it)
                QTest::mouseClick(target, Qt::RightButton, {}, p);
            else
                QTest::mouseClick(target, Qt::LeftButton, {}, p);
            break;
        case 5:
            drag(target, p);
            break;
        case 6:
            wheel(target, p);
            break;
        case 7:
        case 8:
            QTest::mouseClick(target, Qt::LeftButton, {}, p);
            typeText();
            break;
        case 9:
        case 10:
            pressKey();
            break;
        case 11:
            shortcut();
            break;
        }
        QCoreApplication::processEvents();
        return true;
    }

private:
    int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(m_rng); }

    Qt::KeyboardModifiers modifiers() {
        switch (pick(8)) {
        case 0:
            return Qt::ShiftModifier;
        case 1:
            return Qt::ControlModifier;
        default:
            return Qt::NoModifier;
        }
    }

    static bool interesting(QWidget* w) {
        return qobject_cast<QAbstractButton*>(w) || qobject_cast<QAbstractSpinBox*>(w) ||
               qobject_cast<QLineEdit*>(w) || qobject_cast<QAbstractSlider*>(w) ||
               qobject_cast<QComboBox*>(w) || qobject_cast<QTabBar*>(w) ||
               qobject_cast<QAbstractItemView*>(w->parentWidget()) ||
               w->inherits("QCustomPlot");
    }

    /// A visible, enabled widget of the active dialog if there is one, else of the window.
    QWidget* pickWidget() {
        QWidget* root = QApplication::activeModalWidget();
        if (!root)
            root = QApplication::activePopupWidget();
        if (!root)
            root = &m_w;
        if (root == &m_w && !m_w.isVisible())
            m_w.show(); // closed by a shortcut or a click: a person would start it again
        QList<QWidget*> all, good;
        for (QWidget* c : root->findChildren<QWidget*>()) {
            if (!c->isVisible() || !c->isEnabled() || c->width() < 2 || c->height() < 2)
                continue;
            if (qobject_cast<QMenu*>(c) && c != root)
                continue;
            all << c;
            if (interesting(c))
                good << c;
        }
        if (all.isEmpty())
            return root;
        const QList<QWidget*>& from = (!good.isEmpty() && pick(4) != 0) ? good : all;
        return from[pick(static_cast<int>(from.size()))];
    }

    QPoint randomPoint(QWidget* w) { return {pick(w->width()), pick(w->height())}; }

    void drag(QWidget* w, QPoint p) {
        const Qt::KeyboardModifiers mods = pick(4) == 0 ? Qt::ShiftModifier : Qt::NoModifier;
        QTest::mousePress(w, Qt::LeftButton, mods, p);
        const QPoint step(pick(41) - 20, pick(41) - 20);
        const int n = 2 + pick(6);
        for (int i = 1; i <= n; ++i) {
            QMouseEvent move(QEvent::MouseMove, QPointF(p + i * step),
                             QPointF(w->mapToGlobal(p + i * step)), Qt::NoButton, Qt::LeftButton,
                             mods);
            QApplication::sendEvent(w, &move);
        }
        if (pick(5) == 0)
            QTest::keyClick(w, Qt::Key_Escape);
        QTest::mouseRelease(w, Qt::LeftButton, mods, p + n * step);
    }

    void wheel(QWidget* w, QPoint p) {
        const int delta = pick(2) ? 120 : -120;
        QWheelEvent e(QPointF(p), QPointF(w->mapToGlobal(p)), QPoint(), QPoint(0, delta),
                      Qt::NoButton, modifiers(), Qt::NoScrollPhase, false);
        QApplication::sendEvent(w, &e);
    }

    QWidget* focus() {
        QWidget* f = QApplication::focusWidget();
        return f ? f : &m_w;
    }

    void typeText() {
        static const char* texts[] = {"2.5", "0",  "-5",     "1e99",    "-0",   "",    "abc",
                                      "1e",  "7.", "q^^2 + sin(", "1e-300", "12345678901234567890",
                                      "x",   "-1e15", "0.5*k*q^2"};
        const QString t = QString::fromLatin1(texts[pick(std::size(texts))]);
        QTest::keyClick(focus(), Qt::Key_A, Qt::ControlModifier);
        if (t.isEmpty())
            QTest::keyClick(focus(), Qt::Key_Delete);
        else
            QTest::keyClicks(focus(), t);
        static const Qt::Key ends[] = {Qt::Key_Return, Qt::Key_Enter, Qt::Key_Tab, Qt::Key_Escape};
        QTest::keyClick(focus(), ends[pick(std::size(ends))]);
    }

    void pressKey() {
        static const Qt::Key keys[] = {Qt::Key_Return, Qt::Key_Escape, Qt::Key_Space, Qt::Key_Tab,
                                       Qt::Key_Backtab, Qt::Key_Delete, Qt::Key_Up, Qt::Key_Down,
                                       Qt::Key_Left, Qt::Key_Right, Qt::Key_PageUp, Qt::Key_F2,
                                       Qt::Key_Home, Qt::Key_End};
        const Qt::Key k = keys[pick(std::size(keys))];
        QTest::keyClick(focus(), k, k == Qt::Key_Backtab ? Qt::ShiftModifier : modifiers());
    }

    void shortcut() {
        // Not Quit or Print (the report): the first ends the run, the second only takes time.
        static const QKeySequence keys[] = {
            QKeySequence(QKeySequence::Undo), QKeySequence(QKeySequence::Redo),
            QKeySequence(Qt::CTRL | Qt::Key_Y), QKeySequence(Qt::Key_F),
            QKeySequence(QKeySequence::Save), QKeySequence(QKeySequence::Open),
            QKeySequence(QKeySequence::New), QKeySequence(QKeySequence::SaveAs)};
        const QKeySequence& k = keys[pick(std::size(keys))];
        if (k.isEmpty())
            return; // a standard key this platform does not bind
        QTest::keyClick(focus(), k[0].key(), k[0].keyboardModifiers());
    }

    void undoStorm() {
        QUndoStack* u = m_w.project()->undoStack();
        for (int i = 0, n = 1 + pick(25); i < n; ++i) {
            if (pick(2))
                u->undo();
            else
                u->redo();
        }
        QCoreApplication::processEvents();
    }

    /// Save, open the saved file, and compare: the design must come back as it was.
    bool roundTrip(QString* failure) {
        if (QApplication::activeModalWidget())
            return true;
        const QString path = QStringLiteral("%1/monkey-%2.isolab").arg(m_dir).arg(m_events);
        const Design before = m_w.project()->committedDesign();
        const QByteArray beforeJson = documentJson();
        if (!m_w.saveTo(path, true))
            return true; // a design that cannot be saved stays open and dirty (tested elsewhere)
        if (!m_w.openFile(path, true)) {
            QString why;
            try {
                ProjectFile::read(path);
            } catch (const ProjectFileError& e) {
                why = e.message();
            }
            QFile::copy(path, QDir::temp().filePath(QFileInfo(path).fileName()));
            *failure = QStringLiteral("saved %1 but could not open it again: %2 (kept in %3)")
                           .arg(path, why, QDir::tempPath());
            return false;
        }
        ++m_roundTrips;
        // The whole document (every axis of a multi-axis project), then the design shown.
        const QByteArray afterJson = documentJson();
        if (afterJson != beforeJson) {
            *failure = QStringLiteral("%1 did not come back as it was saved: %2")
                           .arg(path, firstDifference(beforeJson, afterJson));
            return false;
        }
        if (!(m_w.project()->committedDesign() == before)) {
            ProjectDocument a, b;
            a.design = before;
            b.design = m_w.project()->committedDesign();
            *failure = QStringLiteral("%1 came back showing another design than was saved: %2")
                           .arg(path, firstDifference(ProjectFile::toJson(a),
                                                      ProjectFile::toJson(b)));
            return false;
        }
        return true;
    }

    QByteArray documentJson() const {
        ProjectDocument doc;
        doc.design = m_w.project()->committedDesign();
        doc.multiAxis = m_w.project()->multiAxisProject();
        return ProjectFile::toJson(doc);
    }

    static QString firstDifference(const QByteArray& a, const QByteArray& b) {
        const QList<QByteArray> la = a.split('\n'), lb = b.split('\n');
        for (qsizetype i = 0; i < std::max(la.size(), lb.size()); ++i) {
            const QByteArray x = i < la.size() ? la[i] : "(end)";
            const QByteArray y = i < lb.size() ? lb[i] : "(end)";
            if (x != y)
                return QStringLiteral("line %1: saved %2, opened %3")
                    .arg(i + 1)
                    .arg(QString::fromUtf8(x.trimmed()), QString::fromUtf8(y.trimmed()));
        }
        return QStringLiteral("the same JSON, but the designs differ (a value JSON cannot hold?)");
    }

    MainWindow& m_w;
    std::mt19937_64 m_rng;
    QString m_dir;
    long m_events = 0;
    long m_roundTrips = 0;
};

} // namespace

class TestMonkey : public QObject {
    Q_OBJECT

    /// Runs the monkey: `events` events, or for `seconds` when that is > 0.
    static void run(quint64 seed, long events, double seconds) {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        MainWindow w;
        w.resize(1400, 900);
        w.show();
        w.activateWindow();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        // Menus and dialogs get a few events of their own, then are closed; never block.
        QTimer closer;
        QWidget* seen = nullptr;
        int ticks = 0;
        QObject::connect(&closer, &QTimer::timeout, [&] {
            QWidget* top = QApplication::activePopupWidget();
            if (!top)
                top = QApplication::activeModalWidget();
            if (!top) {
                seen = nullptr;
                return;
            }
            if (top != seen) {
                seen = top;
                ticks = 0;
            }
            if (++ticks < 3)
                return;
            if (auto* d = qobject_cast<QDialog*>(top))
                d->reject();
            else
                top->close();
        });
        closer.start(25);

        const QStringList examples = ProjectFile::exampleNames();
        Monkey monkey(w, seed, dir.path());
        QElapsedTimer clock;
        clock.start();
        const long perExample =
            seconds > 0 ? 400 : std::max(1L, static_cast<long>(events / examples.size()));
        for (int round = 0;; ++round) {
            const QString name = examples[round % examples.size()];
            QVERIFY2(w.openFile("example:" + name, true), qPrintable(name));
            for (long i = 0; i < perExample; ++i) {
                QString failure;
                QVERIFY2(monkey.step(&failure),
                         qPrintable(QStringLiteral("seed %1, event %2 (%3): %4")
                                        .arg(seed)
                                        .arg(monkey.events())
                                        .arg(name, failure)));
            }
            const bool done = seconds > 0 ? clock.elapsed() >= seconds * 1000
                                          : monkey.events() >= events;
            if (done)
                break;
        }
        closer.stop();
        const double s = clock.elapsed() / 1000.0;
        qInfo("monkey seed %llu: %ld events in %.1f s (%.0f events/s), %ld save/open round "
              "trips, 0 crashes",
              static_cast<unsigned long long>(seed), monkey.events(), s, monkey.events() / s,
              monkey.roundTrips());
        QVERIFY(seconds > 0 || monkey.events() >= events);
    }

private slots:
    void initTestCase() {
        QStandardPaths::setTestModeEnabled(true);
        QApplication::setQuitOnLastWindowClosed(false);
    }

    void monkey() {
        const quint64 seed = qEnvironmentVariableIsEmpty("ISOLAB_MONKEY_SEED")
                                 ? 13
                                 : qEnvironmentVariable("ISOLAB_MONKEY_SEED").toULongLong();
        const long events = qEnvironmentVariableIsEmpty("ISOLAB_MONKEY_EVENTS")
                                ? 1500
                                : qEnvironmentVariable("ISOLAB_MONKEY_EVENTS").toLong();
        const double seconds = qEnvironmentVariable("ISOLAB_MONKEY_SECONDS").toDouble();
        run(seed, events, seconds);
    }
};

QTEST_MAIN(TestMonkey)
#include "test_monkey.moc"
