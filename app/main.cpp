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
    QString screenshot, file;
    for (int i = 1; i < args.size(); ++i) {
        if (args[i] == QLatin1String("--screenshot") && i + 1 < args.size())
            screenshot = args[++i];
        else if (!args[i].startsWith(QLatin1String("--")))
            file = args[i];
    }
    // A bare word that is neither a file nor an example is a mistyped sub-command, not a design
    // to open in a window.
    if (!file.isEmpty() && !file.startsWith(QLatin1String("example:")) && !QFileInfo::exists(file) &&
        !file.contains('.') && !file.contains('/')) {
        QTextStream(stderr) << "isolab: unknown command \"" << file << "\" (see isolab --help)\n";
        return 2;
    }
    QApplication app(argc, argv);
    QApplication::setApplicationName("Isolab");
    QApplication::setOrganizationName("Isolab");
    QApplication::setApplicationVersion(ISOLAB_VERSION);
    QGuiApplication::setDesktopFileName(QStringLiteral("isolab"));
    QApplication::setWindowIcon(QIcon(QStringLiteral(":/icons/isolab.svg")));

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
