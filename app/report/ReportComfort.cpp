#include "report/ReportComfort.h"

#include "ComfortView.h"
#include "report/ReportData.h"

#include <qcustomplot.h>

#include <memory>

namespace isolab::report {
namespace {

QString g(double v, int digits = 4) { return QString::number(v, 'g', digits); }

QString row(const QString& label, const QString& value) {
    return QStringLiteral("<tr><td>%1</td><td class=\"num\">%2</td></tr>").arg(label, value);
}

QString className(const std::optional<int>& c) {
    return c ? QString::fromStdString(vcClassNames()[std::size_t(*c)])
             : QStringLiteral("none (above VC-A)");
}

/// One of the ComfortView's plots at the report's size, without its interactions. The view
/// owns the plot and is never shown.
Figure plotFigure(const QString& caption, int w, int h, bool spectra, const ComfortResult& r) {
    auto view = std::make_unique<ComfortView>();
    view->resize(w, h); // drawn at the report's size
    QCustomPlot* p = spectra ? view->spectraPlot() : view->vcPlot();
    p->resize(w, h);
    p->setInteractions(QCP::Interactions());
    if (spectra)
        ComfortView::drawSpectra(p, r);
    else
        ComfortView::drawVc(p, r);
    return makeFigure(std::move(view), p, caption, w, h);
}

} // namespace

std::optional<ComfortResult> computeComfortSection(const SystemResults& combined, bool timeDomain,
                                                   const Progress& progress) {
    if (!combined.ok() || !combined.cheap.statics.operatingPoint)
        return std::nullopt;
    const Model& m = *combined.cheap.model;
    if (!m.design().excitation.random)
        return std::nullopt;
    try {
        ComfortResult r = computeComfort(m, combined.cheap.statics, defaultWeighting(m.design()),
                                         timeDomain, progress);
        if (r.status != Status::Ok)
            return std::nullopt;
        return r;
    } catch (const std::exception&) {
        return std::nullopt;
    }
}

HtmlTable comfortTable(const ReportData& d, int section) {
    HtmlTable t;
    const ComfortResult& r = *d.comfort;
    const RandomExcitation& x = *d.design.excitation.random;
    const QString w = r.weighting == Weighting::Wk ? QStringLiteral("Wk") : QStringLiteral("Wd");
    t.before = QStringLiteral(
                   "<h2>%1&nbsp;&nbsp;Comfort and vibration criteria</h2><p>Random base "
                   "acceleration with the floor spectrum of the design (%2 points, %3 … %4 Hz, "
                   "%5&nbsp;m/s² rms). Linear figures from the response at the operating point; "
                   "the time-domain run integrates the nonlinear isolator over %6 s of a "
                   "seeded realisation of the spectrum (seed %7). Frequency weighting %8 "
                   "(ISO 2631-1).</p>")
                   .arg(section)
                   .arg(x.psd.size())
                   .arg(g(x.psd.front()[0], 3), g(x.psd.back()[0], 3), g(r.baseRms, 3))
                   .arg(g(x.duration, 4))
                   .arg(x.seed)
                   .arg(w);
    t.columns = QStringLiteral("<tr><th width=\"60%\">Quantity</th><th class=\"num\" "
                               "width=\"40%\">Value</th></tr>");
    t.rows << row(QStringLiteral("Floor weighted rms a<sub>w</sub>"), g(r.baseWeightedRms) + " m/s²");
    t.rows << row(QStringLiteral("Payload weighted rms a<sub>w</sub>"),
                  g(r.payloadWeightedRms) + " m/s²");
    t.rows << row(QStringLiteral("SEAT (payload a<sub>w</sub> / floor a<sub>w</sub>)"),
                  g(r.seatPercent) + " %");
    t.rows << row(QStringLiteral("Payload rms acceleration (unweighted)"), g(r.payloadRms) + " m/s²");
    t.rows << row(QStringLiteral("Stroke rms"), g(r.strokeRms * 1000) + " mm");
    if (r.time) {
        const ComfortTime& tt = *r.time;
        if (tt.status == Status::Ok) {
            t.rows << row(QStringLiteral("Time domain: payload a<sub>w</sub>"),
                          g(tt.payloadWeightedRms) + " m/s²");
            t.rows << row(QStringLiteral("Time domain: SEAT"), g(tt.seatPercent) + " %");
            t.rows << row(QStringLiteral("Time domain: VDV"), g(tt.vdv) + " m/s<sup>1.75</sup>");
            t.rows << row(QStringLiteral("Time domain: crest factor"), g(tt.crestFactor, 3));
            t.rows << row(QStringLiteral("Time domain: largest stroke"), g(tt.strokeMax * 1000) + " mm");
        } else {
            t.rows << row(QStringLiteral("Time domain"),
                          QString::fromStdString(statusSentence(tt.status) + (tt.reason.empty() ? "" : ": " + tt.reason))
                              .toHtmlEscaped());
        }
    }
    t.rows << row(QStringLiteral("Vibration criterion met by the payload"),
                  QStringLiteral("<b>%1</b>").arg(className(r.vc.payloadClass)));
    t.rows << row(QStringLiteral("Vibration criterion met by the floor"), className(r.vc.baseClass));
    return t;
}

void appendComfortFigures(std::vector<Figure>& figures, const ReportData& d, int width, int height) {
    if (!d.comfort)
        return;
    const ComfortResult& r = *d.comfort;
    const QString w = r.weighting == Weighting::Wk ? QStringLiteral("Wk") : QStringLiteral("Wd");
    figures.push_back(plotFigure(
        QObject::tr("Acceleration spectra of the floor and of the payload, unweighted (dashed) and "
                    "%1-weighted (ISO 2631-1): a_w %2 m/s² on the payload against %3 m/s² on the "
                    "floor, SEAT %4 %.")
            .arg(w, g(r.payloadWeightedRms, 3), g(r.baseWeightedRms, 3), g(r.seatPercent, 3)),
        width, height, true, r));
    figures.push_back(plotFigure(
        QObject::tr("One-third-octave band rms velocities of the floor and of the payload against "
                    "the vibration criteria VC-A … VC-G: the payload meets %1, the floor %2.")
            .arg(className(r.vc.payloadClass), className(r.vc.baseClass)),
        width, height, false, r));
}

} // namespace isolab::report
