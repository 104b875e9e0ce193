// isolab optimize FILE --vary PATH=LO:HI [--vary …] --objective OBJ [--constraint C …] [--json]
#include "cli/CliSupport.h"
#include "cli/CliTable.h"
#include "cli/Commands.h"

#include "analysis/Optimize.hpp"
#include "model/ParamPath.hpp"

namespace isolab::cli {

QList<OptionSpec> optimizeOptions() {
    return {{"--vary", "PATH=LO:HI",
             "a parameter the search may change, by its JSON path, within LO … HI (SI); give it "
             "once per parameter",
             true, true},
            {"--objective", "OBJ",
             "what is minimised: fn (linear fn at the operating point, Hz), peak_t (peak "
             "transmissibility of the stable harmonic-balance branch), t_at:F (T at F Hz on the "
             "stable harmonic-balance branch, the larger where two stable points exist), seat "
             "(SEAT %, linear, needs excitation.random)",
             true},
            {"--constraint", "C",
             "stable (a stable operating point, not bistable), fn>=F, fn<=F (Hz), well_depth>=J, "
             "escape_amplitude>=M, qzs_band>=M (half-width), stroke<=M (largest response "
             "amplitude on the stable harmonic-balance branch), load:M1..M2:fn<=F (fn at most F "
             "for payload masses M1 … M2 kg, 11 masses, with the design's added_recenter); give "
             "it once per constraint. Every point also needs a stable operating point",
             false, true},
            {"--max-evaluations", "N", "evaluation budget of the whole search (default 400)"},
            {"--json", "", "print {status, values, objective, constraints, evaluations} as JSON"}};
}

namespace {

OptParameter parseVary(const QString& text) {
    const auto eq = text.lastIndexOf('=');
    const QString path = text.left(eq).trimmed();
    const QStringList bounds = text.mid(eq + 1).split(':');
    if (eq <= 0 || bounds.size() != 2)
        throw usageError(
            QStringLiteral("--vary: expected PATH=LO:HI, e.g. added[0].stiffness=1000:3000, got "
                           "\"%1\"")
                .arg(text));
    bool okLo = false, okHi = false;
    const double lo = bounds[0].toDouble(&okLo), hi = bounds[1].toDouble(&okHi);
    if (!okLo || !okHi || !std::isfinite(lo) || !std::isfinite(hi))
        throw usageError(QStringLiteral("--vary %1: LO and HI must be numbers, got \"%2\"")
                             .arg(path, text.mid(eq + 1)));
    if (!(lo < hi))
        throw usageError(
            QStringLiteral("--vary %1: LO must be below HI, got %2:%3").arg(path).arg(lo).arg(hi));
    return {path.toStdString(), lo, hi};
}

QJsonValue constraintValueJson(const ConstraintSpec& c, const ConstraintValue& v) {
    if (c.kind == ConstraintKind::Stable)
        return v.note.empty() ? QJsonValue(QJsonValue::Null)
                              : QJsonValue(QString::fromStdString(v.note));
    return num(v.value);
}

} // namespace

int runOptimize(const QStringList& args, Io& io) {
    const Options opt("optimize", args, optimizeOptions());
    OptimizeProblem problem;
    for (const QString& v : opt.values("--vary"))
        problem.parameters.push_back(parseVary(v));
    try {
        problem.objective = parseObjective(opt.required("--objective").toStdString());
    } catch (const OptimizeSpecError& e) {
        throw usageError(QStringLiteral("--objective: %1").arg(e.what()));
    }
    for (const QString& c : opt.values("--constraint")) {
        try {
            problem.constraints.push_back(parseConstraint(c.toStdString()));
        } catch (const OptimizeSpecError& e) {
            throw usageError(QStringLiteral("--constraint: %1").arg(e.what()));
        }
    }
    if (opt.has("--max-evaluations")) {
        problem.maxEvaluations = opt.integer("--max-evaluations", 0);
        if (problem.maxEvaluations < 1 || problem.maxEvaluations > 1000000)
            throw usageError("--max-evaluations: must be between 1 and 1000000");
    }
    const ProjectDocument doc = loadProject(opt.file(), io);
    const Design& design = doc.design;
    try {
        checkProblem(design, problem);
    } catch (const DesignError& e) {
        throw usageError(QStringLiteral("--vary: %1").arg(e.what()));
    } catch (const OptimizeSpecError& e) {
        throw usageError(QString::fromUtf8(e.what()));
    }

    const OptimizeResult r = optimizeDesign(design, problem);
    const bool failed = r.values.empty();
    const QString reason = QString::fromStdString(r.reason);
    if (opt.has("--json")) {
        QJsonObject values;
        for (std::size_t i = 0; i < r.values.size(); ++i)
            values.insert(QString::fromStdString(problem.parameters[i].path), num(r.values[i]));
        QJsonArray constraints;
        for (std::size_t i = 0; i < r.atOptimum.constraints.size(); ++i) {
            const ConstraintValue& c = r.atOptimum.constraints[i];
            QJsonObject o{{"text", QString::fromStdString(c.text)},
                          {"value", constraintValueJson(problem.constraints[i], c)},
                          {"margin", num(c.margin)},
                          {"satisfied", c.satisfied}};
            if (!c.note.empty() && problem.constraints[i].kind != ConstraintKind::Stable)
                o.insert("note", QString::fromStdString(c.note));
            constraints.append(o);
        }
        QJsonObject top{{"status", statusString(r.status)},
                        {"objective_kind", QString::fromStdString(toText(problem.objective))},
                        {"values", values},
                        {"objective", num(r.atOptimum.objective)},
                        {"start_objective", num(r.atStart.objective)},
                        {"constraints", constraints},
                        {"evaluations", r.evaluations}};
        if (!r.reason.empty())
            top.insert("reason", reason);
        io.out << jsonText(top);
    } else if (!failed) {
        io.out << "status: " << statusLine(r.status, r.reason) << "\n"
               << "evaluations: " << r.evaluations << " (" << cell(r.seconds, 3) << " s)\n\n";
        Table params({"parameter", "start", "optimum", "low", "high"});
        QStringList units{""};
        for (std::size_t i = 0; i < problem.parameters.size(); ++i) {
            const auto& p = problem.parameters[i];
            const QString path = QString::fromStdString(p.path);
            const QString unit = parameterUnit(design, path);
            params.add({path + (unit.isEmpty() ? "" : " (" + unit + ")"),
                        cell(getParameter(design, p.path), 8), cell(r.values[i], 8), cell(p.lo),
                        cell(p.hi)});
        }
        io.out << params.text() << "\n";
        const QString objUnit = QString::fromStdString(objectiveUnit(problem.objective));
        io.out << "objective " << QString::fromStdString(toText(problem.objective)) << ": "
               << cell(r.atOptimum.objective, 8) << (objUnit.isEmpty() ? "" : " " + objUnit)
               << " (start: " << cell(r.atStart.objective, 8) << ")\n";
        if (!problem.constraints.empty()) {
            Table t({"constraint", "value", "margin", "unit", "satisfied"});
            for (std::size_t i = 0; i < r.atOptimum.constraints.size(); ++i) {
                const ConstraintValue& c = r.atOptimum.constraints[i];
                const ConstraintSpec& spec = problem.constraints[i];
                const bool stable = spec.kind == ConstraintKind::Stable;
                t.add({QString::fromStdString(c.text),
                       stable ? QString::fromStdString(c.note) : cell(c.value, 8),
                       stable ? QStringLiteral("—") : cell(c.margin, 4),
                       QString::fromStdString(constraintUnit(spec, design.payload.coordinate)),
                       c.satisfied ? "yes" : "no"});
            }
            io.out << "\n" << t.text();
        }
    }
    if (r.status == Status::NotConverged)
        io.err << "warning: " << statusLine(r.status, r.reason) << "\n";
    if (failed || r.status == Status::Infeasible || r.status == Status::Cancelled) {
        io.err << "isolab optimize: " << opt.file() << ": " << statusLine(r.status, r.reason)
               << "\n";
        return AnalysisFailed;
    }
    return Ok;
}

} // namespace isolab::cli
