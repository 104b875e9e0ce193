#include "TransmissibilityView.h"

#include "AutoRange.h"
#include "PlotExport.h"
#include "PlotStyle.h"
#include "Units.h"
#include "ValueSpinBox.h"
#include "model/DesignFields.hpp"

#include <QCheckBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QMouseEvent>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>
#include <qcustomplot.h>

#include <algorithm>
#include <cmath>

namespace isolab {

namespace {
double toDb(double t) { return 20.0 * std::log10(t); }

/// T at f by log-log interpolation along a branch (in the branch's own order), nullopt outside.
std::optional<double> interpolate(const FrfBranch& b, double f) {
    const auto& x = b.frequencyHz;
    const auto& y = b.transmissibility;
    const std::size_t n = std::min(x.size(), y.size());
    std::optional<double> best;
    for (std::size_t i = 0; i + 1 < n; ++i) {
        const double lo = std::min(x[i], x[i + 1]), hi = std::max(x[i], x[i + 1]);
        if (f < lo || f > hi || !(y[i] > 0) || !(y[i + 1] > 0) || !(lo > 0))
            continue;
        const double s = hi > lo ? (std::log(f) - std::log(x[i])) / (std::log(x[i + 1]) - std::log(x[i])) : 0;
        return std::exp(std::log(y[i]) + s * (std::log(y[i + 1]) - std::log(y[i])));
    }
    if (n == 1 && std::abs(x[0] - f) <= 1e-9 * f)
        best = y[0];
    return best;
}

QString tText(double t, bool db) {
    QString s = QString::number(t, 'g', 3);
    if (db)
        s += QStringLiteral(" (%1 dB)").arg(toDb(t), 0, 'f', 1);
    return s;
}

QLabel* small(const QString& text, QWidget* parent) {
    auto* l = new QLabel(text, parent);
    return l;
}
} // namespace

TransmissibilityView::TransmissibilityView(QWidget* parent) : QWidget(parent) {
    auto* lay = new QVBoxLayout(this);
    lay->setContentsMargins(2, 2, 2, 2);
    lay->setSpacing(2);

    auto* controls = new QHBoxLayout;
    controls->setSpacing(4);
    m_amplitude = new ValueSpinBox(this);
    m_amplitude->setObjectName("amplitude");
    m_amplitude->setRange(1e-9, 1e9);
    m_amplitude->setToolTip(tr("Base excitation amplitude Y (excitation.amplitude)"));
    m_fMin = new ValueSpinBox(this);
    m_fMin->setObjectName("fMin");
    m_fMin->setRange(1e-4, 1e5);
    m_fMin->setSuffix(tr(" Hz"));
    m_fMax = new ValueSpinBox(this);
    m_fMax->setObjectName("fMax");
    m_fMax->setRange(1e-4, 1e5);
    m_fMax->setSuffix(tr(" Hz"));
    m_points = new QSpinBox(this);
    m_points->setObjectName("points");
    m_points->setRange(2, 5000);
    m_points->setToolTip(tr("Number of log-spaced frequencies (excitation.points)"));
    for (QAbstractSpinBox* b : std::initializer_list<QAbstractSpinBox*>{m_amplitude, m_fMin, m_fMax, m_points}) {
        b->setKeyboardTracking(false);
        b->setMinimumWidth(60);
    }
    m_dbBox = new QCheckBox(tr("dB"), this);
    m_timeBox = new QCheckBox(tr("Time domain"), this);
    m_timeBox->setChecked(true);
    m_timeBox->setToolTip(tr("Stepped-sine sweeps up and down (off the GUI thread): jumps and "
                             "hysteresis of the nonlinear system"));
    m_restart = new QPushButton(tr("Run"), this);
    m_restart->setToolTip(tr("Run the time-domain sweep again"));
    m_cancel = new QPushButton(tr("Cancel"), this);
    m_cancel->setEnabled(false);
    m_progress = new QProgressBar(this);
    m_progress->setRange(0, 1000);
    m_progress->setMaximumWidth(140);
    m_progress->setTextVisible(true);
    m_progress->setFormat(QStringLiteral("%p %"));
    m_progress->setVisible(false);
    controls->addWidget(small(tr("Y"), this));
    controls->addWidget(m_amplitude);
    controls->addWidget(small(tr("f"), this));
    controls->addWidget(m_fMin);
    controls->addWidget(small(tr("…"), this));
    controls->addWidget(m_fMax);
    controls->addWidget(small(tr("points"), this));
    controls->addWidget(m_points);
    controls->addWidget(m_dbBox);
    controls->addWidget(m_timeBox);
    controls->addStretch(1);
    lay->addLayout(controls);

    m_plot = plot::createPlot(this, QStringLiteral("transmissibility"));
    lay->addWidget(m_plot, 1);

    auto* bottom = new QHBoxLayout;
    // Readout and status wrap instead of being cut ("down 0.048(", "jump u"); Ignored keeps a
    // long line from widening the window.
    m_readout = new QLabel(this);
    m_readout->setObjectName("readout");
    m_readout->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_readout->setMinimumWidth(0);
    m_readout->setWordWrap(true);
    m_readout->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Minimum);
    m_status = new QLabel(this);
    m_status->setObjectName("status");
    m_status->setStyleSheet(QStringLiteral("color: #555"));
    m_status->setWordWrap(true);
    m_status->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Minimum);
    m_evalFreq = new ValueSpinBox(this);
    m_evalFreq->setObjectName("evaluationFrequency");
    m_evalFreq->setRange(1e-4, 1e5);
    m_evalFreq->setSuffix(tr(" Hz"));
    m_evalFreq->setValue(5.0);
    m_evalFreq->setKeyboardTracking(false);
    m_evalFreq->setToolTip(tr("Excitation frequency at which the results panel reads T (a click "
                              "on the plot sets it)"));
    bottom->addWidget(m_restart);
    bottom->addWidget(m_cancel);
    bottom->addWidget(m_progress);
    bottom->addStretch(1);
    bottom->addWidget(small(tr("T at"), this));
    bottom->addWidget(m_evalFreq);
    lay->addLayout(bottom);
    // The readout and the sweep status get a line each: side by side (and beside the buttons)
    // they were clipped at the default window size.
    lay->addWidget(m_readout);
    lay->addWidget(m_status);

    // Log-log axes.
    m_plot->xAxis->setScaleType(QCPAxis::stLogarithmic);
    m_plot->xAxis->setTicker(QSharedPointer<QCPAxisTickerLog>(new QCPAxisTickerLog));
    m_plot->xAxis->setNumberFormat(QStringLiteral("gb"));
    m_plot->xAxis->setLabel(tr("Frequency (Hz)"));

    m_original = m_plot->addGraph();
    m_original->setName(tr("Original alone (linear)"));
    m_original->setPen(QPen(plot::originalColor(), 1.6));
    m_combined = m_plot->addGraph();
    m_combined->setName(tr("Combined (linear)"));
    m_combined->setPen(QPen(plot::totalColor(), 1.6, Qt::DashLine));
    m_up = m_plot->addGraph();
    m_up->setName(tr("Combined, time, sweep up"));
    m_up->setPen(QPen(plot::addedColor(), 2.0));
    m_up->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssTriangle, plot::addedColor(), 5));
    m_down = m_plot->addGraph();
    m_down->setName(tr("Combined, time, sweep down"));
    m_down->setPen(QPen(plot::stableColor(), 2.0, Qt::DotLine));
    m_down->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssTriangleInverted, plot::stableColor(), 5));
    m_unity = m_plot->addGraph();
    m_unity->setName(tr("T = 1"));
    m_unity->setPen(QPen(QColor(150, 150, 150), 1, Qt::DashDotLine));
    m_unity->removeFromLegend();

    auto makeLine = [this](const QColor& c, Qt::PenStyle style) {
        auto* l = new QCPItemStraightLine(m_plot);
        l->setPen(QPen(c, 1.2, style));
        for (QCPItemPosition* p : {l->point1, l->point2}) {
            p->setTypeX(QCPItemPosition::ptPlotCoords);
            p->setTypeY(QCPItemPosition::ptAxisRectRatio);
        }
        l->point1->setCoords(1, 0);
        l->point2->setCoords(1, 1);
        l->setVisible(false);
        return l;
    };
    auto makeText = [this](const QColor& c) {
        auto* t = new QCPItemText(m_plot);
        t->position->setTypeX(QCPItemPosition::ptPlotCoords);
        t->position->setTypeY(QCPItemPosition::ptAxisRectRatio);
        t->setPositionAlignment(Qt::AlignLeft | Qt::AlignVCenter);
        t->setColor(c);
        t->setBrush(QColor(255, 255, 255, 210));
        t->setPadding(QMargins(3, 1, 3, 1));
        QFont f = t->font();
        f.setPointSizeF(8.5);
        t->setFont(f);
        t->setVisible(false);
        return t;
    };
    // Jumps in one neutral red: which sweep shows which jump depends on hardening/softening.
    m_jumpUpLine = makeLine(plot::unstableColor(), Qt::DashLine);
    m_jumpDownLine = makeLine(plot::unstableColor(), Qt::DashLine);
    m_onsetLine = makeLine(QColor(90, 90, 90), Qt::DotLine);
    m_cursorLine = makeLine(QColor(160, 160, 160), Qt::SolidLine);
    m_jumpUpText = makeText(plot::unstableColor());
    m_jumpDownText = makeText(plot::unstableColor());
    m_onsetText = makeText(QColor(60, 60, 60));

    m_plot->legend->setVisible(true);
    QFont lf = m_plot->legend->font();
    lf.setPointSizeF(8);
    m_plot->legend->setFont(lf);
    m_plot->legend->setIconSize(20, 8);
    // Above the axes in one row: inside, it hid the curves and the "isolation from" label.
    plot::legendAbove(m_plot, 4);
    m_autoRange = new AutoRange(m_plot, [this] { fit(); });
    PlotExport::installContextMenu(m_plot, QStringLiteral("transmissibility"));
    setDb(false);

    connect(m_plot, &QCustomPlot::mouseMove, this, &TransmissibilityView::onMouseMove);
    connect(m_plot, &QCustomPlot::mousePress, this, &TransmissibilityView::onMousePress);
    connect(m_plot, &QCustomPlot::mouseRelease, this, &TransmissibilityView::onMouseRelease);
    connect(m_dbBox, &QCheckBox::toggled, this, &TransmissibilityView::setDb);
    connect(m_timeBox, &QCheckBox::toggled, this, &TransmissibilityView::timeDomainToggled);
    connect(m_cancel, &QPushButton::clicked, this, &TransmissibilityView::cancelRequested);
    connect(m_restart, &QPushButton::clicked, this, &TransmissibilityView::restartRequested);
    auto edited = [this](ValueSpinBox* box, const char* path, double factor) {
        connect(box, &QDoubleSpinBox::valueChanged, this, [this, path, factor](double v) {
            if (!m_updating)
                emit excitationEdited(QString::fromLatin1(path), v / factor);
        });
    };
    edited(m_fMin, fieldpath::kFMin, 1.0);
    edited(m_fMax, fieldpath::kFMax, 1.0);
    connect(m_amplitude, &QDoubleSpinBox::valueChanged, this, [this](double v) {
        if (!m_updating)
            emit excitationEdited(QString::fromLatin1(fieldpath::kAmplitude), v / m_amplitudeFactor);
    });
    connect(m_points, &QSpinBox::valueChanged, this, [this](int n) {
        if (!m_updating)
            emit pointsEdited(n);
    });
    connect(m_evalFreq, &QDoubleSpinBox::valueChanged, this, [this](double f) {
        emit evaluationFrequencyChanged(f);
        m_readout->setText(readoutAt(f));
    });
}

