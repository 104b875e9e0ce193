#include "report/ReportFigures.h"

#include "CurveViews.h"
#include "FreeResponseView.h"
#include "PlotStyle.h"
#include "PotentialEditor.h"
#include "TransmissibilityView.h"
#include "Units.h"

#include <qcustomplot.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace isolab::report {
namespace {

/// Report look on top of the GUI style: no interactions, legend without empty entries.
void finish(QCustomPlot* p) {
    p->setInteractions(QCP::Interactions());
    for (int i = 0; i < p->graphCount(); ++i)
        if (p->graph(i)->data()->isEmpty())
            p->graph(i)->removeFromLegend();
    // Legend in a row under the axes (never over a curve or a marker label), as in print.
    if (p->legend->visible() && p->legend->itemCount() > 0) {
        // A view that shows its legend in a row above the axes: empty that row first, so the
        // axis rect is (0, 0) again.
        if (p->legend->layout() == p->plotLayout() && p->plotLayout()->take(p->legend))
            p->plotLayout()->simplify();
        auto* row = new QCPLayoutGrid;
        p->plotLayout()->addElement(1, 0, row); // the axis rect is (0, 0)
        row->setMargins(QMargins(0, 0, 0, 0));
        row->addElement(0, 0, p->legend); // takes it out of the axis rect's inset layout
        p->legend->setWrap(p->legend->itemCount() == 4 ? 2 : 3);
        p->legend->setFillOrder(QCPLegend::foColumnsFirst, true); // rearranges with the wrap
        p->legend->setBorderPen(Qt::NoPen);
        p->legend->setBrush(Qt::NoBrush);
        p->legend->setMargins(QMargins(4, 0, 4, 2));
        p->plotLayout()->setRowStretchFactor(1, 0.001);
    }
    // Same legend size in every figure; no ligatures (searchable labels, see bodyFont).
    auto plain = [](QFont f) {
        f.setLetterSpacing(QFont::AbsoluteSpacing, 0.02);
        return f;
    };
    QFont lf = p->legend->font();
    lf.setPointSizeF(8);
    p->legend->setFont(plain(lf));
    for (int i = 0; i < p->legend->itemCount(); ++i)
        if (auto* item = p->legend->item(i))
            item->setFont(plain(lf));
    for (QCPAxis* ax : p->axisRect()->axes()) {
        ax->setLabelFont(plain(ax->labelFont()));
        ax->setTickLabelFont(plain(ax->tickLabelFont()));
    }
}

Figure fromView(std::unique_ptr<QWidget> owner, QCustomPlot* plot, const QString& caption, int w,
                int h) {
    owner->resize(w, h);
    plot->resize(w, h);
    finish(plot);
    plot->replot();
    return makeFigure(std::move(owner), plot, caption, w, h);
}

Figure transmissibility(const ReportData& d, int w, int h) {
    // The GUI's own view: original vs combined linear, time domain up/down, jumps and the
    // isolation onset marked. Only its plot is drawn (not its editors).
    const bool two = d.hasAdded;
    auto v = std::make_unique<TransmissibilityView>();
    v->resize(w, h);
    v->setExcitation(d.design.excitation, d.design.payload.coordinate);
    v->setLinear(two ? d.original.linear : std::nullopt, d.combined.linear);
    v->setHarmonicBalance(d.combined.hb);
    if (d.combined.time)
        v->setTime(*d.combined.time);
    else
        v->clearTime();
    QCustomPlot* plt = v->plot();
    const auto qu = units::forCoordinate(d.design.payload.coordinate);
    const bool force = d.design.excitation.kind == ExcitationKind::Force;
    QString cap = force ? QObject::tr("Force transmissibility |F_T|/F0 (a harmonic force F0 = %1 on "
                                      "the payload, base fixed)")
                              .arg(units::format(d.design.excitation.force,
                                                 units::forQuantity(Quantity::Force,
                                                                    d.design.payload.coordinate)))
                        : QObject::tr("Base-excitation transmissibility of the absolute "
                                      "displacement at Y = %1")
                              .arg(units::format(d.design.excitation.amplitude, qu));
    cap += two ? QObject::tr(": original system alone, linearised (closed form); the combined "
                             "isolator linearised (thin)")
               : QObject::tr(": linearised at the operating point (thin)");
    if (d.combined.hb)
        cap += QObject::tr(" and by harmonic balance (stable solid, unstable dashed, folds marked "
                           "with their jumps)");
    if (d.combined.time)
        cap += QObject::tr("; the stepped-sine time domain sweeping up and down drawn over it as "
                           "its check (triangles)");
    cap += QStringLiteral(".");
    return fromView(std::move(v), plt, cap, w, h);
}

Figure freeResponseFigure(const ReportData& d, int w, int h) {
    const auto qu = units::forCoordinate(d.design.payload.coordinate);
    const bool two = d.hasAdded;
    auto qop = [](const SystemResults& s) {
        return s.cheap.statics.operatingPoint ? s.cheap.statics.operatingPoint->q : 0.0;
    };
    auto v = std::make_unique<FreeResponseView>();
    v->resize(w, h);
    v->setData(two ? d.original.free : std::nullopt, qop(d.original), d.combined.free,
               qop(d.combined), d.design.payload.coordinate);
    QCustomPlot* plt = v->plot();
    QString cap = QObject::tr("Free response from an initial displacement of %1 from the "
                              "operating point, released at rest, with the full nonlinear "
                              "A(q), F(q) and viscous damping")
                      .arg(units::format(d.combined.freeInitial, qu));
    if (d.combined.free && d.combined.free->periodS)
        cap += QObject::tr("; measured period %1").arg(units::format(*d.combined.free->periodS,
                                                                     {QStringLiteral("s"), 1.0}));
    if (two && d.original.free && d.original.free->periodS)
        cap += QObject::tr(" (original alone: %1)")
                   .arg(units::format(*d.original.free->periodS, {QStringLiteral("s"), 1.0}));
    cap += QStringLiteral(".");
    return fromView(std::move(v), plt, cap, w, h);
}

} // namespace

