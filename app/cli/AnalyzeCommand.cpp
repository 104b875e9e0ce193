// isolab analyze FILE [--json] [--curves] [--amplitudes a1,a2,…]: the statics of SPEC §1.2.
#include "cli/CliTable.h"
#include "cli/Commands.h"

#include "analysis/Period.hpp"
#include "analysis/Statics.hpp"
#include "model/Model.hpp"

#include <cmath>

namespace isolab::cli {
namespace {

// The tables of analyze, each declared once for its JSON and its text table.
using CurveColumn = Column<std::size_t>;

/// A potential curve's samples (JSON: one array per column; text: every 50th row of the total).
std::vector<CurveColumn> curveColumns(const Curve& c, const CoordinateUnits& u) {
    return {CurveColumn("q", u.q, valueAt(c.q)), CurveColumn("U", "J", valueAt(c.U)),
            CurveColumn("F", u.force, valueAt(c.F)), CurveColumn("K", u.stiffness, valueAt(c.K))};
}

std::vector<Column<Equilibrium>> equilibriumColumns(const CoordinateUnits& u) {
    using C = Column<Equilibrium>;
    return {C("q", u.q, [](const Equilibrium& e) { return e.q; }),
            C("stiffness", u.stiffness, [](const Equilibrium& e) { return e.stiffness; }),
            C("stable", "", [](const Equilibrium& e) { return e.stable; }),
            C("neutral", "", [](const Equilibrium& e) { return e.neutral; }),
            C("reason", "", [](const Equilibrium& e) { return QString::fromStdString(e.reason); },
              Everywhere, "note")};
}

std::vector<Column<AmplitudePoint>> amplitudeColumns(const CoordinateUnits& u) {
    using C = Column<AmplitudePoint>;
    return {C("amplitude", u.q, [](const AmplitudePoint& p) { return p.amplitude; }),
            C("fn_hz", "Hz", [](const AmplitudePoint& p) {
                return Cell::number(p.escapes ? std::nullopt : std::optional(p.fnHz),
                                    QStringLiteral("— (escapes)"));
            })};
}

/// fn for reading: three decimals (1.000 Hz), "—" when not finite.
QString hz(double f) { return std::isfinite(f) ? QString::number(f, 'f', 3) : QStringLiteral("—"); }

Status statusOf(const StaticResult& s) {
    if (s.operatingPoint)
        return Status::Ok;
    for (const auto& e : s.equilibria)
        if (e.interval)
            return Status::Indifferent; // F = 0 over an interval: infinite period
    return Status::Unstable;
}

} // namespace

QList<OptionSpec> analyzeOptions() {
    return {{"--json", "", "print the results as JSON (keys explained in the manual)"},
                       {"--curves", "", "include U, F, K of original/added/total on the range"},
                       {"--amplitudes", "A1,A2,...",
                        "amplitudes (q units) for fn vs amplitude; default: a grid up to the "
                        "escape amplitude"}};
}

int runAnalyze(const QStringList& args, Io& io) {
    const Options opt("analyze", args, analyzeOptions());
    const ProjectDocument doc = loadProject(opt.file(), io);
    const Model model = Model::build(doc.design);
    const Curves curves = computeCurves(model);
    const StaticResult st = analyzeStatics(model, curves);

    FrequencyCurve fva;
    if (st.operatingPoint) {
        std::vector<double> amps = opt.numberList("--amplitudes");
        for (double a : amps)
            if (!(a > 0))
                throw usageError("--amplitudes: every amplitude must be positive");
        if (amps.empty())
            amps = defaultAmplitudes(model, st);
        fva = fnVsAmplitude(model, st, amps);
    }
    const CoordinateUnits units(doc.design.payload.coordinate);
    const QString status = statusString(statusOf(st));
    const QString reason = QString::fromStdString(st.operatingPointReason);

    if (opt.has("--json")) {
        QJsonObject o;
        o.insert("status", status);
        if (st.operatingPoint) {
            const auto& p = *st.operatingPoint;
            o.insert("operating_point", QJsonObject{{"q", num(p.q)},
                                                    {"stiffness", num(p.stiffness)},
                                                    {"inertia", num(p.inertia)},
                                                    {"fn_hz", num(p.fnHz)}});
        } else {
            o.insert("operating_point", QJsonValue::Null);
            o.insert("reason", reason);
        }
        o.insert("equilibria", jsonRows(equilibriumColumns(units), st.equilibria));
        o.insert("well", st.well ? QJsonValue(QJsonObject{
                                       {"depth_j", num(st.well->depthJ)},
                                       {"escape_amplitude", num(st.well->escapeAmplitude)}})
                                 : QJsonValue(QJsonValue::Null));
        o.insert("qzs_band", st.qzsBand
                                 ? QJsonValue(QJsonArray{num(st.qzsBand->lo), num(st.qzsBand->hi)})
                                 : QJsonValue(QJsonValue::Null));
        o.insert("taylor", st.taylor ? QJsonValue(QJsonObject{{"k1", num(st.taylor->k1)},
                                                              {"k2", num(st.taylor->k2)},
                                                              {"k3", num(st.taylor->k3)}})
                                     : QJsonValue(QJsonValue::Null));
        o.insert("fn_vs_amplitude", jsonRows(amplitudeColumns(units), fva.points));
        if (opt.has("--curves")) {
            QJsonObject c;
            for (const auto& [key, curve] : {std::pair{"original", &curves.original},
                                             std::pair{"added", &curves.added},
                                             std::pair{"total", &curves.total}})
                c.insert(key, jsonColumns(curveColumns(*curve, units), indices(curve->q.size())));
            o.insert("curves", c);
        }
        io.out << jsonText(o);
    } else {
        const Design& d = model.design();
        io.out << QString::fromStdString(d.title.empty() ? opt.file().toStdString() : d.title)
               << "\n\n";
        if (auto b = model.balanced())
            io.out << "balanced: " << QString::fromStdString(b->first) << " = "
                   << cell(b->second, 8) << "\n";
        if (st.operatingPoint) {
            const auto& p = *st.operatingPoint;
            io.out << "operating point: q = " << cell(p.q) << ", K = " << cell(p.stiffness)
                   << ", A = " << cell(p.inertia) << ", fn = " << hz(p.fnHz) << " Hz\n";
        } else {
            io.out << "operating point: — (" << reason << ")\n";
        }
        if (model.hasAdded()) {
            std::string why;
            const auto alone = originalAlone(doc.design, &why);
            io.out << "original system alone: fn = "
                   << (alone ? hz(alone->fnHz) + " Hz" : "— (" + QString::fromStdString(why) + ")")
                   << "\n";
        }
        io.out << "stability: " << toString(st.stability) << "\n";
        if (st.well)
            io.out << "well: depth " << cell(st.well->depthJ) << " J, escape amplitude "
                   << cell(st.well->escapeAmplitude) << "\n";
        io.out << "QZS band: "
               << (st.qzsBand ? "[" + cell(st.qzsBand->lo) + ", " + cell(st.qzsBand->hi) + "]"
                              : QStringLiteral("—"))
               << "\n";
        if (st.taylor)
            io.out << "Taylor: k1 = " << cell(st.taylor->k1) << ", k2 = " << cell(st.taylor->k2)
                   << ", k3 = " << cell(st.taylor->k3) << "\n";
        io.out << "\nequilibria:\n" << tableText(equilibriumColumns(units), st.equilibria);
        if (!fva.points.empty())
            io.out << "\nfn vs amplitude:\n" << tableText(amplitudeColumns(units), fva.points);
        if (opt.has("--curves")) {
            const Curve& c = curves.total;
            io.out << "\ncurves (q, U, F, K of the total):\n"
                   << tableText(curveColumns(c, units), indices(c.q.size(), c.q.size() / 50));
        }
    }
    if (!st.operatingPoint) {
        io.err << "isolab analyze: " << opt.file() << ": no stable operating point: " << reason
               << "\n";
        return AnalysisFailed;
    }
    return Ok;
}

} // namespace isolab::cli