void TransmissibilityView::setExcitation(const Excitation& e, Coordinate coordinate) {
    const auto u = units::forCoordinate(coordinate);
    m_updating = true;
    m_amplitudeFactor = u.factor;
    m_amplitude->setSuffix(QLatin1Char(' ') + u.symbol);
    m_amplitude->setValue(e.amplitude * u.factor);
    m_fMin->setValue(e.fMin);
    m_fMax->setValue(e.fMax);
    m_points->setValue(e.points);
    m_updating = false;
}

void TransmissibilityView::setLinear(const std::optional<FrfResult>& original,
                                     const std::optional<FrfResult>& combined, const QString& reason) {
    m_originalData = original;
    m_combinedData = combined;
    m_linearReason = reason;
    redraw();
}

void TransmissibilityView::setTime(const FrfResult& r) {
    m_timeData = r;
    m_timeMessage.clear();
    redraw();
}

void TransmissibilityView::clearTime(const QString& message) {
    m_timeData.reset();
    m_timeMessage = message;
    redraw();
}

void TransmissibilityView::setProgress(double fraction) {
    const bool busy = fraction >= 0;
    m_progress->setVisible(busy);
    m_cancel->setEnabled(busy);
    if (busy)
        m_progress->setValue(static_cast<int>(std::lround(std::clamp(fraction, 0.0, 1.0) * 1000)));
}

