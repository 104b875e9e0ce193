// isolab merge F1.jsonl F2.jsonl … [--json]: the shards of one tolerance study → its summary.
// Duplicate samples must agree; samples the headers declare but no file holds are listed
// (exit 1) instead of a smaller summary.
#include "cli/CliSupport.h"
#include "cli/Commands.h"
#include "cli/ToleranceLines.h"

#include <QFile>
#include <QJsonDocument>

#include <map>
#include <set>

namespace isolab::cli {
namespace {

/// "3, 11, 19" for the missing samples; with the shards they belong to when every file
/// declares the same shard count.
QString missingText(const std::vector<std::int64_t>& missing, std::int64_t shardCount) {
    QStringList idx;
    std::set<std::int64_t> shards;
    for (auto i : missing) {
        idx << QString::number(i);
        shards.insert(i % shardCount);
    }
    QString s = idx.join(", ");
    if (shardCount > 1) {
        QStringList sh;
        for (auto k : shards)
            sh << QStringLiteral("%1/%2").arg(k).arg(shardCount);
        s += " (shard " + sh.join(", ") + ": re-run isolab tolerance with --shard " +
             sh.join(", ") + ")";
    }
    return s;
}

} // namespace

QList<OptionSpec> mergeOptions() {
    return {{"--json", "", "print the summary as JSON"}};
}

int runMerge(const QStringList& args, Io& io) {
    QStringList files;
    bool json = false;
    for (const QString& a : args) {
        if (a == "--help" || a == "-h")
            throw HelpRequested{commandHelp("merge", mergeOptions())};
        if (a == "--json")
            json = true;
        else if (a.startsWith("-") && a != "-")
            throw usageError(QStringLiteral("unknown option %1 (see isolab merge --help)").arg(a));
        else
            files << a;
    }
    if (files.isEmpty())
        throw usageError("missing F1.jsonl … (the --out files of isolab tolerance; see isolab "
                         "merge --help)");

    std::optional<ToleranceHeader> study;
    QString studyFile;
    bool sameShardCount = true;
    struct Seen {
        ToleranceSample sample;
        QString where;
    };
    std::map<std::int64_t, Seen> seen;
    std::vector<ToleranceSample> samples;
    for (const QString& path : files) {
        QFile f(path);
        if (!f.open(QIODevice::ReadOnly))
            throw usageError(QStringLiteral("%1: cannot read (%2)").arg(path, f.errorString()));
        std::optional<ToleranceHeader> header;
        int lineNo = 0;
        while (!f.atEnd()) {
            const QByteArray line = f.readLine().trimmed();
            ++lineNo;
            if (line.isEmpty())
                continue;
            const QString where = QStringLiteral("%1:%2").arg(path).arg(lineNo);
            if (!header && !QJsonDocument::fromJson(line).object().contains("isolab_tolerance"))
                throw usageError(path + ": no header line first (not written by isolab tolerance "
                                        "--out)");
            const ToleranceLine parsed =
                parseToleranceLine(line, where, header ? &*header : nullptr);
            if (parsed.header) {
                if (header)
                    throw usageError(where + ": a second header line");
                header = parsed.header;
                if (!study) {
                    study = header;
                    studyFile = path;
                } else if (!study->sameStudy(*header)) {
                    throw usageError(
                        QStringLiteral("%1 and %2 are not shards of one study (their "
                                       "samples, seed, --vary, figures or FILE differ)")
                            .arg(studyFile, path));
                }
                sameShardCount = sameShardCount && header->shardCount == study->shardCount;
                continue;
            }
            const ToleranceSample& s = *parsed.sample;
            if (s.index >= header->samples)
                throw usageError(QStringLiteral("%1: sample %2, but the study has %3 samples")
                                     .arg(where)
                                     .arg(s.index)
                                     .arg(header->samples));
            if (auto it = seen.find(s.index); it != seen.end()) {
                if (!(it->second.sample == s))
                    throw usageError(QStringLiteral("sample %1 differs between %2 and %3")
                                         .arg(s.index)
                                         .arg(it->second.where, where));
                continue; // the same sample twice (e.g. a shard run again): fine
            }
            seen.emplace(s.index, Seen{s, where});
            samples.push_back(s);
        }
        if (!header)
            throw usageError(path + ": empty (not written by isolab tolerance --out)");
    }

    std::vector<std::int64_t> missing;
    for (std::int64_t i = 0; i < study->samples; ++i)
        if (!seen.count(i))
            missing.push_back(i);
    if (!missing.empty()) {
        const QString text = missingText(missing, sameShardCount ? study->shardCount : 1);
        const QString reason = QStringLiteral("%1 of %2 samples are missing: %3")
                                   .arg(missing.size())
                                   .arg(study->samples)
                                   .arg(text);
        if (json) {
            QJsonArray m;
            for (auto i : missing)
                m.append(double(i));
            io.out << jsonText(QJsonObject{{"status", "incomplete"},
                                           {"reason", reason},
                                           {"samples", double(study->samples)},
                                           {"count", double(samples.size())},
                                           {"missing", m}});
        }
        io.err << "isolab merge: " << reason << "\n";
        return AnalysisFailed;
    }
    ToleranceHeader h = *study;
    h.shardIndex = 0;
    h.shardCount = 1; // the merged study is the unsharded one
    const ToleranceSummary summary = summarizeTolerance(std::move(samples));
    io.out << (json ? jsonText(summaryJson(h, summary)) : summaryText(h, summary));
    return Ok;
}

} // namespace isolab::cli
