// Isolab: the GUI with no sub-command, the headless command line with one.
#include "MainWindow.h"
#include "cli/Cli.h"

#include <QApplication>
#include <QCoreApplication>

#include <cstdio>

int main(int argc, char** argv) {
    QStringList args;
    for (int i = 0; i < argc; ++i)
        args << QString::fromLocal8Bit(argv[i]);
    if (isolab::cli::isHeadless(args)) {
        // Headless: no QApplication, so no display or platform plugin is needed.
        QCoreApplication app(argc, argv);
        QCoreApplication::setApplicationName("isolab");
        QTextStream out(stdout), err(stderr);
        isolab::cli::Io io{out, err};
        return isolab::cli::run(args, io);
    }
    QApplication app(argc, argv);
    QApplication::setApplicationName("Isolab");
    QApplication::setOrganizationName("Isolab");
    QApplication::setApplicationVersion(ISOLAB_VERSION);
    isolab::MainWindow w;
    w.show();
    return app.exec();
}