void TransmissibilityView::setDb(bool db) {
    m_db = db;
    if (m_dbBox->isChecked() != db)
        m_dbBox->setChecked(db);
    if (db) {
        m_plot->yAxis->setScaleType(QCPAxis::stLinear);
        m_plot->yAxis->setTicker(QSharedPointer<QCPAxisTicker>(new QCPAxisTicker));
        m_plot->yAxis->setNumberFormat(QStringLiteral("g"));
        m_plot->yAxis->setLabel(tr("Transmissibility (dB)"));
    } else {
        m_plot->yAxis->setScaleType(QCPAxis::stLogarithmic);
        m_plot->yAxis->setTicker(QSharedPointer<QCPAxisTickerLog>(new QCPAxisTickerLog));
        m_plot->yAxis->setNumberFormat(QStringLiteral("gb"));
        m_plot->yAxis->setLabel(tr("Transmissibility |X|/|Y|"));
    }
    if (m_autoRange)
        m_autoRange->reset(); // the y-axis changed units: a hand zoom means nothing now
    if (m_original)
        redraw();
}

bool TransmissibilityView::timeDomainEnabled() const { return m_timeBox->isChecked(); }
double TransmissibilityView::evaluationFrequency() const { return m_evalFreq->value(); }

QVector<QPointF> TransmissibilityView::series(Series s) const {
    const FrfBranch* b = nullptr;
    switch (s) {
    case Series::OriginalLinear: b = m_originalData ? &m_originalData->up : nullptr; break;
    case Series::CombinedLinear: b = m_combinedData ? &m_combinedData->up : nullptr; break;
    case Series::TimeUp: b = m_timeData && m_timeData->hasUp ? &m_timeData->up : nullptr; break;
    case Series::TimeDown: b = m_timeData && m_timeData->hasDown ? &m_timeData->down : nullptr; break;
    }
    QVector<QPointF> out;
    if (b)
        for (std::size_t i = 0; i < b->frequencyHz.size() && i < b->transmissibility.size(); ++i)
            out.push_back({b->frequencyHz[i], b->transmissibility[i]});
    return out;
}

