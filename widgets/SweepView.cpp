#include "SweepView.h"

#include "PlotExport.h"
#include "PlotStyle.h"
#include "ValueSpinBox.h"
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
        b->setToolTip(tr("SI units"));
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

    m_plot = new QCustomPlot(this);
    m_plot->setObjectName("sweep");
    plot::applyStyle(m_plot);
    m_plot->setMinimumSize(300, 180);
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
    m_plot->legend->setVisible(false); // shown with the first result: no empty box
    QFont lf = m_plot->legend->font();
    lf.setPointSizeF(8);
    m_plot->legend->setFont(lf);
    m_plot->axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignTop | Qt::AlignRight);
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
    QStringList paths;
    for (const std::string& p : parameterPaths(d))
        paths << QString::fromStdString(p);
    QStringList old;
    for (int i = 0; i < m_param->count(); ++i)
        old << m_param->itemText(i);
    if (paths != old) {
        const QString keep = m_param->currentText();
        const QSignalBlocker block(m_param);
        m_param->clear();
        m_param->addItems(paths);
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
            onParameterPicked();
    }
    if (massChanged) {
        m_m1->setValue(d.payload.mass * 0.5);
        m_m2->setValue(d.payload.mass * 1.5);
    }
    markCurrent();
    m_plot->replot(QCustomPlot::rpQueuedReplot);
}

void SweepView::onParameterPicked() {
    if (!m_hasDesign || m_param->currentText().isEmpty())
        return;
    try {
        const double v = getParameter(m_design, m_param->currentText().toStdString());
        const auto [a, b] = defaultRange(v);
        m_from->setValue(a);
        m_to->setValue(b);
    } catch (const std::exception&) {
    }
}

void SweepView::markCurrent() {
    double v = 0;
    bool ok = m_hasDesign;
    if (ok) {
        try {
            v = mode() == Mode::Load ? m_design.payload.mass
                                     : getParameter(m_design, m_param->currentText().toStdString());
        } catch (const std::exception&) {
            ok = false;
        }
    }
    m_current->setVisible(ok);
    if (ok) {
        m_current->point1->setCoords(v, 0);
        m_current->point2->setCoords(v, 1);
    }
}

void SweepView::run() {
    if (mode() == Mode::Load)
        emit loadRequested(m_m1->value(), m_m2->value(), m_loadSteps->value());
    else
        emit sweepRequested(m_param->currentText(), m_from->value(), m_to->value(),
                            m_steps->value(), m_withFrf->isChecked());
}

void SweepView::solve() { emit solveRequested(m_param->currentText(), m_target->value()); }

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
    for (const SweepPoint& p : r.points) {
        if (p.ok && p.stable) {
            x << p.value;
            y << p.fnHz;
            ++stable;
        } else {
            ux << p.value;
            uy << 0.0;
        }
        if (p.peakTransmissibility) {
            tx << p.value;
            ty << *p.peakTransmissibility;
        }
    }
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
    m_plot->xAxis->setLabel(QString::fromStdString(r.param) + tr(" (SI)"));
    m_plot->yAxis->setLabel(tr("fn (Hz)"));
    m_plot->rescaleAxes();
    m_plot->yAxis->setRangeLower(0);
    m_plot->yAxis->setRangeUpper(m_plot->yAxis->range().upper * 1.08 + 1e-9);
    if (!tx.isEmpty()) {
        m_plot->yAxis2->setRangeLower(0);
        m_plot->yAxis2->setRangeUpper(m_plot->yAxis2->range().upper * 1.08);
    }
    markCurrent();
    if (r.status == "ok")
        m_status->setText(tr("%1 values, %2 stable").arg(r.points.size()).arg(stable));
    else
        m_status->setText(QString::fromStdString(r.status));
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
    m_plot->rescaleAxes();
    m_plot->yAxis->setRangeLower(0);
    m_plot->yAxis->setRangeUpper(m_plot->yAxis->range().upper * 1.08 + 1e-9);
    markCurrent();
    if (r.status == "ok")
        m_status->setText(tr("%1 masses; missing points are unstable").arg(r.points.size()));
    else
        m_status->setText(QString::fromStdString(r.status));
    m_plot->replot(QCustomPlot::rpQueuedReplot);
}

void SweepView::setSolveResult(const QString& path, const SolveResult& r) {
    if (r.ok)
        m_status->setText(tr("%1 = %2 gives fn = %3 Hz (applied; Undo reverts)")
                              .arg(path)
                              .arg(r.value, 0, 'g', 6)
                              .arg(r.fnHz, 0, 'g', 4));
    else
        m_status->setText(tr("Solve: %1").arg(QString::fromStdString(r.reason)));
}

void SweepView::setMode(Mode m) { m_mode->setCurrentIndex(static_cast<int>(m)); }
SweepView::Mode SweepView::mode() const { return static_cast<Mode>(m_mode->currentIndex()); }
QString SweepView::parameter() const { return m_param->currentText(); }
void SweepView::setParameter(const QString& path) { m_param->setCurrentText(path); }
void SweepView::setRange(double from, double to, int steps) {
    if (mode() == Mode::Load) {
        m_m1->setValue(from);
        m_m2->setValue(to);
        m_loadSteps->setValue(steps);
    } else {
        m_from->setValue(from);
        m_to->setValue(to);
        m_steps->setValue(steps);
    }
}
void SweepView::setTargetFn(double hz) { m_target->setValue(hz); }
void SweepView::setWithFrf(bool on) { m_withFrf->setChecked(on); }
QString SweepView::statusText() const { return m_status->text(); }

} // namespace isolab
