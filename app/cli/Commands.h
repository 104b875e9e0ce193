#pragma once
// The sub-commands of SPEC §3, one source file each (AnalyzeCommand.cpp, …). Cli.cpp lists
// them in its table; a new command = one new file + one line there.
#include "cli/Cli.h"

namespace isolab::cli {

int runAnalyze(const QStringList& args, Io& io);
int runFrf(const QStringList& args, Io& io);
int runFree(const QStringList& args, Io& io);
int runSweep(const QStringList& args, Io& io);
int runSolve(const QStringList& args, Io& io);
int runLoadSensitivity(const QStringList& args, Io& io);
int runValidate(const QStringList& args, Io& io);
int runExamples(const QStringList& args, Io& io);
int runElements(const QStringList& args, Io& io);
int runComfort(const QStringList& args, Io& io);
int runOptimize(const QStringList& args, Io& io);
int runTolerance(const QStringList& args, Io& io);
int runMerge(const QStringList& args, Io& io);

// The options each command declares (its --help and the synopsis of isolab --help).
QList<OptionSpec> analyzeOptions();
QList<OptionSpec> frfOptions();
QList<OptionSpec> freeOptions();
QList<OptionSpec> sweepOptions();
QList<OptionSpec> solveOptions();
QList<OptionSpec> loadSensitivityOptions();
QList<OptionSpec> validateOptions();
QList<OptionSpec> examplesOptions();
QList<OptionSpec> elementsOptions();
QList<OptionSpec> comfortOptions();
QList<OptionSpec> optimizeOptions();
QList<OptionSpec> toleranceOptions();
QList<OptionSpec> mergeOptions();

} // namespace isolab::cli
