#include "SweepView.h"

#include "PlotExport.h"
#include "AutoRange.h"
#include "ParameterInfo.h"
#include "PlotStyle.h"
#include "ValueSpinBox.h"
#include "model/DesignFields.hpp"
#include "model/ParamPath.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>
#include <QStackedWidget>
#include <QVBoxLayout>
#include <qcustomplot.h>

#include <cmath>

namespace isolab {

namespace {
std::pair<double, double> defaultRange(double v) {
    if (v == 0)
        return {-1, 1};
    return v > 0 ? std::pair{v / 2, v * 2} : std::pair{v * 2, v / 2};
}
} // namespace

SweepView::SweepView(QWidget* parent) : QWidget(parent) {
    auto* lay = new QVBoxLayout(this);
    lay->setContentsMargins(2, 2, 2, 2);
    lay->setSpacing(2);

    auto* top = new QHBoxLayout;
    m_mode = new QComboBox(this);
    m_mode->addItem(tr("Parameter sweep"));
    m_mode->addItem(tr("Load sensitivity"));
    top->addWidget(m_mode);
    m_stack = new QStackedWidget(this);
    top->addWidget(m_stack, 1);

    // Parameter sweep controls.
    auto* pw = new QWidget(m_stack);
    auto* pl = new QHBoxLayout(pw);
    pl->setContentsMargins(0, 0, 0, 0);
    m_param = new QComboBox(pw);
    m_param->setObjectName("parameter");
    m_param->setMinimumContentsLength(14);
    m_param->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    m_from = new ValueSpinBox(pw);
    m_to = new ValueSpinBox(pw);
    for (ValueSpinBox* b : {m_from, m_to}) {
        b->setRange(-1e12, 1e12);
        b->setMinimumWidth(80);
        b->setKeyboardTracking(false);
        // A range typed by the user stays until another parameter is picked; otherwise it
        // follows the design's current value.
        connect(b, &QDoubleSpinBox::valueChanged, this, [this] {
            if (!m_updating)
                m_rangeEdited = true;
        });
    }
    m_steps = new QSpinBox(pw);
    m_steps->setRange(2, 2000);
    m_steps->setValue(41);
    m_withFrf = new QCheckBox(tr("peak T"), pw);
    m_withFrf->setToolTip(tr("Also the linear transmissibility peak at each value"));
    m_target = new ValueSpinBox(pw);
    m_target->setRange(1e-6, 1e4);
    m_target->setSuffix(tr(" Hz"));
    m_target->setValue(1.0);
    m_target->setMinimumWidth(80);
    m_solve = new QPushButton(tr("Solve for fn"), pw);
    m_solve->setToolTip(tr("Find the value of the parameter that gives this fn at the operating "
                           "point and apply it (one undo step)"));
    pl->addWidget(m_param, 1);
    pl->addWidget(new QLabel(tr("from"), pw));
    pl->addWidget(m_from);
    pl->addWidget(new QLabel(tr("to"), pw));
    pl->addWidget(m_to);
    pl->addWidget(new QLabel(tr("steps"), pw));
    pl->addWidget(m_steps);
    pl->addWidget(m_withFrf);
    m_stack->addWidget(pw);

    // Load sensitivity controls.
    auto* lw = new QWidget(m_stack);
    auto* ll = new QHBoxLayout(lw);
    ll->setContentsMargins(0, 0, 0, 0);
    m_m1 = new ValueSpinBox(lw);
    m_m2 = new ValueSpinBox(lw);
    for (ValueSpinBox* b : {m_m1, m_m2}) {
        b->setRange(1e-9, 1e9);
        b->setSuffix(tr(" kg"));
        b->setMinimumWidth(80);
    }
    m_loadSteps = new QSpinBox(lw);
    m_loadSteps->setRange(2, 2000);
    m_loadSteps->setValue(41);
    ll->addWidget(new QLabel(tr("payload mass from"), lw));
    ll->addWidget(m_m1);
    ll->addWidget(new QLabel(tr("to"), lw));
    ll->addWidget(m_m2);
    ll->addWidget(new QLabel(tr("steps"), lw));
    ll->addWidget(m_loadSteps);
    ll->addStretch(1);
    m_stack->addWidget(lw);

    m_run = new QPushButton(tr("Run"), this);
    m_cancel = new QPushButton(tr("Cancel"), this);
    m_cancel->setEnabled(false);
    lay->addLayout(top);
    // Second row: actions and the solve; keeps the dock narrow enough to sit under the editor.
    auto* actions = new QHBoxLayout;
    actions->addWidget(m_run);
    actions->addWidget(m_cancel);
    actions->addSpacing(12);
    actions->addWidget(new QLabel(tr("target fn"), this));
    actions->addWidget(m_target);
    actions->addWidget(m_solve);
    actions->addStretch(1);
    lay->addLayout(actions);

    m_plot = plot::createPlot(this, QStringLiteral("sweep"));
    lay->addWidget(m_plot, 1);
    m_status = new QLabel(this);
    m_status->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_status->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
    lay->addWidget(m_status);

    m_plot->yAxis->setLabel(tr("fn (Hz)"));
    m_plot->yAxis2->setLabel(tr("peak T"));
    m_fn = m_plot->addGraph();
    m_fn->setName(tr("fn (stable)"));
    m_fn->setPen(QPen(plot::totalColor(), 2));
    m_fn->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, plot::stableColor(), 5));
    m_fn->setLineStyle(QCPGraph::lsLine);
    m_unstable = m_plot->addGraph();
    m_unstable->setName(tr("unstable"));
    m_unstable->setLineStyle(QCPGraph::lsNone);
    m_unstable->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCross, plot::unstableColor(), 7));
    m_peakT = m_plot->addGraph(m_plot->xAxis, m_plot->yAxis2);
    m_peakT->setName(tr("peak T (linear)"));
    m_peakT->setPen(QPen(plot::addedColor(), 1.5, Qt::DashLine));
    m_fnNone = m_plot->addGraph();
    m_fnNone->setName(tr("fn, no recentering"));
    m_fnNone->setPen(QPen(plot::totalColor(), 2));
    m_fnContinuous = m_plot->addGraph();
    m_fnContinuous->setName(tr("fn, continuous recentering"));
    m_fnContinuous->setPen(QPen(plot::stableColor(), 2, Qt::DashLine));
    m_fnRatchet = m_plot->addGraph();
    m_fnRatchet->setName(tr("fn, ratchet"));
    m_fnRatchet->setPen(QPen(plot::addedColor(), 1.5));
    m_fnRatchet->setLineStyle(QCPGraph::lsStepCenter);
    m_current = new QCPItemStraightLine(m_plot);
    m_current->setPen(QPen(QColor(120, 120, 120), 1, Qt::DashLine));
    m_current->point1->setTypeY(QCPItemPosition::ptAxisRectRatio);
    m_current->point2->setTypeY(QCPItemPosition::ptAxisRectRatio);
    m_current->setVisible(false);
    m_currentLabel = new QCPItemText(m_plot);
    m_currentLabel->position->setTypeY(QCPItemPosition::ptAxisRectRatio);
    m_currentLabel->setPositionAlignment(Qt::AlignLeft | Qt::AlignTop);
    m_currentLabel->setColor(QColor(90, 90, 90));
    m_currentLabel->setBrush(QColor(255, 255, 255, 200));
    m_currentLabel->setVisible(false);
    QFont lf = m_plot->legend->font();
    lf.setPointSizeF(8);
    m_plot->legend->setFont(lf);
    // Above the plot, not over the curves (the load-sensitivity curves fill the top right).
    plot::legendAbove(m_plot, 3);
    m_plot->legend->setVisible(false); // shown with the first result: no empty box
    m_autoRange = new AutoRange(m_plot, [this] { fit(); });
    PlotExport::installContextMenu(m_plot, QStringLiteral("sweep"));
    for (QCPGraph* g : {m_fn, m_unstable, m_peakT, m_fnNone, m_fnContinuous, m_fnRatchet})
        g->removeFromLegend();

    connect(m_mode, &QComboBox::currentIndexChanged, this, [this](int i) {
        m_stack->setCurrentIndex(i);
        m_solve->setEnabled(i == 0);
    });
    connect(m_param, &QComboBox::currentIndexChanged, this, &SweepView::onParameterPicked);
    connect(m_run, &QPushButton::clicked, this, &SweepView::run);
    connect(m_solve, &QPushButton::clicked, this, &SweepView::solve);
    connect(m_cancel, &QPushButton::clicked, this, &SweepView::cancelRequested);
}

