#pragma once
// isolab report FILE -o REPORT.pdf [--points N] [--no-time]: the design report (SPEC §6).
//
// The report draws its plots with QCustomPlot widgets, which need a QApplication. main.cpp:
// for a headless invocation where needsGuiApplication(args) is true, call
// useOffscreenPlatform() and construct a QApplication instead of the QCoreApplication.
// Called with no application at all, runReportCommand creates an offscreen QApplication
// itself; with a plain QCoreApplication it fails with a message (exit 1).
#include "cli/Cli.h"

#include <QStringList>

namespace isolab::cli {

int runReportCommand(const QStringList& args, Io& io);
QList<OptionSpec> reportOptions();

/// True when the invocation (args[0] = program) is a sub-command that draws widgets: `report`.
bool needsGuiApplication(const QStringList& args);
/// Sets QT_QPA_PLATFORM=offscreen unless it is already set (no display needed).
void useOffscreenPlatform();

} // namespace isolab::cli
