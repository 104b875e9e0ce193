#include "report/ReportFigures.h"

#include "CurveViews.h"
#include "PlotStyle.h"
#include "PotentialEditor.h"
#include "Units.h"

#include <qcustomplot.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace isolab::report {
namespace {

QVector<double> scaled(const std::vector<double>& v, double f, double offset = 0.0) {
    QVector<double> out;
    out.reserve(static_cast<qsizetype>(v.size()));
    for (double x : v)
        out.push_back((x - offset) * f);
    return out;
}

/// Report look on top of the GUI style: no interactions, legend without empty entries.
void finish(QCustomPlot* p) {
    p->setInteractions(QCP::Interactions());
    for (int i = 0; i < p->graphCount(); ++i)
        if (p->graph(i)->data()->isEmpty())
            p->graph(i)->removeFromLegend();
    p->legend->setBorderPen(QPen(QColor(190, 190, 190), 0));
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
    Figure f;
    owner->resize(w, h);
    plot->resize(w, h);
    finish(plot);
    plot->replot();
    f.caption = caption;
    f.owner = std::move(owner);
    f.plot = plot;
    f.width = w;
    f.height = h;
    return f;
}

std::unique_ptr<QCustomPlot> newPlot() {
    auto p = std::make_unique<QCustomPlot>();
    plot::applyStyle(p.get());
    p->legend->setVisible(true);
    QFont lf = p->legend->font();
    lf.setPointSizeF(8);
    p->legend->setFont(lf);
    return p;
}

/// Positive finite minimum and maximum of the y data of every graph.
std::pair<double, double> positiveRange(QCustomPlot* p) {
    double lo = std::numeric_limits<double>::infinity(), hi = 0;
    for (int i = 0; i < p->graphCount(); ++i)
        for (auto it = p->graph(i)->data()->constBegin(); it != p->graph(i)->data()->constEnd(); ++it)
            if (std::isfinite(it->value) && it->value > 0) {
                lo = std::min(lo, it->value);
                hi = std::max(hi, it->value);
            }
    return {lo, hi};
}

/// Ticks of a logarithmic axis that read well on paper: 1-2-5 per decade over a short range,
/// one per decade over a long one (QCustomPlot's log ticker falls back to linear steps below
/// 1.6 decades).
QSharedPointer<QCPAxisTickerText> logTicker(double lo, double hi) {
    auto t = QSharedPointer<QCPAxisTickerText>::create();
    t->setSubTickCount(0);
    if (!(lo > 0) || !(hi > lo))
        return t;
    const bool fine = std::log10(hi / lo) < 2.5;
    for (int k = int(std::floor(std::log10(lo))) - 1; k <= int(std::ceil(std::log10(hi))); ++k)
        for (double m : fine ? std::vector<double>{1, 2, 5} : std::vector<double>{1}) {
            const double v = m * std::pow(10.0, k);
            if (v >= lo * 0.999 && v <= hi * 1.001)
                t->addTick(v, QString::number(v, 'g', 6));
        }
    return t;
}

QCPGraph* addLine(QCustomPlot* p, const QString& name, const QPen& pen) {
    QCPGraph* g = p->addGraph();
    g->setName(name);
    g->setPen(pen);
    return g;
}

void setBranch(QCPGraph* g, const FrfBranch& b) {
    QVector<double> x, y;
    for (std::size_t i = 0; i < b.frequencyHz.size() && i < b.transmissibility.size(); ++i)
        if (std::isfinite(b.transmissibility[i]) && b.transmissibility[i] > 0) {
            x.push_back(b.frequencyHz[i]);
            y.push_back(b.transmissibility[i]);
        }
    g->setData(x, y, true);
}

Figure transmissibility(const ReportData& d, int w, int h) {
    auto p = newPlot();
    QCustomPlot* plt = p.get();
    const bool two = d.hasAdded;
    if (two && d.original.linear && d.original.linear->hasUp)
        setBranch(addLine(plt, QObject::tr("Original alone (linear)"),
                          QPen(plot::originalColor(), 1.6, Qt::DashLine)),
                  d.original.linear->up);
    if (d.combined.linear && d.combined.linear->hasUp)
        setBranch(addLine(plt, two ? QObject::tr("Combined (linear)") : QObject::tr("Linear"),
                          QPen(plot::totalColor(), 2.0)),
                  d.combined.linear->up);
    if (d.combined.time) {
        const FrfResult& t = *d.combined.time;
        if (t.hasUp) {
            QCPGraph* g = addLine(plt, QObject::tr("Time domain, sweep up"),
                                  QPen(plot::addedColor(), 1.4));
            g->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, 4));
            setBranch(g, t.up);
        }
        if (t.hasDown) {
            QCPGraph* g = addLine(plt, QObject::tr("Time domain, sweep down"),
                                  QPen(plot::stableColor(), 1.4, Qt::DashLine));
            g->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCircle,
                                               QPen(plot::stableColor(), 1.2), Qt::white, 5));
            setBranch(g, t.down);
        }
    }
    plt->xAxis->setScaleType(QCPAxis::stLogarithmic);
    plt->yAxis->setScaleType(QCPAxis::stLogarithmic);
    plt->xAxis->setLabel(QObject::tr("Frequency (Hz)"));
    plt->yAxis->setLabel(QObject::tr("Transmissibility |X|/|Y|"));
    const double fLo = d.design.excitation.fMin, fHi = d.design.excitation.fMax;
    plt->xAxis->setRange(fLo, fHi);
    plt->xAxis->setTicker(logTicker(fLo, fHi));
    auto [lo, hi] = positiveRange(plt);
    if (!(hi > 0)) {
        lo = 0.01;
        hi = 10;
    }
    lo = std::max(lo, hi * 1e-5);
    plt->yAxis->setRange(lo / 1.5, hi * 1.5);
    plt->yAxis->setTicker(logTicker(lo / 1.5, hi * 1.5));
    auto* one = new QCPItemStraightLine(plt);
    one->point1->setCoords(1, 1);
    one->point2->setCoords(10, 1);
    one->setPen(QPen(QColor(130, 130, 130), 1, Qt::DotLine));
    // Low frequencies below T = 1 are empty on every transmissibility curve.
    plt->axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignBottom | Qt::AlignLeft);

    const auto qu = units::forCoordinate(d.design.payload.coordinate);
    QString cap = QObject::tr("Base-excitation transmissibility of the absolute displacement");
    cap += two ? QObject::tr(": original system alone and combined isolator, linearised at the "
                             "operating point (closed form)")
               : QObject::tr(", linearised at the operating point (closed form)");
    if (d.combined.time)
        cap += QObject::tr(", and the %1 stepped-sine time-domain response sweeping up and down "
                           "at base amplitude Y = %2")
                   .arg(two ? QObject::tr("combined isolator's") : QObject::tr("nonlinear"),
                        units::format(d.design.excitation.amplitude, qu));
    cap += QObject::tr(". Dotted: T = 1.");
    return fromView(std::move(p), plt, cap, w, h);
}

