#include "report/ReportAxes.h"

#include "model/DesignFields.hpp"

#include <QLocale>

#include <cmath>

namespace isolab {
namespace {

QString q(std::string_view v) {
    return QString::fromUtf8(v.data(), qsizetype(v.size()));
}
QString esc(const std::string& s) {
    return QString::fromStdString(s).toHtmlEscaped();
}

/// A transmissibility: four significant digits, "—" when absent.
QString ratio(std::optional<double> v) {
    return v && std::isfinite(*v) ? QLocale::c().toString(*v, 'g', 4) : QStringLiteral("—");
}

QString massText(double kg) {
    return QLocale::c().toString(kg, 'g', 6) + QStringLiteral(" kg");
}

QString stackText(const MultiAxisDesign& p) {
    QStringList names;
    for (Axis a : p.stack)
        names << q(toString(a));
    return names.join(QStringLiteral(" &rarr; "));
}

} // namespace

MultiAxisReport computeMultiAxisReport(const MultiAxisDesign& project, const ReportOptions& options,
                                       const Progress& progress) {
    MultiAxisReport r;
    r.project = project;
    r.axes = axesOf(project);
    const double n = double(r.axes.size());
    for (std::size_t i = 0; i < r.axes.size(); ++i) {
        Progress part = progress;
        part.report = [&progress, i, n](double f) { progress((double(i) + f) / n); };
        r.data.push_back(computeReportData(axisDesign(project, r.axes[i]), options, part));
        if (r.data.back().cancelled) {
            r.cancelled = true;
            return r;
        }
    }
    r.summary = summarizeProject(project);
    return r;
}

namespace report {

QString multiAxisTitleBlock(const MultiAxisReport& r) {
    const MultiAxisDesign& p = r.project;
    QString h = QStringLiteral("<h1>%1</h1>")
                    .arg(p.title.empty() ? QStringLiteral("Untitled design") : esc(p.title));
    if (!p.description.empty())
        h += QStringLiteral("<p class=\"lead\">%1</p>").arg(esc(p.description));
    QStringList fns;
    for (const AxisSummary& s : r.summary)
        fns << QStringLiteral("%1 <span style=\"font-size:10.5pt; font-weight:bold\">%2</span>")
                   .arg(q(toString(s.axis)), s.fnHz ? fnHz(s.fnHz) : QStringLiteral("unstable"));
    h += QStringLiteral("<table width=\"100%\" style=\"margin-top:6px; margin-bottom:8px\"><tr>"
                        "<td class=\"headline\"><span style=\"font-size:10.5pt\">3-D isolation, "
                        "natural frequency per axis: %1</span></td></tr></table>")
             .arg(fns.join(QStringLiteral(" &middot; ")));
    const ReportData& first = r.data.front();
    const QString file = first.options.fileName.isEmpty() ? QStringLiteral("unsaved design")
                                                          : first.options.fileName.toHtmlEscaped();
    h += QStringLiteral("<p class=\"small\">File: %1 &middot; %2 axes, stack from the ground up: "
                        "%3 &middot; payload %4 &middot; gravity %5 m/s² &middot; %6</p>")
             .arg(file)
             .arg(r.axes.size())
             .arg(stackText(p), massText(p.payloadMass), QLocale::c().toString(p.gravity, 'g', 6),
                  QLocale::c().toString(first.date, QStringLiteral("yyyy-MM-dd HH:mm")));
    return h;
}

HtmlTable axesSummaryTable(const MultiAxisReport& r, int section) {
    HtmlTable t;
    t.before = QStringLiteral("<h2>%1&nbsp;&nbsp;3-D summary</h2><p>Every axis of the project side "
                              "by side; each has its own part of the report after this page.</p>")
                   .arg(section);
    t.columns = QStringLiteral(
        "<tr><th>Axis</th><th>Orientation</th><th class=\"num\">Mass</th>"
        "<th class=\"num\">f<sub>n</sub></th><th>Stability</th><th class=\"num\">Peak T</th>"
        "<th class=\"num\">at</th><th class=\"num\">Isolation from</th>"
        "<th class=\"num\">f<sub>exc</sub></th><th class=\"num\">T(f<sub>exc</sub>)</th></tr>");
    for (const AxisSummary& s : r.summary) {
        const Design d = axisDesign(r.project, s.axis);
        t.rows << QStringLiteral("<tr><td><b>%1</b></td><td>%2</td><td class=\"num\">%3</td>"
                                 "<td class=\"num\">%4</td><td>%5</td><td class=\"num\">%6</td>"
                                 "<td class=\"num\">%7</td><td class=\"num\">%8</td>"
                                 "<td class=\"num\">%9</td><td class=\"num\">%10</td></tr>")
                      .arg(q(toString(s.axis)), q(toString(d.payload.orientation)),
                           massText(s.supportedMassKg), fnHz(s.fnHz),
                           QString::fromUtf8(toString(s.stability)), ratio(s.peakTransmissibility),
                           hzText(s.peakFrequencyHz), hzText(s.isolationOnsetHz),
                           hzText(s.excitationHz), ratio(s.transmissibilityAtExcitation));
    }
    t.after = QStringLiteral(
        "<p class=\"small\">Linear, at each axis's operating point. The supported mass is the "
        "payload plus the stage mass of every axis above it in the stack; it is the payload of "
        "that axis's design. f<sub>exc</sub> is the axis's lowest excitation frequency "
        "(excitation f_min).</p>");
    return t;
}

QString axisHeading(const MultiAxisReport& r, std::size_t i) {
    const Axis a = r.axes[i];
    const Design d = axisDesign(r.project, a);
    const auto& e = r.project.axes.at(a);
    QString note;
    if (e.sameAs)
        note = QStringLiteral(", the same design as axis %1").arg(q(toString(*e.sameAs)));
    return QStringLiteral("<h1>Axis %1</h1><p class=\"lead\">%2, carries %3 (stage mass %4)%5."
                          "</p>")
        .arg(q(toString(a)), q(toString(d.payload.orientation)), massText(d.payload.mass),
             massText(stageMass(r.project, a)), note);
}

} // namespace report
} // namespace isolab
