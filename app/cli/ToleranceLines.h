#pragma once
// The JSON-lines file of `isolab tolerance --out` and what `isolab merge` reads back:
//   line 1, the header: {"isolab_tolerance": 1, "samples": N, "seed": S, "shard": [K, N],
//                        "vary": [{"path": P, "dist": D}, …], "metrics": [...], "file": F}
//   then one line per sample: {"i": …, "values": {P: v, …}, "built": …, "stable": …,
//                        "fn_hz": …, "peak_t": …, "jump_down_hz": …, "seat_percent": …,
//                        "reason": …}
// Numbers are written shortest-round-trip (they read back as the same double), so a summary
// computed from the lines equals the one computed from the samples in memory, bit for bit.
#include "analysis/Tolerance.hpp"

#include <QByteArray>
#include <QJsonObject>
#include <QString>
#include <QStringList>

#include <cstdint>
#include <optional>
#include <vector>

namespace isolab::cli {

/// What every shard of one study has in common (and merge checks).
struct ToleranceHeader {
    std::int64_t samples = 0;
    std::uint64_t seed = 1;
    std::int64_t shardIndex = 0, shardCount = 1;
    QList<QPair<QString, QString>> vary; ///< path, distribution text, in --vary order
    QStringList metrics;                 ///< "fn_hz", "peak_t", "jump_down_hz", "seat_percent"
    QString file;                        ///< the project as given on the command line
    /// Same study (samples, seed, vary, metrics, file); the shard may differ.
    bool sameStudy(const ToleranceHeader& o) const {
        return samples == o.samples && seed == o.seed && vary == o.vary && metrics == o.metrics &&
               file == o.file;
    }
};

/// The header of a run with these options on this design.
ToleranceHeader toleranceHeader(const Design& design, const ToleranceOptions& options,
                                const QString& file);
QByteArray headerLine(const ToleranceHeader& h);
QByteArray sampleLine(const ToleranceHeader& h, const ToleranceSample& s);

/// A parsed line: the header or a sample (its values in the order of `header`'s vary when
/// given). Throws CliError (2) with `where` (file:line) for a line that is neither.
struct ToleranceLine {
    std::optional<ToleranceHeader> header;
    std::optional<ToleranceSample> sample;
};
ToleranceLine parseToleranceLine(const QByteArray& line, const QString& where,
                                 const ToleranceHeader* header = nullptr);

/// The summary JSON printed by `tolerance --json` and `merge --json` (the same for both).
QJsonObject summaryJson(const ToleranceHeader& h, const ToleranceSummary& s);
/// The summary as readable text.
QString summaryText(const ToleranceHeader& h, const ToleranceSummary& s);

} // namespace isolab::cli
