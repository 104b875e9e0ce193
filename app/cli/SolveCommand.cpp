// isolab solve FILE --param PATH --target-fn F [--bracket X,Y] [--json] → {"value": …}
#include "cli/CliSupport.h"
#include "cli/Commands.h"

#include "analysis/Studies.hpp"

namespace isolab::cli {

QList<OptionSpec> solveOptions() {
    return {{"--param", "PATH", "the parameter's JSON path, e.g. added[0].stiffness", true},
         {"--target-fn", "F", "the natural frequency wanted at the operating point, Hz", true},
         {"--bracket", "X,Y", "search between X and Y (default: value/10 … value·10)"},
         {"--json", "", "print {\"value\": …} as JSON"}};
}

int runSolve(const QStringList& args, Io& io) {
    const Options opt("solve", args, solveOptions());
    const QString param = opt.required("--param");
    const double target = opt.requiredNumber("--target-fn");
    if (!(target > 0))
        throw usageError("--target-fn: must be positive");
    std::optional<std::pair<double, double>> bracket;
    if (opt.has("--bracket")) {
        const auto b = opt.numberList("--bracket");
        if (b.size() != 2 || !(b[0] != b[1]))
            throw usageError("--bracket: expected two different numbers X,Y");
        bracket = std::pair{b[0], b[1]};
    }
    const ProjectDocument doc = loadProject(opt.file(), io);
    const SolveResult r = solveForFn(doc.design, param.toStdString(), target, bracket);
    const QString reason = QString::fromStdString(r.reason);
    if (opt.has("--json")) {
        QJsonObject o{{"status", statusString(r.ok ? Status::Ok : Status::Failed)},
                      {"param", param},
                      {"value", r.ok ? num(r.value) : QJsonValue(QJsonValue::Null)},
                      {"fn_hz", r.ok ? num(r.fnHz) : QJsonValue(QJsonValue::Null)}};
        if (!r.ok)
            o.insert("reason", reason);
        io.out << jsonText(o);
    } else if (r.ok) {
        io.out << param << " = " << cell(r.value, 10) << " (fn = " << cell(r.fnHz, 6) << " Hz)\n";
    }
    if (!r.ok) {
        io.err << "isolab solve: " << opt.file() << ": " << reason << "\n";
        return AnalysisFailed;
    }
    return Ok;
}

} // namespace isolab::cli
