// isolab load-sensitivity FILE --from M1 --to M2 --steps N [--json | --csv OUT]
#include "cli/CliSupport.h"
#include "cli/Commands.h"

#include "analysis/Studies.hpp"

namespace isolab::cli {

int runLoadSensitivity(const QStringList& args, Io& io) {
    const Options opt("load-sensitivity", args,
                      {{"--from", "M1", "smallest payload mass, kg"},
                       {"--to", "M2", "largest payload mass, kg"},
                       {"--steps", "N", "number of masses (at least 1)"},
                       {"--json", "", "print the table as JSON"},
                       {"--csv", "OUT", "write the table to OUT (- for standard output)"}});
    opt.exclusive({"--json", "--csv"});
    const double m1 = opt.requiredNumber("--from"), m2 = opt.requiredNumber("--to");
    if (!(m1 > 0) || !(m2 > 0))
        throw usageError("--from and --to: masses must be positive");
    if (!opt.has("--steps"))
        throw usageError("missing --steps (see isolab load-sensitivity --help)");
    const int steps = opt.integer("--steps", 0);
    if (steps < 1 || steps > 100000)
        throw usageError("--steps: must be between 1 and 100000");
    const ProjectDocument doc = loadProject(opt.file(), io);
    const LoadSensitivity r = loadSensitivity(doc.design, m1, m2, steps);
    int good = 0;
    for (const auto& p : r.points)
        good += p.fnNone.has_value() || p.fnContinuous.has_value() || p.fnRatchet.has_value();

    if (opt.has("--json")) {
        QJsonArray pts;
        for (const auto& p : r.points)
            pts.append(QJsonObject{{"mass", num(p.mass)},
                                   {"fn_none_hz", num(p.fnNone)},
                                   {"fn_continuous_hz", num(p.fnContinuous)},
                                   {"fn_ratchet_hz", num(p.fnRatchet)},
                                   {"q_none", num(p.qNone)},
                                   {"q_continuous", num(p.qContinuous)},
                                   {"q_ratchet", num(p.qRatchet)}});
        // Exit 1 (nothing stable) must not say "ok": a status and a reason, as SPEC §3 wants.
        QJsonObject o{{"status", good == 0 && r.status == "ok" ? QStringLiteral("no_stable_point")
                                                               : QString::fromStdString(r.status)},
                      {"ratchet_step", num(r.ratchetStep)},
                      {"points", pts}};
        if (good == 0)
            o.insert("reason", QStringLiteral("no payload mass in the range has a stable "
                                              "operating point"));
        io.out << jsonText(o);
    } else if (opt.has("--csv")) {
        std::vector<std::vector<std::optional<double>>> rows;
        for (const auto& p : r.points)
            rows.push_back({p.mass, p.fnNone, p.fnContinuous, p.fnRatchet, p.qNone, p.qContinuous,
                            p.qRatchet});
        writeCsv(opt.value("--csv"),
                 {"mass_kg", "fn_none_hz", "fn_continuous_hz", "fn_ratchet_hz", "q_none",
                  "q_continuous", "q_ratchet"},
                 rows, io);
    } else {
        io.out << "ratchet step: " << cell(r.ratchetStep) << "\n\n";
        Table t({"mass_kg", "fn_none", "fn_continuous", "fn_ratchet", "q_none", "q_continuous",
                 "q_ratchet"});
        for (const auto& p : r.points)
            t.add({cell(p.mass), cell(p.fnNone), cell(p.fnContinuous), cell(p.fnRatchet),
                   cell(p.qNone), cell(p.qContinuous), cell(p.qRatchet)});
        io.out << t.text();
    }
    if (good == 0) {
        io.err << "isolab load-sensitivity: " << opt.file()
               << ": no payload mass in the range has a stable operating point\n";
        return AnalysisFailed;
    }
    return Ok;
}

} // namespace isolab::cli
