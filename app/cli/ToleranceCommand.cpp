// isolab tolerance FILE --vary PATH=DIST [--vary …] --samples N [--seed S] [--shard K/N]
//                  [--out F.jsonl] [--fn-only] [--threads N] [--json]        (SPEC §1.7)
#include "cli/CliSupport.h"
#include "cli/Commands.h"
#include "cli/ToleranceLines.h"

#include "analysis/Tolerance.hpp"

#include <QFile>
#include <QSaveFile>

namespace isolab::cli {
namespace {

/// The --vary values (the option may be repeated, which Options refuses), and the rest.
QStringList takeVary(const QStringList& args, QStringList& rest) {
    QStringList vary;
    for (int i = 0; i < args.size(); ++i) {
        if (args[i] == "--vary") {
            if (i + 1 >= args.size())
                throw usageError("--vary needs a value (PATH=DIST)");
            vary << args[++i];
        } else if (args[i].startsWith("--vary=")) {
            vary << args[i].mid(7);
        } else {
            rest << args[i];
        }
    }
    return vary;
}

ToleranceParameter parseVary(const QString& text) {
    const auto eq = text.indexOf('=');
    if (eq <= 0)
        throw usageError(QStringLiteral("--vary: expected PATH=DIST, e.g. "
                                        "added[0].stiffness=normal:3%, got \"%1\"")
                             .arg(text));
    ToleranceParameter p;
    p.path = text.left(eq).trimmed().toStdString();
    try {
        p.distribution = parseDistribution(text.mid(eq + 1).trimmed().toStdString(), p.path);
    } catch (const DesignError& e) {
        throw usageError("--vary " + QString::fromUtf8(e.what()));
    }
    return p;
}

std::pair<std::int64_t, std::int64_t> parseShard(const QString& text) {
    const QStringList parts = text.split('/');
    bool okK = false, okN = false;
    const qlonglong k = parts.size() == 2 ? parts[0].trimmed().toLongLong(&okK) : -1;
    const qlonglong n = parts.size() == 2 ? parts[1].trimmed().toLongLong(&okN) : -1;
    if (!okK || !okN || n < 1 || k < 0 || k >= n)
        throw usageError(
            QStringLiteral("--shard: expected K/N with 0 <= K < N (e.g. 0/4), got \"%1\"")
                .arg(text));
    return {k, n};
}

} // namespace

QList<OptionSpec> toleranceOptions() {
    return {
        {"--vary", "PATH=DIST",
         "a parameter by its JSON path and its distribution: normal:SD% (standard deviation "
         "relative to the design value), uniform:LO:HI (absolute) or uniform:±P% (also "
         "+-P%); repeat --vary for more parameters",
         true},
        {"--samples", "N", "samples of the whole study (sample i = 0 … N-1)", true},
        {"--seed", "S", "seed of the random stream (default 1): sample i depends only on S and i"},
        {"--shard", "K/N", "run only the samples i with i mod N = K (0 <= K < N)"},
        {"--out", "F.jsonl",
         "write a header line and one JSON line per sample to F.jsonl (- for standard output); "
         "isolab merge combines such files"},
        {"--fn-only", "", "skip the harmonic balance (no peak_t, jump_down_hz): much faster"},
        {"--threads", "N", "worker threads (default: every core); the numbers do not depend on it"},
        {"--json", "", "print the summary as JSON"}};
}

int runTolerance(const QStringList& args, Io& io) {
    if (args.contains("--help") || args.contains("-h"))
        throw HelpRequested{commandHelp("tolerance", toleranceOptions())};
    QStringList rest;
    const QStringList varyTexts = takeVary(args, rest);
    QList<OptionSpec> specs = toleranceOptions();
    specs.removeFirst(); // --vary is taken above
    const Options opt("tolerance", rest, specs);
    if (varyTexts.isEmpty())
        throw usageError("missing --vary (see isolab tolerance --help)");

    ToleranceOptions o;
    for (const QString& v : varyTexts)
        o.vary.push_back(parseVary(v));
    bool ok = false;
    o.samples = opt.required("--samples").trimmed().toLongLong(&ok);
    if (!ok || o.samples < 1 || o.samples > 100000000)
        throw usageError("--samples: expected a whole number from 1 to 100000000, got \"" +
                         opt.value("--samples") + "\"");
    if (opt.has("--seed")) {
        const qulonglong seed = opt.value("--seed").trimmed().toULongLong(&ok);
        if (!ok || seed > 9007199254740991ULL)
            throw usageError("--seed: expected a whole number from 0 to 9007199254740991, got \"" +
                             opt.value("--seed") + "\"");
        o.seed = seed;
    }
    if (opt.has("--shard"))
        std::tie(o.shardIndex, o.shardCount) = parseShard(opt.value("--shard"));
    o.metrics.harmonicBalance = !opt.has("--fn-only");
    o.threads = opt.integer("--threads", 0);
    if (o.threads < 0 || o.threads > 1024)
        throw usageError("--threads: expected a whole number from 1 to 1024");
    const QString out = opt.value("--out");
    if (out == "-" && opt.has("--json"))
        throw usageError("--out - and --json cannot be combined (both write to standard output)");

    const ProjectDocument doc = loadProject(opt.file(), io);
    validateTolerance(doc.design, o); // DesignError (exit 2) naming the path or option
    const ToleranceResult r = isolab::runTolerance(doc.design, o);
    const ToleranceHeader header = toleranceHeader(doc.design, o, opt.file());

    if (opt.has("--out")) {
        QByteArray bytes = headerLine(header) + '\n';
        for (const auto& s : r.samples)
            bytes += sampleLine(header, s) + '\n';
        if (out == "-") {
            io.out << QString::fromUtf8(bytes);
        } else {
            // Written whole or not at all: a shard that fails leaves no half file behind.
            QSaveFile f(out);
            if (!f.open(QIODevice::WriteOnly) || f.write(bytes) != bytes.size() || !f.commit())
                throw usageError(
                    QStringLiteral("%1: cannot write the samples (%2)").arg(out, f.errorString()));
        }
    }
    const ToleranceSummary summary = summarizeTolerance(r.samples);
    if (opt.has("--json"))
        io.out << jsonText(summaryJson(header, summary));
    else if (out != "-")
        io.out << summaryText(header, summary);
    return Ok;
}

} // namespace isolab::cli