void SweepView::setDesign(const Design& d) {
    const bool first = !m_hasDesign;
    const bool massChanged = first || d.payload.mass != m_design.payload.mass;
    m_design = d;
    m_hasDesign = true;
    QStringList paths, titles;
    for (const std::string& p : parameterPaths(d)) {
        paths << QString::fromStdString(p);
        titles << parameterInfo(d, p).title();
    }
    QStringList old, oldTitles;
    for (int i = 0; i < m_param->count(); ++i) {
        old << m_param->itemData(i).toString();
        oldTitles << m_param->itemText(i);
    }
    if (paths != old || titles != oldTitles) {
        const QString keep = parameter();
        const QSignalBlocker block(m_param);
        m_param->clear();
        for (qsizetype k = 0; k < paths.size(); ++k) {
            m_param->addItem(titles[k], paths[k]);
            m_param->setItemData(static_cast<int>(k), paths[k], Qt::ToolTipRole);
        }
        int i = paths.indexOf(keep);
        if (i < 0) {
            // A good first pick: the added system's first parameter, the one usually tuned.
            i = 0;
            for (int k = 0; k < paths.size(); ++k)
                if (paths[k].startsWith(QLatin1String("added[0].")) &&
                    !paths[k].endsWith(QLatin1String(".center")) &&
                    !paths[k].endsWith(QLatin1String(".count"))) {
                    i = k;
                    break;
                }
        }
        m_param->setCurrentIndex(i);
        if (paths.indexOf(keep) < 0)
            m_rangeEdited = false;
    }
    // The range follows the design (another example, an edit) until the user types one.
    if (!m_rangeEdited)
        defaultRangeAroundCurrent();
    else
        showUnits();
    if (massChanged) {
        m_m1->setValue(d.payload.mass * 0.5);
        m_m2->setValue(d.payload.mass * 1.5);
    }
    markCurrent();
    m_plot->replot(QCustomPlot::rpQueuedReplot);
}