Figure freeResponseFigure(const ReportData& d, int w, int h) {
    auto p = newPlot();
    QCustomPlot* plt = p.get();
    const auto qu = units::forCoordinate(d.design.payload.coordinate);
    auto add = [&](const SystemResults& s, const QString& name, const QPen& pen) {
        if (!s.free || !s.cheap.statics.operatingPoint)
            return;
        const double q0 = s.cheap.statics.operatingPoint->q;
        addLine(plt, name, pen)->setData(QVector<double>(s.free->t.begin(), s.free->t.end()),
                                         scaled(s.free->q, qu.factor, q0), true);
    };
    const bool two = d.hasAdded;
    if (two)
        add(d.original, QObject::tr("Original alone"), QPen(plot::originalColor(), 1.5, Qt::DashLine));
    add(d.combined, two ? QObject::tr("Combined") : QObject::tr("Free response"),
        QPen(plot::totalColor(), 1.8));
    plt->xAxis->setLabel(QObject::tr("Time t (s)"));
    plt->yAxis->setLabel(QObject::tr("q − q_op (%1)").arg(qu.symbol));
    plt->rescaleAxes();
    const QCPRange yr = plt->yAxis->range();
    plt->yAxis->setRange(yr.lower - 0.08 * yr.size(), yr.upper + 0.25 * yr.size());
    plt->axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignTop | Qt::AlignRight);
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
    return fromView(std::move(p), plt, cap, w, h);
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

} // namespace isolab::report
