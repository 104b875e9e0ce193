// isolab sweep FILE --param PATH --from X --to Y --steps N [--frf] [--json | --csv OUT]
#include "cli/CliTable.h"
#include "cli/Commands.h"

#include "analysis/Studies.hpp"

namespace isolab::cli {

QList<OptionSpec> sweepOptions() {
    return QList<OptionSpec>{
                          {"--param", "PATH", "the parameter's JSON path, e.g. added[0].stiffness", true},
                          {"--from", "X", "first value", true},
                          {"--to", "Y", "last value", true},
                          {"--steps", "N", "number of values (at least 1)", true},
                          {"--frf", "", "also the peak of the linear transmissibility"}} +
                          outputOptions("the sweep");
}

int runSweep(const QStringList& args, Io& io) {
    const Options opt("sweep", args, sweepOptions());
    opt.exclusive({"--json", "--csv"});
    const QString param = opt.required("--param");
    const double from = opt.requiredNumber("--from"), to = opt.requiredNumber("--to");
    const int steps = requiredSteps(opt, "sweep", 1000000);
    const bool frf = opt.has("--frf");
    const ProjectDocument doc = loadProject(opt.file(), io);
    const SweepResult r = sweepParameter(doc.design, param.toStdString(), from, to, steps, frf);
    int good = 0;
    for (const auto& p : r.points)
        good += p.ok;

    // The value column is headed by the parameter's path in CSV and table, "value" in JSON
    // (where "param" names the path once).
    using C = Column<SweepPoint>;
    const CoordinateUnits u(doc.design.payload.coordinate);
    std::vector<C> columns{
        C("value", parameterUnit(doc.design, param), [](const SweepPoint& p) { return p.value; },
          Everywhere, param),
        C("ok", "", [](const SweepPoint& p) { return p.ok; }, InJson),
        C("fn_hz", "Hz",
          [](const SweepPoint& p) { return p.ok ? std::optional(p.fnHz) : std::nullopt; }),
        C("stiffness", u.stiffness, [](const SweepPoint& p) { return p.stiffness; }),
        C("stable", "", [](const SweepPoint& p) { return p.stable; })};
    if (frf) {
        columns.emplace_back("peak_frequency_hz", "Hz",
                             [](const SweepPoint& p) { return p.peakFrequencyHz; });
        columns.emplace_back("peak_transmissibility", "",
                             [](const SweepPoint& p) { return p.peakTransmissibility; });
    }
    columns.emplace_back(
        "reason", "", [](const SweepPoint& p) { return QString::fromStdString(p.reason); },
        InJson | InTable);

    // Exit 1 (nothing stable) must not say "ok": a status and a reason, as SPEC §3 wants.
    const QString none = "no value of " + param + " gives a stable operating point";
    QJsonObject top{{"status", statusString(good == 0 && r.status == Status::Ok
                                                ? Status::NoStablePoint
                                                : r.status)},
                    {"param", param}};
    if (good == 0)
        top.insert("reason", none);
    printRows(opt, io, columns, r.points, top);
    if (good == 0) {
        io.err << "isolab sweep: " << opt.file() << ": " << none << "\n";
        return AnalysisFailed;
    }
    return Ok;
}

} // namespace isolab::cli