void SweepView::onParameterPicked() {
    m_rangeEdited = false;
    defaultRangeAroundCurrent();
    markCurrent();
    m_plot->replot(QCustomPlot::rpQueuedReplot);
}

ParameterInfo SweepView::info(const QString& path) const {
    return parameterInfo(m_design, path.toStdString());
}

void SweepView::showUnits() {
    const ParameterInfo pi = info(parameter());
    const QString suffix = pi.unit.symbol.isEmpty() ? QString() : QLatin1Char(' ') + pi.unit.symbol;
    const double f = pi.unit.factor;
    if (m_shownFactor == f && m_from->suffix() == suffix)
        return;
    // Same SI values, new display unit.
    const double a = fromSI(), b = toSI();
    m_updating = true;
    m_shownFactor = f;
    m_from->setSuffix(suffix);
    m_to->setSuffix(suffix);
    m_from->setValue(a * f);
    m_to->setValue(b * f);
    m_updating = false;
}

void SweepView::defaultRangeAroundCurrent() {
    if (!m_hasDesign || parameter().isEmpty())
        return;
    try {
        const double v = getParameter(m_design, parameter().toStdString());
        const auto [a, b] = defaultRange(v);
        const ParameterInfo pi = info(parameter());
        m_updating = true;
        m_shownFactor = pi.unit.factor;
        const QString suffix =
            pi.unit.symbol.isEmpty() ? QString() : QLatin1Char(' ') + pi.unit.symbol;
        m_from->setSuffix(suffix);
        m_to->setSuffix(suffix);
        m_from->setValue(a * pi.unit.factor);
        m_to->setValue(b * pi.unit.factor);
        m_updating = false;
    } catch (const std::exception&) {
        m_updating = false;
    }
}

