#include "report/ReportOptimise.h"

#include "DesignText.h"
#include "cli/CliTable.h"
#include "model/ParamPath.hpp"

#include <cmath>

namespace isolab::report {
namespace {

QString g(double v, int digits = 6) {
    return std::isfinite(v) ? QString::number(v, 'g', digits) : QStringLiteral("—");
}
QString g(const std::optional<double>& v, int digits = 6) {
    return v ? g(*v, digits) : QStringLiteral("—");
}
QString esc(const std::string& s) {
    return QString::fromStdString(s).toHtmlEscaped();
}

QString row(const QString& a, const QString& b, const QString& c, const QString& d) {
    return QStringLiteral("<tr><td>%1</td><td class=\"num\">%2</td><td class=\"num\">%3</td>"
                          "<td class=\"num\">%4</td></tr>")
        .arg(a, b, c, d);
}

QString constraintCell(const ConstraintValue& c, const QString& unit) {
    if (c.text == "stable")
        return esc(c.note) + (c.satisfied ? QStringLiteral(" (met)") : QStringLiteral(" (missed)"));
    return QStringLiteral("%1 %2, margin %3%4")
        .arg(g(c.value), unit, g(c.margin, 3),
             c.satisfied ? QStringLiteral(" (met)") : QStringLiteral(" (missed)"));
}

} // namespace

HtmlTable optimisationTable(const ReportData& d, int section) {
    HtmlTable t;
    const OptimisationRun& run = *d.options.optimisation;
    const OptimizeProblem& p = run.problem;
    const OptimizeResult& r = run.result;
    QStringList constraints;
    for (const auto& c : p.constraints)
        constraints << esc(toText(c));
    t.before =
        QStringLiteral(
            "<h2>%1&nbsp;&nbsp;Optimisation</h2><p>Minimised <b>%2</b> over %3 parameter(s) "
            "within their bounds, subject to %4 (every point also needs a stable operating "
            "point). NLopt COBYLA from a space-filling set of starts, at most %5 "
            "evaluations. Result: <b>%6</b> after %7 evaluations (%8 s)%9.</p>")
            .arg(section)
            .arg(esc(toText(p.objective)))
            .arg(p.parameters.size())
            .arg(constraints.isEmpty() ? QStringLiteral("no constraint") : constraints.join(", "))
            .arg(p.maxEvaluations)
            .arg(QString::fromUtf8(statusText(r.status)))
            .arg(r.evaluations)
            .arg(g(r.seconds, 3))
            .arg(r.reason.empty() ? QString() : QStringLiteral(": ") + esc(r.reason));
    t.columns = QStringLiteral(
        "<tr><th width=\"34%\">Quantity</th><th class=\"num\" width=\"22%\">Bounds</th>"
        "<th class=\"num\" width=\"22%\">Start</th><th class=\"num\" width=\"22%\">Optimum</th>"
        "</tr>");
    for (std::size_t i = 0; i < p.parameters.size(); ++i) {
        const OptParameter& par = p.parameters[i];
        const QString path = QString::fromStdString(par.path);
        const QString unit = cli::parameterUnit(run.start, path);
        double start = std::nan("");
        try {
            start = getParameter(run.start, par.path);
        } catch (const DesignError&) {
        }
        t.rows << row(DesignText::parameterTitle(run.start, path).toHtmlEscaped() +
                          QStringLiteral(" (") + path.toHtmlEscaped() + ")" +
                          (unit.isEmpty() ? QString() : ", " + unit),
                      g(par.lo) + " … " + g(par.hi), g(start, 8),
                      i < r.values.size() ? g(r.values[i], 8) : QStringLiteral("—"));
    }
    const QString objUnit = QString::fromStdString(objectiveUnit(p.objective));
    t.rows << row(QStringLiteral("Objective ") + esc(toText(p.objective)) +
                      (objUnit.isEmpty() ? QString() : ", " + objUnit),
                  QString(), g(r.atStart.objective), g(r.atOptimum.objective));
    for (std::size_t i = 0; i < r.atOptimum.constraints.size() && i < p.constraints.size(); ++i) {
        const QString unit =
            QString::fromStdString(constraintUnit(p.constraints[i], run.start.payload.coordinate));
        t.rows << row(
            QStringLiteral("Constraint ") + esc(r.atOptimum.constraints[i].text), QString(),
            i < r.atStart.constraints.size() ? constraintCell(r.atStart.constraints[i], unit)
                                             : QString(),
            constraintCell(r.atOptimum.constraints[i], unit));
    }
    t.after = QStringLiteral("<p class=\"caption\">The margin is how far inside the limit the "
                             "value lies (negative: missed), in the constraint's unit.</p>");
    return t;
}

} // namespace isolab::report
