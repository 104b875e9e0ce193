// isolab load-sensitivity FILE --from M1 --to M2 --steps N [--json | --csv OUT]
#include "cli/CliTable.h"
#include "cli/Commands.h"

#include "analysis/Studies.hpp"

namespace isolab::cli {

QList<OptionSpec> loadSensitivityOptions() {
    return QList<OptionSpec>{{"--from", "M1", "smallest payload mass, kg", true},
                                        {"--to", "M2", "largest payload mass, kg", true},
                                        {"--steps", "N", "number of masses (at least 1)", true}} +
                          outputOptions("the table");
}

int runLoadSensitivity(const QStringList& args, Io& io) {
    const Options opt("load-sensitivity", args, loadSensitivityOptions());
    opt.exclusive({"--json", "--csv"});
    const double m1 = opt.requiredNumber("--from"), m2 = opt.requiredNumber("--to");
    if (!(m1 > 0) || !(m2 > 0))
        throw usageError("--from and --to: masses must be positive");
    const int steps = requiredSteps(opt, "load-sensitivity", 100000);
    const ProjectDocument doc = loadProject(opt.file(), io);
    const LoadSensitivity r = loadSensitivity(doc.design, m1, m2, steps);
    int good = 0;
    for (const auto& p : r.points)
        good += p.fnNone.has_value() || p.fnContinuous.has_value() || p.fnRatchet.has_value();

    using C = Column<LoadPoint>;
    const QString q = CoordinateUnits(doc.design.payload.coordinate).q;
    const std::vector<C> columns{
        C("mass_kg", "kg", [](const LoadPoint& p) { return p.mass; }),
        C("fn_none_hz", "Hz", [](const LoadPoint& p) { return p.fnNone; }),
        C("fn_continuous_hz", "Hz", [](const LoadPoint& p) { return p.fnContinuous; }),
        C("fn_ratchet_hz", "Hz", [](const LoadPoint& p) { return p.fnRatchet; }),
        C("q_none", q, [](const LoadPoint& p) { return p.qNone; }),
        C("q_continuous", q, [](const LoadPoint& p) { return p.qContinuous; }),
        C("q_ratchet", q, [](const LoadPoint& p) { return p.qRatchet; })};

    // Exit 1 (nothing stable) must not say "ok": a status and a reason, as SPEC §3 wants.
    const QString none = QStringLiteral("no payload mass in the range has a stable operating point");
    QJsonObject top{{"status", statusString(good == 0 && r.status == Status::Ok
                                                ? Status::NoStablePoint
                                                : r.status)},
                    {"ratchet_step", num(r.ratchetStep)}};
    if (good == 0)
        top.insert("reason", none);
    printRows(opt, io, columns, r.points, top, "points",
              "ratchet step: " + cell(r.ratchetStep) + "\n\n");
    if (good == 0) {
        io.err << "isolab load-sensitivity: " << opt.file() << ": " << none << "\n";
        return AnalysisFailed;
    }
    return Ok;
}

} // namespace isolab::cli