double SweepView::fromSI() const { return m_from->value() / m_shownFactor; }
double SweepView::toSI() const { return m_to->value() / m_shownFactor; }

void SweepView::markCurrent() {
    double v = 0;
    bool ok = m_hasDesign;
    // Over the plotted study only: the line says where the design is on that curve.
    const QString path = m_plotted;
    ParameterInfo pi;
    if (ok && !path.isEmpty()) {
        try {
            pi = info(path);
            v = getParameter(m_design, path.toStdString());
        } catch (const std::exception&) {
            ok = false;
        }
    } else {
        ok = false;
    }
    m_current->setVisible(ok);
    m_currentLabel->setVisible(ok);
    if (ok) {
        const double x = v * pi.unit.factor;
        m_current->point1->setCoords(x, 0);
        m_current->point2->setCoords(x, 1);
        m_currentLabel->position->setCoords(x, 0.02);
        m_currentLabel->setText(tr(" current %1").arg(units::format(v, pi.unit)));
    }
}

void SweepView::run() {
    if (mode() == Mode::Load)
        emit loadRequested(m_m1->value(), m_m2->value(), m_loadSteps->value());
    else
        emit sweepRequested(parameter(), fromSI(), toSI(), m_steps->value(),
                            m_withFrf->isChecked());
}

void SweepView::solve() { emit solveRequested(parameter(), m_target->value()); }

void SweepView::setProgress(double fraction) {
    const bool busy = fraction >= 0;
    m_cancel->setEnabled(busy);
    m_run->setEnabled(!busy);
    m_solve->setEnabled(!busy && mode() == Mode::Parameter);
    if (busy)
        m_status->setText(tr("running… %1 %").arg(std::lround(fraction * 100)));
}

void SweepView::setSweep(const SweepResult& r) {
    QVector<double> x, y, ux, uy, tx, ty;
    int stable = 0;
    const ParameterInfo pi = info(QString::fromStdString(r.param));
    const double f = pi.unit.factor;
    for (const SweepPoint& p : r.points) {
        if (p.ok && p.stable) {
            x << p.value * f;
            y << p.fnHz;
            ++stable;
        } else {
            ux << p.value * f;
            uy << 0.0;
        }
        if (p.peakTransmissibility) {
            tx << p.value * f;
            ty << *p.peakTransmissibility;
        }
    }
    m_plotted = QString::fromStdString(r.param);
    for (QCPGraph* g : {m_fnNone, m_fnContinuous, m_fnRatchet}) {
        g->data()->clear();
        g->removeFromLegend();
    }
    m_fn->setData(x, y, true);
    m_unstable->setData(ux, uy, true);
    m_peakT->setData(tx, ty, true);
    m_fn->addToLegend();
    if (!ux.isEmpty())
        m_unstable->addToLegend();
    else
        m_unstable->removeFromLegend();
    if (!tx.isEmpty())
        m_peakT->addToLegend();
    else
        m_peakT->removeFromLegend();
    m_plot->yAxis2->setVisible(!tx.isEmpty());
    m_plot->legend->setVisible(true);
    m_plot->xAxis->setLabel(pi.title());
    m_plot->yAxis->setLabel(tr("fn (Hz)"));
    markCurrent();
    m_autoRange->reset(); // a new study: fit it
    if (r.status == Status::Ok)
        m_status->setText(tr("%1 values, %2 stable").arg(r.points.size()).arg(stable));
    else
        m_status->setText(QString::fromStdString(r.reason.empty() ? statusSentence(r.status) : r.reason));
    m_plot->replot(QCustomPlot::rpQueuedReplot);
}

