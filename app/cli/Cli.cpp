#include "cli/Cli.h"

#include "cli/CliSupport.h"
#include "cli/Commands.h"
#include "cli/ReportCommand.h"
#include "model/Design.hpp"

#include <QFileInfo>

#include <exception>

namespace isolab::cli {

const QList<Command>& commands() {
    static const QList<Command> table = {
        {"analyze", "FILE [--json] [--curves] [--amplitudes a1,a2,...]",
         "statics, stability, natural frequency, fn vs amplitude", runAnalyze},
        {"frf", "FILE [--method linear|time|hb] [--direction up|down|both] "
                "[--frequencies f1,...] [--json | --csv OUT]",
         "base-excitation transmissibility", runFrf},
        {"free", "FILE [--initial Q0] [--duration S] [--json | --csv OUT]",
         "free response from an initial displacement", runFree},
        {"sweep", "FILE --param PATH --from X --to Y --steps N [--frf] [--json | --csv OUT]",
         "fn, stability (and peak T) against one parameter", runSweep},
        {"solve", "FILE --param PATH --target-fn F [--bracket X,Y] [--json]",
         "the parameter value that gives a target natural frequency", runSolve},
        {"load-sensitivity", "FILE --from M1 --to M2 --steps N [--json | --csv OUT]",
         "fn against payload mass, for each re-centring mode", runLoadSensitivity},
        {"report", "FILE -o REPORT.pdf", "vector PDF design report", runReportCommand},
        {"comfort", "FILE [--weighting wk|wd] [--no-time] [--json | --csv OUT]",
         "ride comfort (ISO 2631-1 a_w, SEAT, VDV) and VC criteria under random excitation",
         runComfort},
        {"validate", "FILE", "check a project file; prints ok or every problem", runValidate},
        {"examples", "", "list the bundled examples", runExamples},
        {"elements", "[TYPE] [--json]", "element types: potentials, parameters, units", runElements},
    };
    return table;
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
        if (!c.synopsis.isEmpty())
            t << " " << c.synopsis;
        t << "\n      " << c.summary;
        if (!c.run)
            t << "  [not built yet]";
        t << "\n";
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
        if (!c.run) {
            io.err << "isolab " << a << ": not built yet\n";
            return BadInput;
        }
        // Every failure ends here as one line on stderr and the exit code of SPEC §3.
        try {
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
