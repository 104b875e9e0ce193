// isolab frf FILE [--method linear|time|hb] [--direction up|down|both] [--harmonics H]
//                 [--frequencies …] [--json | --csv OUT]: transmissibility (SPEC §1.2–1.4).
#include "cli/CliSupport.h"
#include "cli/Commands.h"

#include "analysis/Dynamics.hpp"
#include "model/Model.hpp"

#include <cmath>
#include <map>

namespace isolab::cli {
namespace {

QJsonObject branchJson(const FrfBranch& b) {
    return {{"frequency_hz", numArray(b.frequencyHz)},
            {"transmissibility", numArray(b.transmissibility)},
            {"response_amplitude", numArray(b.responseAmplitude)}};
}

QJsonArray boolArray(const std::vector<bool>& v) {
    QJsonArray a;
    for (bool x : v)
        a.append(x);
    return a;
}

/// The harmonic-balance branch: arc-length order (frequency may go back), so no merging of
/// rows by frequency as for the other methods.
void hbText(const FrfResult& r, const Options& opt, Io& io) {
    const FrfBranch& b = r.up;
    if (opt.has("--csv")) {
        std::vector<std::vector<std::optional<double>>> out;
        for (std::size_t i = 0; i < b.frequencyHz.size(); ++i)
            out.push_back({b.frequencyHz[i], b.transmissibility[i], b.responseAmplitude[i],
                           b.stable[i] ? 1.0 : 0.0});
        writeCsv(opt.value("--csv"),
                 {"frequency_hz", "transmissibility", "response_amplitude", "stable"}, out, io);
        return;
    }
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
    Table t({"frequency_hz", "transmissibility", "response_amplitude", "stability"});
    for (std::size_t i = 0; i < b.frequencyHz.size(); ++i)
        t.add({cell(b.frequencyHz[i]), cell(b.transmissibility[i]), cell(b.responseAmplitude[i]),
               b.stable[i] ? QString("stable") : QString("UNSTABLE")});
    io.out << t.text();
}

} // namespace

QList<OptionSpec> frfOptions() {
    return QList<OptionSpec>{{"--method", "linear|time|hb",
          "linear: closed form at the operating point (default); time: stepped sine; hb: "
          "harmonic balance"},
         {"--direction", "up|down|both", "sweep direction of the time method (default both)"},
         {"--harmonics", "H",
          "harmonics of the hb method (default 7); hb follows the branch connected to the "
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
    const double harmonics = opt.number("--harmonics", 7);
    if (!(harmonics >= 1 && harmonics <= 64) || harmonics != std::floor(harmonics))
        throw usageError("--harmonics: expected a whole number from 1 to 64");
    fo.harmonics = static_cast<int>(harmonics);

    const ProjectDocument doc = loadProject(opt.file(), io);
    const Model model = Model::build(doc.design);
    const StaticResult st = analyzeStatics(model);
    const FrfResult r = computeFrf(model, st, fo);
    const bool ok = r.status == Status::Ok || r.status == Status::Unbounded; // unbounded: a result too
    const bool twoBranches = r.hasUp && r.hasDown;
    const FrfSummary& s = r.summary;

    if (opt.has("--json")) {
        QJsonObject o;
        o.insert("status", statusString(r.status));
        if (!r.reason.empty())
            o.insert("reason", QString::fromStdString(r.reason));
        o.insert("method", toString(r.method));
        if (fo.method == FrfMethod::Time) {
            if (r.hasUp)
                o.insert("up", branchJson(r.up));
            if (r.hasDown)
                o.insert("down", branchJson(r.down));
        } else {
            const FrfBranch& b = r.hasUp ? r.up : r.down;
            o.insert("frequency_hz", numArray(b.frequencyHz));
            o.insert("transmissibility", numArray(b.transmissibility));
            o.insert("response_amplitude", numArray(b.responseAmplitude));
        }
        if (fo.method == FrfMethod::HarmonicBalance) {
            o.insert("stable", boolArray(r.up.stable));
            QJsonArray folds;
            for (const FrfFold& f : r.folds)
                folds.append(QJsonObject{{"frequency_hz", num(f.frequencyHz)},
                                         {"transmissibility", num(f.transmissibility)},
                                         {"kind", f.jumpDown ? "jump_down" : "jump_up"}});
            o.insert("folds", folds);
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
    } else if (fo.method == FrfMethod::HarmonicBalance) {
        hbText(r, opt, io);
    } else {
        // Rows by frequency; a time sweep up and down shares the grid.
        std::map<double, std::pair<std::optional<double>, std::optional<double>>> rows;
        if (r.hasUp)
            for (std::size_t i = 0; i < r.up.frequencyHz.size(); ++i)
                rows[r.up.frequencyHz[i]].first = r.up.transmissibility[i];
        if (r.hasDown)
            for (std::size_t i = 0; i < r.down.frequencyHz.size(); ++i)
                rows[r.down.frequencyHz[i]].second = r.down.transmissibility[i];
        const bool onlyDown = !r.hasUp && r.hasDown;
        if (opt.has("--csv")) {
            std::vector<std::vector<std::optional<double>>> out;
            for (const auto& [f, t] : rows) {
                if (twoBranches)
                    out.push_back({f, t.first, t.second});
                else
                    out.push_back({f, onlyDown ? t.second : t.first});
            }
            writeCsv(opt.value("--csv"),
                     twoBranches ? QStringList{"frequency_hz", "transmissibility_up",
                                               "transmissibility_down"}
                                 : QStringList{"frequency_hz", "transmissibility"},
                     out, io);
        } else {
            io.out << "method: " << toString(r.method) << ", status: "
                   << statusString(r.status)
                   << (r.reason.empty() ? QString() : " (" + QString::fromStdString(r.reason) + ")")
                   << "\n";
            io.out << "peak: T = " << cell(s.peakTransmissibility) << " at "
                   << cell(s.peakFrequencyHz) << " Hz\n"
                   << "isolation from: " << cell(s.isolationOnsetHz) << " Hz\n"
                   << "jump up: " << cell(s.jumpUpHz) << " Hz, jump down: " << cell(s.jumpDownHz)
                   << " Hz\n\n";
            Table t(twoBranches ? QStringList{"frequency_hz", "T_up", "T_down"}
                                : QStringList{"frequency_hz", "transmissibility"});
            for (const auto& [f, v] : rows) {
                if (twoBranches)
                    t.add({cell(f), cell(v.first), cell(v.second)});
                else
                    t.add({cell(f), cell(onlyDown ? v.second : v.first)});
            }
            io.out << t.text();
        }
    }
    if (!ok) {
        io.err << "isolab frf: " << opt.file() << ": " << statusLine(r.status, r.reason) << "\n";
        return AnalysisFailed;
    }
    return Ok;
}

} // namespace isolab::cli