void SweepView::setLoad(const LoadSensitivity& r) {
    QVector<double> mn, fnN, mc, fnC, mr, fnR;
    for (const LoadPoint& p : r.points) {
        if (p.fnNone) {
            mn << p.mass;
            fnN << *p.fnNone;
        }
        if (p.fnContinuous) {
            mc << p.mass;
            fnC << *p.fnContinuous;
        }
        if (p.fnRatchet) {
            mr << p.mass;
            fnR << *p.fnRatchet;
        }
    }
    for (QCPGraph* g : {m_fn, m_unstable, m_peakT}) {
        g->data()->clear();
        g->removeFromLegend();
    }
    m_fnNone->setData(mn, fnN, true);
    m_fnContinuous->setData(mc, fnC, true);
    m_fnRatchet->setData(mr, fnR, true);
    for (QCPGraph* g : {m_fnNone, m_fnContinuous, m_fnRatchet})
        g->addToLegend();
    m_fnRatchet->setName(tr("fn, ratchet (step %1 mm)").arg(r.ratchetStep * 1000, 0, 'g', 3));
    m_plot->yAxis2->setVisible(false);
    m_plot->legend->setVisible(true);
    m_plot->xAxis->setLabel(tr("Payload mass (kg)"));
    m_plot->yAxis->setLabel(tr("fn (Hz)"));
    m_plotted = QString::fromLatin1(fieldpath::kPayloadMass);
    markCurrent();
    m_autoRange->reset();
    if (r.status == Status::Ok)
        m_status->setText(tr("%1 masses; missing points are unstable").arg(r.points.size()));
    else
        m_status->setText(QString::fromStdString(r.reason.empty() ? statusSentence(r.status) : r.reason));
    m_plot->replot(QCustomPlot::rpQueuedReplot);
}

void SweepView::setSolveResult(const QString& path, const SolveResult& r) {
    const ParameterInfo pi = info(path);
    if (r.ok)
        m_status->setText(tr("%1 = %2 gives fn = %3 (applied; Undo reverts)")
                              .arg(pi.name, units::format(r.value, pi.unit, 6),
                                   units::format(r.fnHz, {QStringLiteral("Hz"), 1.0})));
    else
        m_status->setText(tr("Solve: %1").arg(QString::fromStdString(r.reason)));
}

void SweepView::setMode(Mode m) { m_mode->setCurrentIndex(static_cast<int>(m)); }
SweepView::Mode SweepView::mode() const { return static_cast<Mode>(m_mode->currentIndex()); }
QString SweepView::parameter() const { return m_param->currentData().toString(); }
void SweepView::setParameter(const QString& path) {
    const int i = m_param->findData(path);
    if (i >= 0)
        m_param->setCurrentIndex(i);
}
void SweepView::setRange(double from, double to, int steps) {
    if (mode() == Mode::Load) {
        m_m1->setValue(from);
        m_m2->setValue(to);
        m_loadSteps->setValue(steps);
    } else {
        m_updating = true;
        m_from->setValue(from * m_shownFactor);
        m_to->setValue(to * m_shownFactor);
        m_updating = false;
        m_rangeEdited = true;
        m_steps->setValue(steps);
    }
}
void SweepView::setTargetFn(double hz) { m_target->setValue(hz); }
void SweepView::setWithFrf(bool on) { m_withFrf->setChecked(on); }
QString SweepView::statusText() const { return m_status->text(); }

void SweepView::fit() {
    m_plot->rescaleAxes();
    m_plot->yAxis->setRangeLower(0);
    m_plot->yAxis->setRangeUpper(m_plot->yAxis->range().upper * 1.08 + 1e-9);
    if (m_plot->yAxis2->visible()) {
        m_plot->yAxis2->setRangeLower(0);
        m_plot->yAxis2->setRangeUpper(m_plot->yAxis2->range().upper * 1.08 + 1e-9);
    }
    // The current value is marked: keep it in view.
    if (m_current->visible()) {
        const double x = m_current->point1->coords().x();
        QCPRange xr = m_plot->xAxis->range();
        xr.expand(x);
        m_plot->xAxis->setRange(xr);
    }
}

} // namespace isolab