void TransmissibilityView::redraw() {
    double fLo = 0, fHi = 0, tLo = 0, tHi = 0;
    bool any = false;
    auto fill = [&](QCPGraph* g, const FrfBranch* b) {
        QVector<double> x, y;
        if (b)
            for (std::size_t i = 0; i < b->frequencyHz.size() && i < b->transmissibility.size(); ++i) {
                const double f = b->frequencyHz[i], t = b->transmissibility[i];
                if (!(f > 0) || !(t > 0) || !std::isfinite(t))
                    continue;
                x.push_back(f);
                y.push_back(m_db ? toDb(t) : t);
                if (!any) {
                    fLo = fHi = f;
                    tLo = tHi = t;
                    any = true;
                }
                fLo = std::min(fLo, f);
                fHi = std::max(fHi, f);
                tLo = std::min(tLo, t);
                tHi = std::max(tHi, t);
            }
        // Sorted by frequency: the down sweep is stored from high to low.
        g->setData(x, y, false);
    };
    fill(m_original, m_originalData ? &m_originalData->up : nullptr);
    fill(m_combined, m_combinedData ? &m_combinedData->up : nullptr);
    fill(m_up, m_timeData && m_timeData->hasUp ? &m_timeData->up : nullptr);
    fill(m_down, m_timeData && m_timeData->hasDown ? &m_timeData->down : nullptr);

    m_hasData = any;
    if (any) {
        const double one = m_db ? 0.0 : 1.0;
        m_unity->setData({fLo, fHi}, {one, one});
        m_fLo = fLo;
        m_fHi = fHi;
        m_tLo = tLo;
        m_tHi = tHi;
    } else {
        m_unity->data()->clear();
    }
    if (m_autoRange->isAuto())
        fit();

    const FrfSummary* ts = m_timeData ? &m_timeData->summary : nullptr;
    const auto up = ts ? ts->jumpUpHz : std::nullopt;
    const auto down = ts ? ts->jumpDownHz : std::nullopt;
    // Jump labels at different heights so both read when the hysteresis is narrow; their tops
    // inside the axes.
    placeMarker(m_jumpDownLine, m_jumpDownText, down,
                tr("jump down ↓ %1 Hz").arg(down.value_or(0), 0, 'g', 4), 0.02);
    placeMarker(m_jumpUpLine, m_jumpUpText, up, tr("jump up ↑ %1 Hz").arg(up.value_or(0), 0, 'g', 4),
                0.16);
    std::optional<double> onset;
    if (m_combinedData)
        onset = m_combinedData->summary.isolationOnsetHz;
    placeMarker(m_onsetLine, m_onsetText, onset,
                tr("isolation from %1 Hz").arg(onset.value_or(0), 0, 'g', 4), 0.97);

    QStringList status;
    if (!m_linearReason.isEmpty())
        status << m_linearReason;
    if (m_timeData) {
        int bad = 0;
        for (const FrfBranch* b : {&m_timeData->up, &m_timeData->down})
            bad += static_cast<int>(std::count(b->converged.begin(), b->converged.end(), false));
        if (m_timeData->status != Status::Ok)
            status << tr("time domain: %1").arg(QString::fromStdString(
                          m_timeData->reason.empty() ? statusSentence(m_timeData->status) : m_timeData->reason));
        if (bad > 0)
            status << tr("%1 points not converged").arg(bad);
        if (!up && !down && m_timeData->status == Status::Ok)
            status << tr("no jump in range");
    } else if (!m_timeMessage.isEmpty()) {
        status << m_timeMessage;
    }
    m_status->setText(status.join(QStringLiteral(" · ")));
    m_readout->setText(readoutAt(m_evalFreq->value()));
    m_plot->replot(QCustomPlot::rpQueuedReplot);
}

