#include "report/ReportTolerance.h"

#include "PlotStyle.h"
#include "docks/TolerancePanel.h"
#include "model/ParamPath.hpp"
#include "report/ReportData.h"

#include <qcustomplot.h>

#include <memory>

namespace isolab::report {
namespace {

QString g(const std::optional<double>& v, int digits = 4) {
    return v ? QString::number(*v, 'g', digits) : QStringLiteral("—");
}

QString esc(const std::string& s) {
    return QString::fromStdString(s).toHtmlEscaped();
}

QString statsRow(const QString& label, const FigureStats& f, const QString& unit) {
    return QStringLiteral("<tr><td>%1</td><td class=\"num\">%2</td><td class=\"num\">%3</td>"
                          "<td class=\"num\">%4</td><td class=\"num\">%5</td>"
                          "<td class=\"num\">%6</td></tr>")
        .arg(label + (unit.isEmpty() ? QString() : " (" + unit + ")"), g(f.mean), g(f.std, 3),
             g(f.p5), g(f.p50), g(f.p95));
}

Figure histogram(const std::vector<double>& values, const QString& label, const QString& caption,
                 int w, int h) {
    QCustomPlot* p = plot::createPlot(nullptr, QStringLiteral("reportToleranceHistogram"));
    std::unique_ptr<QWidget> owner(p);
    p->setInteractions(QCP::Interactions());
    p->resize(w, h);
    TolerancePanel::drawHistogram(p, values, label);
    return makeFigure(std::move(owner), p, caption, w, h);
}

} // namespace

HtmlTable toleranceTable(const ReportData& d, int section) {
    const ToleranceStudy& s = *d.options.tolerance;
    const ToleranceSummary& sum = s.summary;
    HtmlTable t;
    QString vary;
    for (const auto& p : s.options.vary) {
        QString label = esc(p.path);
        try {
            const ParameterDescription pd = describeParameter(d.design, p.path);
            label = esc((pd.element.empty() ? "" : pd.element + " › ") + pd.label) + " (" +
                    esc(p.path) + ")";
        } catch (const DesignError&) {
        }
        vary += QStringLiteral("<li>%1: %2</li>").arg(label, esc(distributionText(p.distribution)));
    }
    t.before =
        QStringLiteral(
            "<h2>%1&nbsp;&nbsp;Tolerance study</h2><p>Monte Carlo over manufacturing tolerances: "
            "%2 samples, seed %3; sample i draws its parameters from the seed and i alone "
            "(normal:SD% is a standard deviation relative to the design value, uniform:LO:HI "
            "absolute bounds, uniform:±P% relative ones):</p><ul>%4</ul><p>Stable fraction "
            "<b>%5</b> (%6 of %7 samples have a stable operating point%8)%9. Statistics over "
            "the stable samples; p5, p50, p95 are percentiles.</p>")
            .arg(section)
            .arg(s.options.samples)
            .arg(s.options.seed)
            .arg(vary)
            .arg(QString::number(sum.stableFraction, 'f', 3))
            .arg(sum.stableCount)
            .arg(sum.count)
            .arg(sum.failedCount ? QStringLiteral("; %1 could not be built").arg(sum.failedCount)
                                 : QString())
            .arg(s.status == Status::Cancelled ? QStringLiteral(", cancelled before the end")
                                               : QString());
    t.columns = QStringLiteral(
        "<tr><th width=\"30%\">Figure</th><th class=\"num\">mean</th><th class=\"num\">std</th>"
        "<th class=\"num\">p5</th><th class=\"num\">p50</th><th class=\"num\">p95</th></tr>");
    t.rows << statsRow(QStringLiteral("fn"), sum.fnHz, QStringLiteral("Hz"));
    if (s.options.metrics.harmonicBalance)
        t.rows << statsRow(QStringLiteral("Peak transmissibility"), sum.peakT, QString());
    QStringList worst;
    for (auto i : sum.worst)
        worst << QString::number(i);
    t.after = QStringLiteral("<p>Worst samples (no stable operating point first, then the "
                             "highest %1): %2.</p>")
                  .arg(s.options.metrics.harmonicBalance ? QStringLiteral("peak transmissibility")
                                                         : QStringLiteral("fn"),
                       worst.isEmpty() ? QStringLiteral("none") : worst.join(", "));
    return t;
}

void appendToleranceFigures(std::vector<Figure>& figures, const ReportData& d, int width,
                            int height) {
    if (!d.options.tolerance)
        return;
    const ToleranceStudy& s = *d.options.tolerance;
    const StableFigures stable = stableFigures(s.samples);
    const std::vector<double>& fn = stable.fnHz;
    const std::vector<double>& peak = stable.peakT;
    const QString fraction = QString::number(s.summary.stableFraction, 'f', 3);
    figures.push_back(histogram(
        fn, QObject::tr("Natural frequency fn (Hz)"),
        QObject::tr("Tolerance study: fn of the %1 stable samples of %2 (stable fraction %3).")
            .arg(fn.size())
            .arg(s.summary.count)
            .arg(fraction),
        width, height));
    if (s.options.metrics.harmonicBalance)
        figures.push_back(histogram(
            peak, QObject::tr("Peak transmissibility"),
            QObject::tr("Tolerance study: peak transmissibility (harmonic balance) of the %1 "
                        "stable samples that have one.")
                .arg(peak.size()),
            width, height));
}

} // namespace isolab::report
