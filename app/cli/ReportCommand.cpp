// isolab report FILE -o REPORT.pdf: computes everything of the report with the core engine
// (the time-domain sweeps are the GUI's timeFrf) and writes the vector PDF.
#include "cli/ReportCommand.h"

#include "cli/CliSupport.h"
#include "report/ReportWriter.h"

#include <QApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>

#include <atomic>
#include <memory>
#include <mutex>
#include <unistd.h>

namespace isolab::cli {

bool needsGuiApplication(const QStringList& args) {
    return args.value(1) == QLatin1String("report");
}

void useOffscreenPlatform() {
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    // A headless run (CI, ssh) often has no XDG_RUNTIME_DIR; Qt then picks a folder itself but
    // prints a warning on stderr, which would break the one-line error contract of the CLI.
    if (qEnvironmentVariableIsEmpty("XDG_RUNTIME_DIR")) {
        const QString dir = QDir::tempPath() + QStringLiteral("/runtime-isolab-%1").arg(getuid());
        QDir().mkpath(dir);
        QFile::setPermissions(dir, QFileDevice::ReadOwner | QFileDevice::WriteOwner |
                                       QFileDevice::ExeOwner);
        qputenv("XDG_RUNTIME_DIR", dir.toLocal8Bit());
    }
}

QList<OptionSpec> reportOptions() {
    return {{"-o", "REPORT.pdf", "the PDF to write (--output REPORT.pdf is the same)", true},
                       {"--points", "N",
                        "frequencies of the transmissibility grid (default: excitation.points "
                        "of the design)"},
                       {"--no-time", "", "skip the time-domain (stepped-sine) transmissibility"},
                       {"--timeout", "S",
                        "wall-clock limit of each time-domain sweep in seconds (default 300)"},
                       {"--quiet", "", "no progress on standard error"}};
}

int runReportCommand(const QStringList& args, Io& io) {
    // --output is another spelling of -o (one option: given both, it is given twice).
    QStringList spelled = args;
    for (QString& a : spelled)
        if (a == "--output" || a.startsWith("--output="))
            a.replace(0, 8, "-o");
    const Options opt("report", spelled, reportOptions());
    const QString out = opt.value("-o");
    if (out.isEmpty())
        throw usageError("-o: the PDF file name is empty");
    ReportOptions ro;
    ro.frfPoints = opt.integer("--points", 0);
    if (opt.has("--points") && (ro.frfPoints < 2 || ro.frfPoints > 100000))
        throw usageError("--points: must be between 2 and 100000");
    ro.timeDomain = !opt.has("--no-time");
    ro.maxWallSeconds = opt.number("--timeout", 300);
    if (!(ro.maxWallSeconds > 0))
        throw usageError("--timeout: must be positive");

    // A multi-axis project: every axis in one report, or the one --axis names.
    const ProjectDocument doc =
        io.axis.isEmpty() ? loadWholeProject(opt.file(), io) : loadProject(opt.file(), io);

    // The plots are widgets: they need a QApplication. Make one (offscreen) when there is no
    // application yet; a plain QCoreApplication cannot be upgraded.
    std::unique_ptr<QApplication> ownApp;
    if (!QCoreApplication::instance()) {
        useOffscreenPlatform();
        static int argc = 1;
        static char name[] = "isolab";
        static char* argv[] = {name, nullptr};
        ownApp = std::make_unique<QApplication>(argc, argv);
    } else if (!qobject_cast<QApplication*>(QCoreApplication::instance())) {
        throw analysisError("the report draws its plots and needs a QApplication: construct "
                            "QApplication (QT_QPA_PLATFORM=offscreen) for `isolab report`");
    }

    // Progress on a terminal only: one line, rewritten, at most every whole percent.
    Progress progress;
    std::mutex mutex;
    std::atomic<int> shown{-1};
    const bool tty = !opt.has("--quiet") && isatty(2);
    if (tty)
        progress.report = [&](double f) {
            const int pct = std::clamp(static_cast<int>(f * 100), 0, 100);
            if (pct <= shown.load())
                return;
            std::lock_guard lock(mutex);
            if (pct <= shown.load())
                return;
            shown = pct;
            io.err << "\risolab report: computing " << pct << " %" << Qt::flush;
        };
    QString error;
    int pages = 0;
    const bool ok = writeReport(doc, out, ro, &error, progress, &pages);
    if (tty && shown.load() >= 0)
        io.err << "\r\033[K" << Qt::flush;
    if (!ok)
        throw analysisError(QStringLiteral("%1: %2").arg(out, error));
    io.out << "wrote " << out << " (" << pages << (pages == 1 ? " page" : " pages") << ")\n";
    return Ok;
}

} // namespace isolab::cli
