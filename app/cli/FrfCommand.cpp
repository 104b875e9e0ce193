// isolab frf FILE [--method linear|time|hb] [--direction up|down|both] [--harmonics H]
//                 [--frequencies …] [--json | --csv OUT]: transmissibility (SPEC §1.2–1.4).
#include "cli/CliTable.h"
#include "cli/Commands.h"

#include "analysis/Dynamics.hpp"
#include "model/Model.hpp"

#include <cmath>
#include <map>

namespace isolab::cli {
namespace {

/// One row of the transmissibility table: a branch point, or (a time sweep both ways) one
/// frequency with the up and the down sweep's value.
struct FrfRow {
    double frequencyHz = 0;
    std::optional<double> t, tDown, response;
    bool stable = true;
};

enum class FrfTable {
    OneBranch,   ///< linear, or a time sweep one way
    TwoBranches, ///< a time sweep up and down: CSV and table only (JSON has "up" and "down")
    Harmonic,    ///< the harmonic-balance branch with each point's stability
};

/// The columns of the transmissibility, declared once for JSON (one array per column), CSV and
/// the text table.
std::vector<Column<FrfRow>> frfColumns(FrfTable kind, const CoordinateUnits& u) {
    using C = Column<FrfRow>;
    std::vector<C> c{C("frequency_hz", "Hz", [](const FrfRow& r) { return r.frequencyHz; })};
    if (kind == FrfTable::TwoBranches) {
        c.emplace_back("transmissibility_up", "", [](const FrfRow& r) { return r.t; },
                       InCsv | InTable);
        c.emplace_back("transmissibility_down", "", [](const FrfRow& r) { return r.tDown; },
                       InCsv | InTable);
        return c;
    }
    const bool hb = kind == FrfTable::Harmonic;
    c.emplace_back("transmissibility", "", [](const FrfRow& r) { return r.t; });
    // Every branch's JSON has the response; CSV and table only for hb, where the response tells
    // the branches of a fold apart.
    c.emplace_back("response_amplitude", u.q, [](const FrfRow& r) { return r.response; },
                   hb ? Everywhere : InJson);
    if (hb)
        c.emplace_back("stable", "", [](const FrfRow& r) {
            return Cell::flag(r.stable, QStringLiteral("stable"), QStringLiteral("UNSTABLE"));
        });
    return c;
}

/// The points of a branch in its own order (hb: arc length, so frequency may go back).
std::vector<FrfRow> branchRows(const FrfBranch& b) {
    std::vector<FrfRow> rows;
    for (std::size_t i = 0; i < b.frequencyHz.size(); ++i) {
        FrfRow r;
        r.frequencyHz = b.frequencyHz[i];
        if (i < b.transmissibility.size())
            r.t = b.transmissibility[i];
        if (i < b.responseAmplitude.size())
            r.response = b.responseAmplitude[i];
        r.stable = i >= b.stable.size() || b.stable[i];
        rows.push_back(r);
    }
    return rows;
}

/// Linear and time results by frequency: a time sweep up and down shares the grid. `t` holds
/// the one branch there is (or the up sweep), `tDown` the down sweep.
std::vector<FrfRow> rowsByFrequency(const FrfResult& r) {
    std::map<double, FrfRow> rows;
    if (r.hasUp)
        for (const FrfRow& p : branchRows(r.up))
            rows[p.frequencyHz].t = p.t;
    if (r.hasDown)
        for (const FrfRow& p : branchRows(r.down)) {
            FrfRow& row = rows[p.frequencyHz];
            row.tDown = p.t;
            if (!r.hasUp)
                row.t = p.t;
        }
    std::vector<FrfRow> out;
    for (auto& [f, row] : rows) {
        row.frequencyHz = f;
        out.push_back(row);
    }
    return out;
}

std::vector<Column<FrfFold>> foldColumns() {
    using C = Column<FrfFold>;
    return {C("frequency_hz", "Hz", [](const FrfFold& f) { return f.frequencyHz; }),
            C("transmissibility", "", [](const FrfFold& f) { return f.transmissibility; }),
            C("kind", "", [](const FrfFold& f) {
                return QString::fromLatin1(f.jumpDown ? "jump_down" : "jump_up");
            })};
}

/// The harmonic-balance summary before its table.
void hbSummary(const FrfResult& r, Io& io) {
    const FrfSummary& s = r.summary;
    io.out << "method: hb (" << r.harmonics << " harmonics), status: "
           << statusString(r.status)
           << (r.reason.empty() ? QString() : " (" + QString::fromStdString(r.reason) + ")") << "\n";
    io.out << "peak (stable points): T = " << cell(s.peakTransmissibility) << " at "
           << cell(s.peakFrequencyHz) << " Hz\n"
           << "isolation from: " << cell(s.isolationOnsetHz) << " Hz\n"
           << "jump up: " << cell(s.jumpUpHz) << " Hz, jump down: " << cell(s.jumpDownHz)
           << " Hz\n"
           << "truncation: " << cell(r.truncation) << "\n";
    for (const FrfFold& f : r.folds)
        io.out << "fold (" << (f.jumpDown ? "jump down" : "jump up") << "): "
               << cell(f.frequencyHz) << " Hz, T = " << cell(f.transmissibility) << "\n";
    io.out << "\n";
}

} // namespace

QList<OptionSpec> frfOptions() {
    return QList<OptionSpec>{{"--method", "linear|time|hb",
          "linear: closed form at the operating point (default); time: stepped sine; hb: "
          "harmonic balance"},
         {"--direction", "up|down|both", "sweep direction of the time method (default both)"},
         {"--harmonics", "H",
          "harmonics of the hb method (default: the design's excitation.harmonics, 7 unless it says otherwise); hb follows the branch connected to the "
          "response at f_min: detached branches (isolas) are not searched for"},
         {"--frequencies", "F1,F2,...", "frequencies in Hz (default: the design's excitation grid)"},
         {"--amplitude", "Y", "base amplitude (default: excitation.amplitude of the design)"},
         {"--force", "F0", "force amplitude of a force excitation (default: excitation.force)"}} +
            outputOptions("the transmissibility");
}

int runFrf(const QStringList& args, Io& io) {
    const Options opt("frf", args, frfOptions());
    opt.exclusive({"--json", "--csv"});
    FrfOptions fo;
    fo.method = choiceOption<FrfMethod>(opt, "--method", "linear",
                                        {{"linear", FrfMethod::Linear},
                                         {"time", FrfMethod::Time},
                                         {"hb", FrfMethod::HarmonicBalance}});
    fo.direction = choiceOption<SweepDirection>(opt, "--direction", "both",
                                                {{"up", SweepDirection::Up},
                                                 {"down", SweepDirection::Down},
                                                 {"both", SweepDirection::Both}});
    fo.frequenciesHz = opt.numberList("--frequencies");
    for (double f : fo.frequenciesHz)
        if (!(f > 0))
            throw usageError("--frequencies: every frequency must be positive");
    fo.amplitude = opt.number("--amplitude", 0);
    if (fo.amplitude < 0)
        throw usageError("--amplitude: must be positive");
    fo.force = opt.number("--force", 0);
    if (fo.force < 0)
        throw usageError("--force: must be positive");
    const double harmonics = opt.number("--harmonics", 0); // 0: the design's (default 7)
    if (opt.has("--harmonics") &&
        (!(harmonics >= 1 && harmonics <= kMaxHarmonics) || harmonics != std::floor(harmonics)))
        throw usageError(QStringLiteral("--harmonics: expected a whole number from 1 to %1")
                             .arg(kMaxHarmonics));

    const ProjectDocument doc = loadProject(opt.file(), io);
    fo.harmonics = harmonics > 0 ? static_cast<int>(harmonics) : doc.design.excitation.harmonics;
    const Model model = Model::build(doc.design);
    const StaticResult st = analyzeStatics(model);
    const FrfResult r = computeFrf(model, st, fo);
    const bool ok = r.status == Status::Ok || r.status == Status::Unbounded; // unbounded: a result too
    const bool twoBranches = r.hasUp && r.hasDown;
    const bool hb = fo.method == FrfMethod::HarmonicBalance;
    const FrfSummary& s = r.summary;
    const CoordinateUnits units(doc.design.payload.coordinate);
    const auto oneBranch = frfColumns(hb ? FrfTable::Harmonic : FrfTable::OneBranch, units);

    if (opt.has("--json")) {
        QJsonObject o;
        o.insert("status", statusString(r.status));
        if (!r.reason.empty())
            o.insert("reason", QString::fromStdString(r.reason));
        o.insert("method", toString(r.method));
        if (fo.method == FrfMethod::Time) {
            if (r.hasUp)
                o.insert("up", jsonColumns(oneBranch, branchRows(r.up)));
            if (r.hasDown)
                o.insert("down", jsonColumns(oneBranch, branchRows(r.down)));
        } else {
            const QJsonObject b = jsonColumns(oneBranch, branchRows(r.hasUp ? r.up : r.down));
            for (auto it = b.begin(); it != b.end(); ++it)
                o.insert(it.key(), it.value());
        }
        if (hb) {
            o.insert("folds", jsonRows(foldColumns(), r.folds));
            o.insert("harmonics", r.harmonics);
            o.insert("truncation", num(r.truncation));
            if (!r.periodDoublingHz.empty())
                o.insert("period_doubling_hz", numArray(r.periodDoublingHz));
        }
        o.insert("peak_frequency_hz", num(s.peakFrequencyHz));
        o.insert("peak_transmissibility", num(s.peakTransmissibility));
        o.insert("isolation_onset_hz", num(s.isolationOnsetHz));
        o.insert("jump_up_hz", num(s.jumpUpHz));
        o.insert("jump_down_hz", num(s.jumpDownHz));
        io.out << jsonText(o);
    } else {
        // hb: the branch in arc-length order (no merging by frequency); otherwise by frequency.
        const auto columns =
            hb ? oneBranch
               : frfColumns(twoBranches ? FrfTable::TwoBranches : FrfTable::OneBranch, units);
        const std::vector<FrfRow> rows = hb ? branchRows(r.up) : rowsByFrequency(r);
        if (opt.has("--csv")) {
            writeCsvRows(opt.value("--csv"), columns, rows, io);
        } else {
            if (hb) {
                hbSummary(r, io);
            } else {
                io.out << "method: " << toString(r.method) << ", status: "
                       << statusString(r.status)
                       << (r.reason.empty() ? QString()
                                            : " (" + QString::fromStdString(r.reason) + ")")
                       << "\n";
                io.out << "peak: T = " << cell(s.peakTransmissibility) << " at "
                       << cell(s.peakFrequencyHz) << " Hz\n"
                       << "isolation from: " << cell(s.isolationOnsetHz) << " Hz\n"
                       << "jump up: " << cell(s.jumpUpHz) << " Hz, jump down: "
                       << cell(s.jumpDownHz) << " Hz\n\n";
            }
            io.out << tableText(columns, rows);
        }
    }
    if (!ok) {
        io.err << "isolab frf: " << opt.file() << ": " << statusLine(r.status, r.reason) << "\n";
        return AnalysisFailed;
    }
    return Ok;
}

} // namespace isolab::cli
