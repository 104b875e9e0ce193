#include "cli/ToleranceLines.h"

#include "JsonWriter.h"
#include "cli/CliSupport.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QTextStream>

#include <cmath>

namespace isolab::cli {
namespace {

void optionalNumber(json::ObjectWriter& w, const std::string& key, const std::optional<double>& v) {
    w.key(key);
    if (v)
        json::appendNumber(w.out(), *v);
    else
        w.out() += "null";
}

void boolean(json::ObjectWriter& w, const std::string& key, bool v) {
    w.key(key);
    w.out() += v ? "true" : "false";
}

/// A whole number kept exactly by a double (|v| ≤ 2^53).
std::optional<std::int64_t> wholeNumber(const QJsonValue& v) {
    if (!v.isDouble())
        return std::nullopt;
    const double d = v.toDouble();
    if (!(std::abs(d) <= 9007199254740992.0) || d != std::floor(d))
        return std::nullopt;
    return static_cast<std::int64_t>(d);
}

std::optional<double> optionalNumber(const QJsonObject& o, const QString& key,
                                     const QString& where) {
    const QJsonValue v = o.value(key);
    if (v.isUndefined() || v.isNull())
        return std::nullopt;
    if (!v.isDouble())
        throw usageError(QStringLiteral("%1: %2 must be a number or null").arg(where, key));
    return v.toDouble();
}

QJsonValue statsJson(const FigureStats& f) {
    return QJsonObject{{"count", double(f.count)}, {"mean", num(f.mean)}, {"std", num(f.std)},
                       {"p5", num(f.p5)},          {"p50", num(f.p50)},   {"p95", num(f.p95)}};
}

} // namespace

ToleranceHeader toleranceHeader(const Design& design, const ToleranceOptions& options,
                                const QString& file) {
    ToleranceHeader h;
    h.samples = options.samples;
    h.seed = options.seed;
    h.shardIndex = options.shardIndex;
    h.shardCount = options.shardCount;
    for (const auto& p : options.vary)
        h.vary.append({QString::fromStdString(p.path),
                       QString::fromStdString(distributionText(p.distribution))});
    h.metrics << "fn_hz";
    if (options.metrics.harmonicBalance)
        h.metrics << "peak_t"
                  << "jump_down_hz";
    if (options.metrics.seat && design.excitation.random)
        h.metrics << "seat_percent";
    h.file = file;
    return h;
}

QByteArray headerLine(const ToleranceHeader& h) {
    QByteArray out;
    json::ObjectWriter w(out);
    w.number("isolab_tolerance", 1);
    w.number("samples", double(h.samples));
    w.number("seed", double(h.seed));
    w.key("shard");
    out += "[" + QByteArray::number(h.shardIndex) + ", " + QByteArray::number(h.shardCount) + "]";
    w.key("vary");
    out += '[';
    for (qsizetype k = 0; k < h.vary.size(); ++k) {
        if (k)
            out += ", ";
        json::ObjectWriter v(out);
        v.string("path", h.vary[k].first.toStdString());
        v.string("dist", h.vary[k].second.toStdString());
        v.close();
    }
    out += ']';
    w.key("metrics");
    json::appendValue(out, QJsonArray::fromStringList(h.metrics));
    w.string("file", h.file.toStdString());
    w.close();
    return out;
}

QByteArray sampleLine(const ToleranceHeader& h, const ToleranceSample& s) {
    QByteArray out;
    json::ObjectWriter w(out);
    w.number("i", double(s.index));
    w.key("values");
    {
        json::ObjectWriter v(out);
        for (qsizetype k = 0; k < h.vary.size() && k < qsizetype(s.values.size()); ++k)
            v.number(h.vary[k].first.toStdString(), s.values[std::size_t(k)]);
        v.close();
    }
    boolean(w, "built", s.built);
    boolean(w, "stable", s.stable);
    optionalNumber(w, "fn_hz", s.fnHz);
    if (h.metrics.contains("peak_t"))
        optionalNumber(w, "peak_t", s.peakT);
    if (h.metrics.contains("jump_down_hz"))
        optionalNumber(w, "jump_down_hz", s.jumpDownHz);
    if (h.metrics.contains("seat_percent"))
        optionalNumber(w, "seat_percent", s.seatPercent);
    if (!s.reason.empty())
        w.string("reason", s.reason);
    w.close();
    return out;
}

ToleranceLine parseToleranceLine(const QByteArray& line, const QString& where,
                                 const ToleranceHeader* header) {
    QJsonParseError err;
    const QJsonDocument doc = QJsonDocument::fromJson(line, &err);
    if (err.error != QJsonParseError::NoError || !doc.isObject())
        throw usageError(QStringLiteral("%1: not a JSON object (%2)")
                             .arg(where, err.error != QJsonParseError::NoError
                                             ? err.errorString()
                                             : QStringLiteral("another JSON value")));
    const QJsonObject o = doc.object();
    ToleranceLine r;
    if (o.contains("isolab_tolerance")) {
        ToleranceHeader h;
        const std::int64_t samples = wholeNumber(o.value("samples")).value_or(0);
        const std::int64_t seed = wholeNumber(o.value("seed")).value_or(-1);
        const QJsonArray shard = o.value("shard").toArray();
        std::int64_t k = -1, n = 0;
        if (shard.size() == 2) {
            k = wholeNumber(shard[0]).value_or(-1);
            n = wholeNumber(shard[1]).value_or(0);
        }
        if (samples < 1 || seed < 0 || n < 1 || k < 0 || k >= n || !o.value("vary").isArray() ||
            !o.value("metrics").isArray())
            throw usageError(where + ": a header line needs samples >= 1, seed, shard [K, N], "
                                     "vary and metrics");
        h.samples = samples;
        h.seed = std::uint64_t(seed);
        h.shardIndex = k;
        h.shardCount = n;
        for (const QJsonValue v : o.value("vary").toArray())
            h.vary.append(
                {v.toObject().value("path").toString(), v.toObject().value("dist").toString()});
        for (const QJsonValue v : o.value("metrics").toArray())
            h.metrics << v.toString();
        h.file = o.value("file").toString();
        r.header = h;
        return r;
    }
    const auto i = wholeNumber(o.value("i"));
    if (!i || *i < 0)
        throw usageError(where + ": a sample line needs \"i\", a whole number >= 0");
    ToleranceSample s;
    s.index = *i;
    const QJsonObject values = o.value("values").toObject();
    if (header) {
        for (const auto& [path, dist] : header->vary) {
            if (!values.value(path).isDouble())
                throw usageError(where + ": the sample has no value of " + path);
            s.values.push_back(values.value(path).toDouble());
        }
    }
    if (!o.value("stable").isBool())
        throw usageError(where + ": \"stable\" must be true or false");
    s.stable = o.value("stable").toBool();
    s.built = o.value("built").toBool(true);
    s.fnHz = optionalNumber(o, "fn_hz", where);
    s.peakT = optionalNumber(o, "peak_t", where);
    s.jumpDownHz = optionalNumber(o, "jump_down_hz", where);
    s.seatPercent = optionalNumber(o, "seat_percent", where);
    s.reason = o.value("reason").toString().toStdString();
    r.sample = s;
    return r;
}

QJsonObject summaryJson(const ToleranceHeader& h, const ToleranceSummary& s) {
    QJsonArray vary, worst;
    for (const auto& [path, dist] : h.vary)
        vary.append(QJsonObject{{"path", path}, {"dist", dist}});
    for (auto i : s.worst)
        worst.append(double(i));
    QJsonObject o{{"status", statusString(Status::Ok)},
                  {"samples", double(h.samples)},
                  {"seed", double(h.seed)},
                  {"vary", vary},
                  {"count", double(s.count)},
                  {"stable_count", double(s.stableCount)},
                  {"failed_count", double(s.failedCount)},
                  {"stable_fraction", s.stableFraction},
                  {"fn_hz", statsJson(s.fnHz)},
                  {"peak_t", h.metrics.contains("peak_t") ? statsJson(s.peakT) : QJsonValue()},
                  {"worst", worst}};
    if (h.shardCount > 1)
        o.insert("shard", QStringLiteral("%1/%2").arg(h.shardIndex).arg(h.shardCount));
    return o;
}

QString summaryText(const ToleranceHeader& h, const ToleranceSummary& s) {
    QString text;
    QTextStream t(&text);
    t << s.count << " samples (seed " << h.seed << "), stable fraction "
      << cell(s.stableFraction, 4) << " (" << s.stableCount << " stable";
    if (s.failedCount)
        t << ", " << s.failedCount << " could not be built";
    t << ")\n\n";
    Table table({"figure", "stable n", "mean", "std", "p5", "p50", "p95"});
    table.add({"fn_hz", QString::number(s.fnHz.count), cell(s.fnHz.mean), cell(s.fnHz.std),
               cell(s.fnHz.p5), cell(s.fnHz.p50), cell(s.fnHz.p95)});
    if (h.metrics.contains("peak_t"))
        table.add({"peak_t", QString::number(s.peakT.count), cell(s.peakT.mean), cell(s.peakT.std),
                   cell(s.peakT.p5), cell(s.peakT.p50), cell(s.peakT.p95)});
    t << table.text() << "\nworst samples:";
    for (auto i : s.worst)
        t << " " << i;
    t << "\n";
    return text;
}

} // namespace isolab::cli