void TransmissibilityView::fit() {
    if (!m_hasData)
        return;
    m_plot->xAxis->setRange(m_fLo, m_fHi);
    // Every plotted point in view (the lowest T of a bistable design's curves included), T = 1
    // always in view.
    const double lo = std::min(m_tLo, 0.8), hi = std::max(m_tHi, 1.2);
    if (m_db)
        m_plot->yAxis->setRange(toDb(lo) - 3, toDb(hi) + 3);
    else
        m_plot->yAxis->setRange(lo / 1.5, hi * 1.8);
}

void TransmissibilityView::placeMarker(QCPItemStraightLine* line, QCPItemText* text,
                                       std::optional<double> fHz, const QString& label,
                                       double yFraction) {
    const bool show = fHz && *fHz > 0;
    line->setVisible(show);
    text->setVisible(show);
    if (!show)
        return;
    line->point1->setCoords(*fHz, 0);
    line->point2->setCoords(*fHz, 1);
    text->setText(label);
    // Right of the line, or left of it where the label would run past the axes ("jump u").
    const QMargins pad = text->padding();
    const double width = QFontMetricsF(text->font()).horizontalAdvance(label) + pad.left() +
                         pad.right() + 2;
    const double x = m_plot->xAxis->coordToPixel(*fHz);
    const bool left = x + 4 + width > m_plot->axisRect()->right();
    // Near the bottom the label hangs above its point, elsewhere below it.
    const Qt::Alignment v = yFraction > 0.5 ? Qt::AlignBottom : Qt::AlignTop;
    text->setPositionAlignment((left ? Qt::AlignRight : Qt::AlignLeft) | v);
    text->position->setCoords(left ? *fHz / 1.03 : *fHz * 1.03, yFraction);
}

