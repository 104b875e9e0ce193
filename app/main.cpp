// Isolab: the GUI with no sub-command, the headless command line with one.
#include "ExpensiveRunner.h"
#include "MainWindow.h"
#include "docks/AnalysisDocks.h"
#include "Project.h"
#include "ProjectFile.h"
#include "cli/Cli.h"
#include "cli/ReportCommand.h"

#include <QApplication>
#include <QCoreApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QMessageBox>
#include <QTimer>

#include <cstdlib>

namespace isolab {
void initResources();
}

int main(int argc, char** argv) {
    QStringList args;
    for (int i = 0; i < argc; ++i)
        args << QString::fromLocal8Bit(argv[i]);
    isolab::initResources();
    if (isolab::cli::needsGuiApplication(args)) {
        // The report draws the GUI's own plot widgets: a QApplication on the offscreen
        // platform, still no display needed.
        isolab::cli::useOffscreenPlatform();
        QApplication app(argc, argv);
        QCoreApplication::setApplicationName("isolab");
        QTextStream out(stdout), err(stderr);
        isolab::cli::Io io{out, err};
        return isolab::cli::run(args, io);
    }
    if (isolab::cli::isHeadless(args)) {
        // Headless: no QApplication, so no display or platform plugin is needed.
        QCoreApplication app(argc, argv);
        QCoreApplication::setApplicationName("isolab");
        QTextStream out(stdout), err(stderr);
        isolab::cli::Io io{out, err};
        return isolab::cli::run(args, io);
    }

    // GUI: isolab [FILE] or isolab --screenshot OUT.png [FILE]
    const isolab::cli::GuiArgs gui = isolab::cli::parseGuiArgs(args);
    if (!gui.error.isEmpty()) {
        QTextStream(stderr) << gui.error << "\n";
        return 2;
    }
    const QString screenshot = gui.screenshot, file = gui.file;
    if (!screenshot.isEmpty())
        isolab::cli::useOffscreenPlatform(); // a screenshot needs no display
    if (const QString why = isolab::cli::missingDisplayReason(); !why.isEmpty()) {
        QTextStream(stderr) << why << "\n";
        return 2;
    }
    // A display that is named but cannot be reached makes Qt's platform plugin fail with a fatal
    // message, which aborts: say so and exit 2 instead (bad environment, not a crash).
    static QtMessageHandler previousHandler = nullptr;
    previousHandler = qInstallMessageHandler(
        [](QtMsgType type, const QMessageLogContext& ctx, const QString& msg) {
            if (type == QtFatalMsg) {
                QTextStream(stderr) << "isolab: cannot open the window: " << msg.trimmed()
                                    << "\n";
                std::_Exit(2);
            }
            if (previousHandler)
                previousHandler(type, ctx, msg);
        });
    QApplication app(argc, argv);
    QApplication::setApplicationName("Isolab");
    QApplication::setOrganizationName("Isolab");
    QApplication::setApplicationVersion(ISOLAB_VERSION);
    QGuiApplication::setDesktopFileName(QStringLiteral("isolab"));
    QApplication::setWindowIcon(QIcon(QStringLiteral(":/icons/isolab.svg")));
    qInstallMessageHandler(previousHandler);

    isolab::MainWindow w(nullptr, screenshot.isEmpty() && file.isEmpty());
    const bool recovered = w.project()->isDirty();
    if (!recovered) {
        const QString target =
            file.isEmpty() ? QStringLiteral("example:") + isolab::ProjectFile::defaultExample() : file;
        if (!w.openFile(target, !screenshot.isEmpty()) && !screenshot.isEmpty()) {
            QTextStream(stderr) << "isolab: cannot open " << target << "\n";
            return 2;
        }
    }
    if (!screenshot.isEmpty()) {
        w.resize(1400, 900);
        w.show();
        // Let layouts settle and the analyses finish (the time-domain sweep runs in the
        // background), then grab the window; give up waiting after a minute.
        auto* poll = new QTimer(&w);
        QElapsedTimer waited;
        waited.start();
        QObject::connect(poll, &QTimer::timeout, &w, [&, poll] {
            const isolab::ExpensiveRunner* runner = w.analysisDocks()->expensiveRunner();
            if (waited.elapsed() < 500 || (runner->isBusy() && waited.elapsed() < 60000))
                return;
            poll->stop();
            QApplication::processEvents();
            const bool ok = w.grab().save(screenshot);
            QTextStream(ok ? stdout : stderr)
                << (ok ? "wrote " : "isolab: cannot write ") << screenshot << "\n";
            QApplication::exit(ok ? 0 : 2);
        });
        poll->start(100);
        return app.exec();
    }
    w.show();
    return app.exec();
}
