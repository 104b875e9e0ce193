#include "cli/AxisCommand.h"

#include "analysis/AxisSummary.hpp"
#include "cli/CliSupport.h"
#include "model/DesignFields.hpp"

#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>
#include <optional>

namespace isolab::cli {
namespace {

QString q(std::string_view v) {
    return QString::fromUtf8(v.data(), qsizetype(v.size()));
}

/// The arguments with --axis taken out and axis prefixes taken off parameter paths.
struct AxisArgs {
    QStringList args;
    QString axis; ///< empty: every axis
};

/// `value` of --param or --vary (PATH or PATH=…) without its `axes.AXIS.` prefix; the axis in
/// `axis` (a usage error when two options name different axes).
QString stripAxis(const QString& option, const QString& value, QString& axis) {
    if (!value.startsWith("axes."))
        return value;
    const qsizetype eq = value.indexOf('=');
    const QString path = eq < 0 ? value : value.left(eq);
    AxisPath split;
    try {
        split = splitAxisPath(path.toStdString());
    } catch (const DesignError& e) {
        throw usageError(option + ": " + QString::fromUtf8(e.what()));
    }
    const QString name = q(toString(*split.axis));
    if (!axis.isEmpty() && axis != name)
        throw usageError(QStringLiteral("%1 %2 names axis %3, but axis %4 is already chosen: one "
                                        "axis at a time")
                             .arg(option, value, name, axis));
    axis = name;
    return QString::fromStdString(split.path) + (eq < 0 ? QString() : value.mid(eq));
}

AxisArgs extractAxis(const QStringList& in) {
    AxisArgs r;
    QString explicitAxis, pathAxis;
    bool hasExplicit = false;
    for (qsizetype i = 0; i < in.size(); ++i) {
        const QString& a = in[i];
        if (a == "--axis" || a.startsWith("--axis=")) {
            if (hasExplicit)
                throw usageError("--axis given twice");
            hasExplicit = true;
            if (a == "--axis") {
                if (i + 1 >= in.size())
                    throw usageError("--axis needs a value (z, x or y)");
                explicitAxis = in[++i];
            } else {
                explicitAxis = a.mid(7);
            }
            if (!axisFromString(explicitAxis.toStdString()))
                throw usageError("--axis: expected z, x or y, got \"" + explicitAxis + "\"");
            continue;
        }
        bool matched = false;
        for (const QString& opt : {QStringLiteral("--param"), QStringLiteral("--vary")}) {
            if (a == opt && i + 1 < in.size()) {
                r.args << a << stripAxis(opt, in[++i], pathAxis);
                matched = true;
            } else if (a.startsWith(opt + "=")) {
                r.args << opt + "=" + stripAxis(opt, a.mid(opt.size() + 1), pathAxis);
                matched = true;
            }
            if (matched)
                break;
        }
        if (!matched)
            r.args << a;
    }
    if (hasExplicit && !pathAxis.isEmpty() && pathAxis != explicitAxis)
        throw usageError(QStringLiteral("--axis %1, but the parameter path names axis %2")
                             .arg(explicitAxis, pathAxis));
    r.axis = hasExplicit ? explicitAxis : pathAxis;
    return r;
}

bool hasOption(const QStringList& args, const QString& name) {
    return std::any_of(args.begin(), args.end(),
                       [&](const QString& a) { return a == name || a.startsWith(name + "="); });
}

QJsonObject summaryJson(const AxisSummary& s) {
    QJsonObject o;
    o.insert("supported_mass_kg", num(s.supportedMassKg));
    o.insert("fn_hz", num(s.fnHz));
    o.insert("stability", QString::fromUtf8(toString(s.stability)));
    o.insert("stable", s.fnHz.has_value());
    if (!s.reason.empty())
        o.insert("reason", QString::fromStdString(s.reason));
    o.insert("peak_frequency_hz", num(s.peakFrequencyHz));
    o.insert("peak_transmissibility", num(s.peakTransmissibility));
    o.insert("isolation_onset_hz", num(s.isolationOnsetHz));
    o.insert("excitation_hz", num(s.excitationHz));
    o.insert("transmissibility_at_excitation", num(s.transmissibilityAtExcitation));
    return o;
}

QString summaryTable(const MultiAxisDesign& p, const std::vector<AxisSummary>& rows) {
    Table t({"axis", "orientation", "mass", "fn", "stability", "peak T", "at", "onset", "f_exc",
             "T(f_exc)"});
    t.setUnits({"", "", "kg", "Hz", "", "", "Hz", "Hz", "Hz", ""});
    for (const AxisSummary& s : rows) {
        const Design d = axisDesign(p, s.axis);
        t.add({q(toString(s.axis)), q(toString(d.payload.orientation)), cell(s.supportedMassKg),
               cell(s.fnHz, 4), QString::fromUtf8(toString(s.stability)),
               cell(s.peakTransmissibility, 4), cell(s.peakFrequencyHz, 4),
               cell(s.isolationOnsetHz, 4), cell(s.excitationHz, 4),
               cell(s.transmissibilityAtExcitation, 4)});
    }
    return t.text();
}

} // namespace

ProjectDocument selectAxis(ProjectDocument doc, const Io& io) {
    if (!doc.multiAxis) {
        if (!io.axis.isEmpty() && io.axis != q(toString(singleAxisName(doc.design))))
            throw usageError(QStringLiteral("--axis %1: the project has one axis, %2")
                                 .arg(io.axis, q(toString(singleAxisName(doc.design)))));
        return doc;
    }
    const std::vector<Axis> axes = axesOf(*doc.multiAxis);
    std::optional<Axis> chosen;
    if (!io.axis.isEmpty())
        chosen = axisFromString(io.axis.toStdString());
    else if (axes.size() == 1)
        chosen = axes.front();
    else
        throw AxesRequested{*doc.multiAxis};
    if (!chosen || !doc.multiAxis->axes.count(*chosen)) {
        QStringList names;
        for (Axis a : axes)
            names << q(toString(a));
        throw usageError(QStringLiteral("--axis %1: the project has no axis %1 (it has %2)")
                             .arg(io.axis, names.join(", ")));
    }
    doc.design = axisDesign(*doc.multiAxis, *chosen);
    doc.multiAxis.reset();
    return doc;
}

int runForAxes(const Command& c, const QStringList& args, Io& io,
               const std::function<int(const QStringList&, Io&)>& guarded) {
    const AxisArgs a = extractAxis(args);
    Io selected{io.out, io.err, a.axis.isEmpty() ? io.axis : a.axis, io.axisRun};
    std::optional<MultiAxisDesign> project;
    try {
        return c.run(a.args, selected);
    } catch (const AxesRequested& r) {
        project = r.project;
    }
    if (hasOption(a.args, "--csv"))
        throw usageError("--csv writes one axis at a time: add --axis z, x or y (the project "
                         "has several axes)");
    const bool json = hasOption(a.args, "--json");
    QJsonObject axesJson, summary;
    int code = Ok;
    for (Axis axis : axesOf(*project)) {
        const QString name = q(toString(axis));
        QString out, err;
        QTextStream os(&out), es(&err);
        Io one{os, es, name, true};
        const int axisCode = guarded(a.args, one);
        os.flush();
        es.flush();
        code = std::max(code, axisCode);
        for (const QString& line : err.split('\n', Qt::SkipEmptyParts))
            io.err << "axis " << name << ": " << line << "\n";
        if (json) {
            const QJsonDocument d = QJsonDocument::fromJson(out.toUtf8());
            axesJson.insert(
                name, d.isObject() ? d.object()
                                   : QJsonObject{{"status", "failed"}, {"reason", err.trimmed()}});
        } else {
            const Design d = axisDesign(*project, axis);
            io.out << "== axis " << name << " (" << q(toString(d.payload.orientation))
                   << ", carries " << cell(d.payload.mass) << " kg) ==\n\n"
                   << out << (out.endsWith("\n\n") || out.isEmpty() ? "" : "\n");
        }
    }
    const std::vector<AxisSummary> rows = summarizeProject(*project);
    if (json) {
        for (const AxisSummary& s : rows)
            summary.insert(q(toString(s.axis)), summaryJson(s));
        io.out << jsonText(QJsonObject{{"axes", axesJson}, {"summary", summary}});
    } else {
        io.out << "== 3-D summary (linear, at each axis's operating point; T(f_exc) at the "
                  "axis's excitation f_min) ==\n\n"
               << summaryTable(*project, rows);
    }
    return code;
}

OptionSpec axisOption() {
    return {"--axis", "z|x|y",
            "multi-axis project: this axis only (default: every axis, then a 3-D summary)"};
}

QString axisHelpNote() {
    return QStringLiteral(
        "\nA multi-axis project (3-D isolation) runs every axis without --axis: --json prints\n"
        "{\"axes\": {AXIS: the result of that axis}, \"summary\": {AXIS: ...}}, the text one\n"
        "section per axis and a 3-D summary table. The summary is linear at each axis's\n"
        "operating point: fn, stability, peak T, isolation onset and T at the excitation\n"
        "frequency, taken as the axis's excitation f_min (the low end of the band it is\n"
        "excited in). A parameter PATH may name its axis: axes.x.added[0].stiffness.\n"
        "--csv needs --axis.\n");
}

} // namespace isolab::cli
