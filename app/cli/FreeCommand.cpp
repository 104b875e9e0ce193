// isolab free FILE [--initial Q0] [--duration S] [--json | --csv OUT]: free response.
#include "cli/CliTable.h"
#include "cli/Commands.h"

#include "analysis/Dynamics.hpp"
#include "model/Model.hpp"

#include <algorithm>
#include <cmath>

namespace isolab::cli {

QList<OptionSpec> freeOptions() {
    return QList<OptionSpec>{{"--initial", "Q0",
          "initial displacement from the operating point (default: a quarter of the well's "
          "escape amplitude, at most a tenth of the range)"},
         {"--duration", "S", "seconds to simulate (default: about ten periods at the initial amplitude)"},
         {"--samples", "N", "number of samples (default 2000)"}} +
            outputOptions("t, q, v (JSON: also the period and log decrement)");
}

int runFree(const QStringList& args, Io& io) {
    const Options opt("free", args, freeOptions());
    opt.exclusive({"--json", "--csv"});
    const double duration = opt.number("--duration", 0);
    if (duration < 0)
        throw usageError("--duration: must not be negative");
    const int samples = opt.integer("--samples", 2000);
    if (samples < 2 || samples > 10000000)
        throw usageError("--samples: must be between 2 and 10000000");
    const ProjectDocument doc = loadProject(opt.file(), io);
    const Model model = Model::build(doc.design);
    const StaticResult st = analyzeStatics(model);
    double initial = 0;
    if (opt.has("--initial")) {
        initial = opt.number("--initial", 0);
    } else {
        const auto& d = model.design();
        initial = 0.1 * (d.range[1] - d.range[0]) / 2;
        if (st.well && st.well->escapeAmplitude > 0)
            initial = std::min(initial, 0.25 * st.well->escapeAmplitude);
    }
    const FreeResponse r = freeResponse(model, st, initial, duration, samples);
    // The time series, declared once: JSON arrays t, q, v; the CSV and table head time "t_s"
    // (as they always have: scripts read that header).
    using C = Column<std::size_t>;
    const CoordinateUnits u(model.design().payload.coordinate);
    const std::vector<C> columns{C("t", "s", valueAt(r.t), Everywhere, "t_s"), C("q", u.q, valueAt(r.q)),
                                 C("v", u.q + "/s", valueAt(r.v))};
    if (opt.has("--json")) {
        QJsonObject o = jsonColumns(columns, indices(r.t.size()));
        o.insert("status", statusString(r.status));
        o.insert("initial", num(initial));
        o.insert("period_s", num(r.periodS));
        o.insert("log_decrement", num(r.logDecrement));
        if (!r.reason.empty())
            o.insert("reason", QString::fromStdString(r.reason));
        io.out << jsonText(o);
    } else if (opt.has("--csv")) {
        writeCsvRows(opt.value("--csv"), columns, indices(r.t.size()), io);
    } else {
        io.out << "initial displacement: " << cell(initial) << "\n"
               << "status: " << statusString(r.status) << "\n"
               << "period: " << cell(r.periodS) << " s";
        if (r.periodS && *r.periodS > 0)
            io.out << " (" << cell(1.0 / *r.periodS, 4) << " Hz)";
        io.out << "\nlog decrement: " << cell(r.logDecrement) << "\n\n"
               << tableText(columns, indices(r.t.size(), r.t.size() / 40));
    }
    if (r.status != Status::Ok) {
        io.err << "isolab free: " << opt.file() << ": " << statusLine(r.status, r.reason) << "\n";
        return AnalysisFailed;
    }
    return Ok;
}

} // namespace isolab::cli
