// isolab sweep FILE --param PATH --from X --to Y --steps N [--frf] [--json | --csv OUT]
#include "cli/CliSupport.h"
#include "cli/Commands.h"

#include "analysis/Studies.hpp"

namespace isolab::cli {

int runSweep(const QStringList& args, Io& io) {
    const Options opt("sweep", args,
                      {{"--param", "PATH", "the parameter's JSON path, e.g. added[0].stiffness"},
                       {"--from", "X", "first value"},
                       {"--to", "Y", "last value"},
                       {"--steps", "N", "number of values (at least 1)"},
                       {"--frf", "", "also the peak of the linear transmissibility"},
                       {"--json", "", "print the sweep as JSON"},
                       {"--csv", "OUT", "write the sweep to OUT (- for standard output)"}});
    opt.exclusive({"--json", "--csv"});
    const QString param = opt.required("--param");
    const double from = opt.requiredNumber("--from"), to = opt.requiredNumber("--to");
    if (!opt.has("--steps"))
        throw usageError("missing --steps (see isolab sweep --help)");
    const int steps = opt.integer("--steps", 0);
    if (steps < 1 || steps > 1000000)
        throw usageError("--steps: must be between 1 and 1000000");
    const bool frf = opt.has("--frf");
    const ProjectDocument doc = loadProject(opt.file(), io);
    const SweepResult r = sweepParameter(doc.design, param.toStdString(), from, to, steps, frf);
    int good = 0;
    for (const auto& p : r.points)
        good += p.ok;

    auto fnOf = [](const SweepPoint& p) { return p.ok ? std::optional(p.fnHz) : std::nullopt; };
    if (opt.has("--json")) {
        QJsonArray pts;
        for (const auto& p : r.points) {
            QJsonObject j{{"value", num(p.value)},
                          {"ok", p.ok},
                          {"fn_hz", num(fnOf(p))},
                          {"stiffness", num(p.stiffness)},
                          {"stable", p.stable}};
            if (!p.reason.empty())
                j.insert("reason", QString::fromStdString(p.reason));
            if (frf) {
                j.insert("peak_frequency_hz", num(p.peakFrequencyHz));
                j.insert("peak_transmissibility", num(p.peakTransmissibility));
            }
            pts.append(j);
        }
        // Exit 1 (nothing stable) must not say "ok": a status and a reason, as SPEC §3 wants.
        QJsonObject o{{"status", good == 0 && r.status == "ok" ? QStringLiteral("no_stable_point")
                                                               : QString::fromStdString(r.status)},
                      {"param", param},
                      {"points", pts}};
        if (good == 0)
            o.insert("reason", "no value of " + param + " gives a stable operating point");
        io.out << jsonText(o);
    } else if (opt.has("--csv")) {
        std::vector<std::vector<std::optional<double>>> rows;
        for (const auto& p : r.points) {
            std::vector<std::optional<double>> row{p.value, fnOf(p), p.stiffness,
                                                   p.stable ? 1.0 : 0.0};
            if (frf) {
                row.push_back(p.peakFrequencyHz);
                row.push_back(p.peakTransmissibility);
            }
            rows.push_back(row);
        }
        QStringList header{param, "fn_hz", "stiffness", "stable"};
        if (frf)
            header << "peak_frequency_hz" << "peak_transmissibility";
        writeCsv(opt.value("--csv"), header, rows, io);
    } else {
        QStringList header{param, "fn_hz", "stiffness", "stable"};
        if (frf)
            header << "peak_hz" << "peak_T";
        header << "note";
        Table t(header);
        for (const auto& p : r.points) {
            QStringList row{cell(p.value), cell(fnOf(p)), cell(p.stiffness), p.stable ? "yes" : "no"};
            if (frf)
                row << cell(p.peakFrequencyHz) << cell(p.peakTransmissibility);
            row << QString::fromStdString(p.reason);
            t.add(row);
        }
        io.out << t.text();
    }
    if (good == 0) {
        io.err << "isolab sweep: " << opt.file() << ": no value of " << param
               << " gives a stable operating point\n";
        return AnalysisFailed;
    }
    return Ok;
}

} // namespace isolab::cli
