#pragma once
// The headless command line (SPEC §3). A table of sub-commands; each lives in its own file
// under app/cli/ and registers itself in Cli.cpp's table.
#include <QStringList>
#include <QTextStream>

#include <functional>

namespace isolab::cli {

/// Exit codes of SPEC §3.
enum Exit { Ok = 0, AnalysisFailed = 1, BadInput = 2 };

struct Io {
    QTextStream& out;
    QTextStream& err;
    /// The axis of a multi-axis project the command analyses ("z", "x", "y"); empty: every
    /// axis (see AxisCommand.h).
    QString axis = {};
    /// A run for one axis of several: the project's warnings were printed already.
    bool axisRun = false;
};

/// One option of a sub-command, as parsed and as `--help` shows it.
struct OptionSpec {
    OptionSpec(QString name_, QString valueName_, QString help_, bool required_ = false,
               bool repeatable_ = false)
        : name(std::move(name_)), valueName(std::move(valueName_)), help(std::move(help_)),
          required(required_), repeatable(repeatable_) {}
    QString name;      ///< "--json"
    QString valueName; ///< "" for a flag, else e.g. "OUT"
    QString help;
    bool required = false; ///< the command cannot run without it
    bool repeatable = false; ///< may be given more than once (Options::values)
};

struct Command {
    QString name;
    QString operands; ///< positional arguments: "FILE", "[TYPE]" or ""
    std::function<QList<OptionSpec>()> options; ///< what the command accepts, in --help order
    QString summary;  ///< one line
    std::function<int(const QStringList& args, Io& io)> run;
};

/// The argument synopsis after the name, from the operands and the declared options: required
/// options bare, the others in brackets, --json and --csv as one choice.
QString synopsis(const Command& c);

/// Every sub-command, in the order `--help` lists them.
const QList<Command>& commands();

/// True when argv asks for a headless sub-command or --version/--help (no GUI, no display).
bool isHeadless(const QStringList& args);

/// Runs a headless invocation; args[0] is the program name.
int run(const QStringList& args, Io& io);

/// What a GUI invocation asks for: `isolab [--screenshot OUT.png] [FILE]`.
struct GuiArgs {
    QString screenshot;
    QString file;  ///< empty: the default example
    QString error; ///< not empty: bad usage (exit 2), the one-line message to print
};
/// Parses an invocation that isHeadless() did not claim. The first word that is not an option
/// must be a design (an existing file, `example:NAME`, or a path-like name for the GUI to
/// report): any other word is an unknown command, whatever follows it.
GuiArgs parseGuiArgs(const QStringList& args);

/// Why the GUI cannot start here (no display to connect to), or empty. Checked before the
/// QApplication is made, which would abort the process.
QString missingDisplayReason();

QString versionText();
QString helpText();

} // namespace isolab::cli
