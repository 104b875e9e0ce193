// isolab comfort FILE [--weighting wk|wd] [--no-time] [--json | --csv OUT]: ride comfort
// (ISO 2631-1 weighted acceleration, SEAT, VDV) and vibration criteria under a random base
// excitation.
#include "cli/CliTable.h"
#include "cli/Commands.h"

#include "analysis/Comfort.hpp"
#include "model/Model.hpp"

#include <cmath>

namespace isolab::cli {
namespace {

QString q(const std::string& s) { return QString::fromStdString(s); }

QJsonValue className(const std::optional<int>& c) {
    return c ? QJsonValue(q(vcClassNames()[std::size_t(*c)])) : QJsonValue(QJsonValue::Null);
}

QJsonObject timeJson(const ComfortTime& t) {
    QJsonObject o{{"status", statusString(t.status)},
                  {"payload_weighted_rms", num(t.escaped ? NAN : t.payloadWeightedRms)},
                  {"base_weighted_rms", num(t.escaped ? NAN : t.baseWeightedRms)},
                  {"seat_percent", num(t.escaped ? NAN : t.seatPercent)},
                  {"vdv", num(t.escaped ? NAN : t.vdv)},
                  {"crest_factor", num(t.escaped ? NAN : t.crestFactor)},
                  {"stroke_max", num(t.strokeMax)},
                  {"escaped", t.escaped},
                  {"duration", num(t.duration)},
                  {"sample_rate_hz", num(t.sampleRate)}};
    if (!t.reason.empty())
        o.insert("reason", q(t.reason));
    return o;
}

using Index = Column<std::size_t>;

/// The spectra written by --csv: base and payload acceleration PSDs, weighted and not, and the
/// stroke's.
std::vector<Index> spectrumColumns(const ComfortSpectra& s) {
    const QString a = QStringLiteral("(m/s²)²/Hz");
    return {Index("frequency_hz", "Hz", valueAt(s.frequencyHz)), Index("base_psd", a, valueAt(s.base)),
            Index("payload_psd", a, valueAt(s.payload)),
            Index("base_weighted_psd", a, valueAt(s.baseWeighted)),
            Index("payload_weighted_psd", a, valueAt(s.payloadWeighted)),
            Index("stroke_psd", QStringLiteral("m²/Hz"), valueAt(s.stroke))};
}

/// The one-third-octave bands of the vibration criteria (JSON: one array per column).
std::vector<Index> vcColumns(const VcResult& vc) {
    return {Index("bands_hz", "Hz", valueAt(vc.bandsHz)),
            Index("payload_velocity_rms", "m/s", valueAt(vc.payloadVelocityRms)),
            Index("base_velocity_rms", "m/s", valueAt(vc.baseVelocityRms))};
}

} // namespace

QList<OptionSpec> comfortOptions() {
    return QList<OptionSpec>{{"--weighting", "wk|wd",
          "ISO 2631-1 frequency weighting (default: wk for a vertical payload, wd for a "
          "horizontal one)"},
         {"--no-time", "", "skip the time-domain run (VDV, crest factor, largest stroke)"}} +
            outputOptions("the figures (JSON: every figure, the time-domain run and the VC "
                          "bands; CSV: the base, payload, weighted and stroke PSDs)");
}

int runComfort(const QStringList& args, Io& io) {
    const Options opt("comfort", args, comfortOptions());
    opt.exclusive({"--json", "--csv"});
    const ProjectDocument doc = loadProject(opt.file(), io);
    Weighting weighting = defaultWeighting(doc.design);
    if (opt.has("--weighting"))
        weighting = choiceOption<Weighting>(opt, "--weighting", "",
                                            {{"wk", Weighting::Wk}, {"wd", Weighting::Wd}});
    const Model model = Model::build(doc.design);
    const StaticResult st = analyzeStatics(model);
    const ComfortResult r = computeComfort(model, st, weighting, !opt.has("--no-time"));
    if (r.status != Status::Ok) {
        if (opt.has("--json"))
            io.out << jsonText({{"status", statusString(r.status)}, {"reason", q(r.reason)}});
        throw analysisError(opt.file() + ": " + q(r.reason));
    }

    if (opt.has("--json")) {
        QJsonObject vc = jsonColumns(vcColumns(r.vc), indices(r.vc.bandsHz.size()));
        vc.insert("class", className(r.vc.payloadClass));
        vc.insert("base_class", className(r.vc.baseClass));
        QJsonObject o{{"status", statusString(r.time ? r.time->status : Status::Ok)},
                      {"weighting", toString(r.weighting)},
                      {"fn_hz", num(st.operatingPoint->fnHz)},
                      {"base_rms", num(r.baseRms)},
                      {"payload_rms", num(r.payloadRms)},
                      {"base_weighted_rms", num(r.baseWeightedRms)},
                      {"payload_weighted_rms", num(r.payloadWeightedRms)},
                      {"seat_percent", num(r.seatPercent)},
                      {"stroke_rms", num(r.strokeRms)},
                      {"time", r.time ? QJsonValue(timeJson(*r.time)) : QJsonValue()},
                      {"vc", vc}};
        if (r.time && !r.time->reason.empty())
            o.insert("reason", q(r.time->reason));
        io.out << jsonText(o);
    } else if (opt.has("--csv")) {
        writeCsvRows(opt.value("--csv"), spectrumColumns(r.spectra),
                     indices(r.spectra.frequencyHz.size()), io);
    } else {
        const QString w = r.weighting == Weighting::Wk ? "Wk" : "Wd";
        io.out << "natural frequency: " << cell(st.operatingPoint->fnHz, 4) << " Hz\n"
               << "weighting: " << w << " (ISO 2631-1)\n\n";
        Table t({"", "base", "payload"});
        t.add({"rms acceleration (m/s²)", cell(r.baseRms, 4), cell(r.payloadRms, 4)});
        t.add({"weighted rms a_w (m/s²)", cell(r.baseWeightedRms, 4),
               cell(r.payloadWeightedRms, 4)});
        if (r.time && !r.time->escaped)
            t.add({"a_w, time domain (m/s²)", cell(r.time->baseWeightedRms, 4),
                   cell(r.time->payloadWeightedRms, 4)});
        io.out << t.text() << "\n"
               << "SEAT: " << cell(r.seatPercent, 4) << " %";
        if (r.time && !r.time->escaped)
            io.out << " (time domain " << cell(r.time->seatPercent, 4) << " %)";
        io.out << "\nstroke rms: " << cell(r.strokeRms, 4) << " m\n";
        if (r.time) {
            const ComfortTime& tt = *r.time;
            if (!tt.escaped)
                io.out << "VDV: " << cell(tt.vdv, 4) << " m/s^1.75 over " << cell(tt.duration, 4)
                       << " s, crest factor " << cell(tt.crestFactor, 3) << "\n";
            io.out << "largest stroke: " << cell(tt.strokeMax, 4) << " m"
                   << (tt.escaped ? " (escaped: " + q(tt.reason) + ")" : QString()) << "\n";
        }
        const auto cls = [](const std::optional<int>& c) {
            return c ? q(vcClassNames()[std::size_t(*c)]) : QStringLiteral("none (worse than VC-A)");
        };
        io.out << "vibration criterion met: payload " << cls(r.vc.payloadClass) << ", floor "
               << cls(r.vc.baseClass) << "\n";
    }
    if (r.time && r.time->status != Status::Ok) {
        io.err << "isolab comfort: " << opt.file() << ": time domain "
               << statusLine(r.time->status, r.time->reason) << "\n";
        return AnalysisFailed;
    }
    return Ok;
}

} // namespace isolab::cli