QString TransmissibilityView::readoutAt(double f) const {
    QStringList parts;
    auto add = [&](const QString& name, const std::optional<FrfResult>& r, bool down) {
        if (!r)
            return;
        const FrfBranch& b = down ? r->down : r->up;
        if (down ? !r->hasDown : !r->hasUp)
            return;
        if (auto t = interpolate(b, f))
            parts << QStringLiteral("%1 %2").arg(name, tText(*t, m_db));
    };
    add(tr("original"), m_originalData, false);
    add(tr("combined"), m_combinedData, false);
    add(tr("up"), m_timeData, false);
    add(tr("down"), m_timeData, true);
    if (parts.isEmpty())
        return {};
    return tr("T at %1 Hz: %2").arg(f, 0, 'g', 4).arg(parts.join(QStringLiteral(" · ")));
}

QString TransmissibilityView::statusText() const { return m_status->text(); }
QString TransmissibilityView::readoutText() const { return m_readout->text(); }

std::optional<double> TransmissibilityView::frequencyAt(const QPointF& pixel) const {
    const double f = m_plot->xAxis->pixelToCoord(pixel.x());
    if (!(f > 0) || !std::isfinite(f) || !m_plot->axisRect()->rect().contains(pixel.toPoint()))
        return std::nullopt;
    return f;
}

void TransmissibilityView::onMouseMove(QMouseEvent* e) {
    // Hover previews T under the cursor; the "T at" box keeps what was clicked.
    const auto f = e->buttons() == Qt::NoButton ? frequencyAt(e->position()) : std::nullopt;
    if (!f) {
        m_cursorLine->setVisible(false);
        m_readout->setText(readoutAt(m_evalFreq->value()));
    } else {
        m_cursorLine->setVisible(true);
        m_cursorLine->point1->setCoords(*f, 0);
        m_cursorLine->point2->setCoords(*f, 1);
        m_readout->setText(readoutAt(*f));
    }
    m_plot->replot(QCustomPlot::rpQueuedReplot);
}

void TransmissibilityView::onMousePress(QMouseEvent* e) {
    m_leftPressed = e->button() == Qt::LeftButton;
    m_pressPos = e->position();
    // A right-click picks the frequency too (before its menu opens), so the readout and the
    // "T at" box never disagree.
    if (e->button() == Qt::RightButton)
        if (const auto f = frequencyAt(e->position()))
            m_evalFreq->setValue(units::roundSignificant(*f, 3));
}

void TransmissibilityView::onMouseRelease(QMouseEvent* e) {
    // A left click (not a pan) sets the frequency of the "T at" box.
    if (m_leftPressed && e->button() == Qt::LeftButton &&
        (e->position() - m_pressPos).manhattanLength() <= 3)
        if (const auto f = frequencyAt(e->position()))
            m_evalFreq->setValue(units::roundSignificant(*f, 3));
    m_leftPressed = false;
}

} // namespace isolab
