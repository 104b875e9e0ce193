#include "cli/Cli.h"

#include "cli/AxisCommand.h"
#include "cli/CliSupport.h"
#include "cli/Commands.h"
#include "cli/ReportCommand.h"
#include "model/Design.hpp"

#include <QFileInfo>

#include <exception>

namespace isolab::cli {

const QList<Command>& commands() {
    static const QList<Command> table = {
        {"analyze", "FILE", analyzeOptions,
         "statics, stability, natural frequency, fn vs amplitude", runAnalyze},
        {"frf", "FILE", frfOptions, "transmissibility (base motion or force) and stroke", runFrf},
        {"free", "FILE", freeOptions, "free response from an initial displacement", runFree},
        {"sweep", "FILE", sweepOptions, "fn, stability (and peak T) against one parameter",
         runSweep},
        {"solve", "FILE", solveOptions,
         "the parameter value that gives a target natural frequency", runSolve},
        {"load-sensitivity", "FILE", loadSensitivityOptions,
         "fn against payload mass, for each re-centring mode", runLoadSensitivity},
        {"optimize", "FILE", optimizeOptions,
         "the parameter values that minimise an objective subject to constraints", runOptimize},
        {"report", "FILE", reportOptions, "vector PDF design report", runReportCommand},
        {"comfort", "FILE", comfortOptions,
         "ride comfort (ISO 2631-1 a_w, SEAT, VDV) and VC criteria under random excitation",
         runComfort},
        {"tolerance", "FILE", toleranceOptions,
         "Monte Carlo over manufacturing tolerances: stable fraction, fn and peak T spread",
         runTolerance},
        {"merge", "F1.jsonl F2.jsonl …", mergeOptions,
         "combine the --out files of tolerance shards into one summary", runMerge},
        {"validate", "FILE", validateOptions, "check a project file; prints ok or every problem",
         runValidate},
        {"examples", "", examplesOptions, "list the bundled examples", runExamples},
        {"elements", "[TYPE]", elementsOptions, "element types: potentials, parameters, units",
         runElements},
    };
    return table;
}

QString synopsis(const Command& c) {
    QStringList words;
    if (!c.operands.isEmpty())
        words << c.operands;
    const QList<OptionSpec> specs = c.options();
    auto usage = [](const OptionSpec& o) {
        return o.valueName.isEmpty() ? o.name : o.name + " " + o.valueName;
    };
    for (qsizetype i = 0; i < specs.size(); ++i) {
        const OptionSpec& o = specs[i];
        if (o.required) {
            words << usage(o);
            if (o.repeatable)
                words << "[" + o.name + " …]";
        } else if (o.name == "--json" && i + 1 < specs.size() && specs[i + 1].name == "--csv") {
            words << "[" + usage(o) + " | " + usage(specs[i + 1]) + "]"; // exclusive outputs
            ++i;
        } else {
            words << "[" + usage(o) + (o.repeatable ? " …]" : "]");
        }
    }
    return words.join(' ');
}

bool isHeadless(const QStringList& args) {
    if (args.size() < 2)
        return false;
    const QString& a = args[1];
    if (a == "--version" || a == "-v" || a == "--help" || a == "-h")
        return true;
    for (const auto& c : commands())
        if (c.name == a)
            return true;
    return false;
}

GuiArgs parseGuiArgs(const QStringList& args) {
    GuiArgs g;
    // Qt's own options that take a value (QGuiApplication/QApplication consume them).
    static const QStringList qtValueOptions = {"-platform", "-platformpluginpath", "-platformtheme",
                                               "-plugin", "-qwindowgeometry", "-qwindowtitle",
                                               "-qwindowicon", "-style", "-stylesheet",
                                               "-display", "-geometry", "-session"};
    QStringList words;
    for (int i = 1; i < args.size(); ++i) {
        const QString& a = args[i];
        if (a == QLatin1String("--screenshot")) {
            if (i + 1 >= args.size()) {
                g.error = QStringLiteral("isolab: --screenshot needs a file name (see isolab --help)");
                return g;
            }
            g.screenshot = args[++i];
        } else if (qtValueOptions.contains(a)) {
            ++i;
        } else if (!a.startsWith(QLatin1Char('-'))) {
            words << a;
        }
    }
    if (words.isEmpty())
        return g;
    const QString& first = words.front();
    const bool isDesign = first.startsWith(QLatin1String("example:")) || QFileInfo::exists(first);
    // A bare word (no folder, no extension) that names no file is a command, perhaps of a newer
    // version; so is any word that does not name a design when more words follow it.
    const bool looksLikePath = first.contains(QLatin1Char('.')) || first.contains(QLatin1Char('/'));
    if (!isDesign && (!looksLikePath || words.size() > 1)) {
        g.error = QStringLiteral("isolab: unknown command \"%1\" (see isolab --help)").arg(first);
        return g;
    }
    if (words.size() > 1) {
        g.error = QStringLiteral("isolab: the window opens one FILE, got %1 (\"%2\" …)")
                      .arg(words.size())
                      .arg(words[1]);
        return g;
    }
    g.file = first;
    return g;
}

QString missingDisplayReason() {
#if defined(Q_OS_UNIX) && !defined(Q_OS_MACOS)
    const QByteArray platform = qgetenv("QT_QPA_PLATFORM");
    if (!platform.isEmpty() && !platform.startsWith("xcb") && !platform.startsWith("wayland"))
        return {}; // offscreen, vnc, eglfs…: no display server needed
    const bool x11 = !qEnvironmentVariableIsEmpty("DISPLAY");
    const bool wayland = !qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY");
    if ((platform.startsWith("xcb") && !x11) || (platform.startsWith("wayland") && !wayland) ||
        (!x11 && !wayland))
        return QStringLiteral("isolab: no display to open the window on (DISPLAY is not set); "
                              "the sub-commands run without one (see isolab --help)");
#endif
    return {};
}

QString versionText() { return QStringLiteral("isolab " ISOLAB_VERSION); }

QString helpText() {
    QString s;
    QTextStream t(&s);
    t << "Isolab " ISOLAB_VERSION " - design workbench for low-natural-frequency vibration "
         "isolators\n\n"
      << "usage:\n"
      << "  isolab [FILE]                 open the GUI (no FILE: the default example)\n";
    for (const auto& c : commands()) {
        t << "  isolab " << c.name;
        if (const QString args = synopsis(c); !args.isEmpty())
            t << " " << args;
        t << "\n      " << c.summary << "\n";
    }
    t << "  isolab --version | --help\n\n"
      << "FILE is a path or example:NAME for a bundled example. PATH names a parameter by its\n"
      << "JSON path, e.g. added[0].stiffness. Exit status: 0 ok, 1 the analysis could not\n"
      << "produce the result, 2 bad usage or bad input.\n";
    return s;
}

int run(const QStringList& args, Io& io) {
    const QString a = args.value(1);
    if (a == "--version" || a == "-v") {
        io.out << versionText() << "\n";
        return Ok;
    }
    if (a == "--help" || a == "-h") {
        io.out << helpText();
        return Ok;
    }
    for (const auto& c : commands()) {
        if (c.name != a)
            continue;
        // Every failure ends here as one line on stderr and the exit code of SPEC §3.
        std::function<int(const QStringList&, Io&)> guarded = [&](const QStringList& rest,
                                                                 Io& to) {
            return run(QStringList{args[0], a} + rest, to);
        };
        try {
            if (c.operands == "FILE") // --axis and multi-axis projects (AxisCommand.h)
                return runForAxes(c, args.mid(2), io, guarded);
            return c.run(args.mid(2), io);
        } catch (const HelpRequested& h) {
            io.out << h.text;
            return Ok;
        } catch (const CliError& e) {
            io.err << "isolab " << a << ": " << QString::fromUtf8(e.what()) << "\n";
            return e.code();
        } catch (const DesignError& e) {
            io.err << "isolab " << a << ": " << QString::fromUtf8(e.what()) << "\n";
            return BadInput;
        } catch (const std::exception& e) {
            io.err << "isolab " << a << ": " << QString::fromUtf8(e.what()) << "\n";
            return AnalysisFailed;
        }
    }
    io.err << "isolab: unknown command \"" << a << "\" (see isolab --help)\n";
    return BadInput;
}

} // namespace isolab::cli