std::vector<Figure> buildFigures(const ReportData& d, int w, int h) {
    std::vector<Figure> figs;
    if (!d.combined.ok())
        return figs;
    const Coordinate c = d.design.payload.coordinate;
    const SystemResults& s = d.combined;

    {
        auto ed = std::make_unique<PotentialEditor>();
        ed->resize(w, h);
        ed->setData(s.cheap.curves, s.cheap.statics, c);
        QCustomPlot* plt = ed->plot();
        figs.push_back(fromView(
            std::move(ed), plt,
            QObject::tr("Potential energy of the original system (with the payload weight), the "
                        "added system and their total over the design range. Filled circles: "
                        "stable equilibria; hollow: unstable; crossed circle: operating point; "
                        "shaded: QZS band; horizontal line: the well's escape level."),
            w, h));
    }
    {
        auto v = std::make_unique<ForceStiffnessView>();
        v->resize(w, h);
        v->setData(s.cheap.curves, c);
        QCustomPlot* plt = v->plot();
        figs.push_back(fromView(std::move(v), plt,
                                QObject::tr("Generalized force F (left axis) and stiffness K "
                                            "(right axis) of the total potential against q; "
                                            "dashed: stiffness of the original system."),
                                w, h));
    }
    if (s.cheap.statics.operatingPoint && !s.cheap.fnVsAmplitude.points.empty()) {
        auto v = std::make_unique<FnAmplitudeView>();
        v->resize(w, h);
        const std::optional<double> lin = s.cheap.statics.operatingPoint->fnHz;
        v->setData(s.cheap.fnVsAmplitude, lin, c);
        QCustomPlot* plt = v->plot();
        QString cap = QObject::tr("Natural frequency against amplitude (distance from the operating "
                                  "point to the upper turning point) from the period integral");
        if (d.hasAdded && d.original.cheap.statics.operatingPoint) {
            const auto qu = units::forCoordinate(c);
            double maxA = 0;
            for (const auto& pt : s.cheap.fnVsAmplitude.points)
                if (!pt.escapes)
                    maxA = std::max(maxA, pt.amplitude);
            QVector<double> x, y;
            for (const auto& pt : d.original.cheap.fnVsAmplitude.points)
                if (!pt.escapes && pt.amplitude <= maxA * 1.0001 && std::isfinite(pt.fnHz)) {
                    x.push_back(pt.amplitude * qu.factor);
                    y.push_back(pt.fnHz);
                }
            QCPGraph* g = plt->addGraph();
            g->setName(QObject::tr("original alone"));
            g->setPen(QPen(plot::originalColor(), 1.6, Qt::DashDotLine));
            g->setData(x, y, true);
            double top = 0;
            for (int i = 0; i < plt->graphCount(); ++i)
                for (auto it = plt->graph(i)->data()->constBegin();
                     it != plt->graph(i)->data()->constEnd(); ++it)
                    if (std::isfinite(it->value))
                        top = std::max(top, it->value);
            plt->yAxis->setRange(0.0, std::max(top * 1.15, 1e-6));
            // The legend may have moved out of the axis rect (legendAbove): then nothing to align.
            if (plt->axisRect()->insetLayout()->elementCount() > 0)
                plt->axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignBottom | Qt::AlignRight);
            cap += QObject::tr(", combined isolator (black; dashed grey: its linear fn) and "
                               "original system alone (blue)");
        } else {
            cap += QObject::tr("; dashed: the linear fn");
        }
        cap += QStringLiteral(".");
        figs.push_back(fromView(std::move(v), plt, cap, w, h));
    }
    if (s.linear || s.time)
        figs.push_back(transmissibility(d, w, h));
    if (s.free && !s.free->t.empty())
        figs.push_back(freeResponseFigure(d, w, h));
    return figs;
}

Figure makeFigure(std::unique_ptr<QWidget> owner, QCustomPlot* plot, const QString& caption,
                  int w, int h) {
    owner->resize(w, h);
    plot->resize(w, h);
    Figure f;
    f.caption = caption;
    f.owner = std::move(owner);
    f.plot = plot;
    f.width = w;
    f.height = h;
    return f;
}

} // namespace isolab::report
