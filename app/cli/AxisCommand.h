#pragma once
// Multi-axis projects on the command line (SPEC §1.6, §3): every sub-command that reads FILE
// takes `--axis z|x|y`, and a parameter path may carry the axis (`axes.x.added[0].stiffness`).
// Without --axis a multi-axis project runs the command once per axis: `--json` prints
// {"axes": {AXIS: the command's own JSON}, "summary": {AXIS: …}}, the text one section per axis
// and the 3-D summary table. A one-axis project runs exactly as before.
#include "ProjectFile.h"
#include "cli/Cli.h"

#include <functional>

namespace isolab::cli {

/// Thrown by loadProject when a multi-axis project is given without --axis: the command is
/// run again for each axis (not a std::exception: no command's catch-all takes it).
struct AxesRequested {
    MultiAxisDesign project;
};

/// The project's document for the axis `io.axis` names (the effective one-DOF design of that
/// axis); a one-axis project as it is. Throws AxesRequested (several axes, no --axis) or a
/// usage error (the project has no such axis).
ProjectDocument selectAxis(ProjectDocument doc, const Io& io);

/// Runs one sub-command that reads FILE, per axis as the header says. `guarded` runs the
/// command with every failure turned into its message on `io.err` and the exit code.
int runForAxes(const Command& c, const QStringList& args, Io& io,
               const std::function<int(const QStringList&, Io&)>& guarded);

/// The --axis line of a command's --help and the note below the options.
OptionSpec axisOption();
QString axisHelpNote();

} // namespace isolab::cli
