#pragma once
// The main window as most GUI tests start from it: shown at a size, waited for, an example
// open. One place for that sequence, so each test shows only what it checks.
#include "MainWindow.h"
#include "PotentialEditor.h"

#include <QCoreApplication>
#include <QStandardPaths>
#include <QtTest>
#include <qcustomplot.h>

namespace windowfixture {

/// The size the workbench tests use: every dock has room at it.
inline const QSize kWorkbench{1400, 900};

/// Resizes `w`, shows it, waits until it is exposed (or active, when `active`), then opens
/// `example`. False, with a warning naming the step, if a step fails: call it inside QVERIFY.
[[nodiscard]] inline bool showExample(isolab::MainWindow& w, QSize size = kWorkbench,
                                      const QString& example = QStringLiteral("example:driver-seat"),
                                      bool active = false) {
    w.resize(size);
    w.show();
    if (active) {
        w.activateWindow();
        if (!QTest::qWaitForWindowActive(&w)) {
            qWarning("the window did not become active");
            return false;
        }
    } else if (!QTest::qWaitForWindowExposed(&w)) {
        qWarning("the window was not exposed");
        return false;
    }
    if (!w.openFile(example, true)) {
        qWarning("could not open %s", qPrintable(example));
        return false;
    }
    return true;
}

/// Settings and standard paths of their own for test `app`: a test never reads or writes the
/// user's layout, recent files or autosaves.
inline void isolateSettings(const char* app) {
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName(QStringLiteral("IsolabTest"));
    QCoreApplication::setApplicationName(QString::fromLatin1(app));
}

/// Presses the left button on handle `i` of the potential editor, as a drag begins (after a
/// replot, so the handle's pixel is current). Returns the press point.
inline QPoint pressHandle(isolab::PotentialEditor* ed, int i = 0) {
    ed->plot()->replot();
    const QPoint p0 = ed->handlePixel(i).toPoint();
    QTest::mousePress(ed->plot(), Qt::LeftButton, Qt::NoModifier, p0);
    return p0;
}

} // namespace windowfixture
