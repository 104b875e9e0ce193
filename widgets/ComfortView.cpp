#include "ComfortView.h"

#include "PlotExport.h"
#include "PlotStyle.h"

#include <QComboBox>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSplitter>
#include <QTableWidget>
#include <QTimer>
#include <QVBoxLayout>
#include <qcustomplot.h>

#include <cmath>

namespace isolab {
namespace {

QString g(double v, int digits = 3) { return QString::number(v, 'g', digits); }

QString className(const std::optional<int>& c) {
    return c ? QString::fromStdString(vcClassNames()[std::size_t(*c)]) : QObject::tr("none");
}

void logAxes(QCustomPlot* p) {
    for (QCPAxis* a : {p->xAxis, p->yAxis}) {
        a->setScaleType(QCPAxis::stLogarithmic);
        QSharedPointer<QCPAxisTickerLog> t(new QCPAxisTickerLog);
        a->setTicker(t);
        a->setNumberFormat(QStringLiteral("gb"));
        a->setNumberPrecision(3);
    }
}

void legendTopRight(QCustomPlot* p) {
    p->legend->setVisible(true);
    QFont lf = p->legend->font();
    lf.setPointSizeF(8);
    p->legend->setFont(lf);
    p->axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignTop | Qt::AlignRight);
}

QCPGraph* addCurve(QCustomPlot* p, const QString& name, const QPen& pen,
                   const std::vector<double>& x, const std::vector<double>& y, double scale = 1) {
    QVector<double> xs, ys;
    for (std::size_t i = 0; i < x.size() && i < y.size(); ++i)
        if (y[i] > 0 && std::isfinite(y[i])) { // a log axis cannot show zero
            xs << x[i];
            ys << y[i] * scale;
        }
    QCPGraph* gr = p->addGraph();
    gr->setName(name);
    gr->setPen(pen);
    gr->setData(xs, ys, true);
    return gr;
}

/// The plot's title element (created on first use).
QCPTextElement* titleOf(QCustomPlot* p) {
    if (p->plotLayout()->rowCount() > 1)
        if (auto* t = qobject_cast<QCPTextElement*>(p->plotLayout()->element(0, 0)))
            return t;
    p->plotLayout()->insertRow(0);
    auto* t = new QCPTextElement(p, QString(), QFont(p->font().family(), 9, QFont::Bold));
    p->plotLayout()->addElement(0, 0, t);
    return t;
}

} // namespace

ComfortView::ComfortView(QWidget* parent) : QWidget(parent) {
    auto* lay = new QHBoxLayout(this);
    lay->setContentsMargins(2, 2, 2, 2);
    auto* split = new QSplitter(Qt::Horizontal, this);
    lay->addWidget(split);

    // Figures and the spectrum table.
    auto* side = new QWidget(split);
    auto* sl = new QVBoxLayout(side);
    sl->setContentsMargins(0, 0, 0, 0);
    auto* wl = new QHBoxLayout;
    wl->addWidget(new QLabel(tr("Weighting"), side));
    m_weighting = new QComboBox(side);
    m_weighting->setObjectName("comfortWeighting");
    m_weighting->addItem(tr("Auto (Wk vertical, Wd horizontal)"));
    m_weighting->addItem(tr("Wk (vertical)"));
    m_weighting->addItem(tr("Wd (horizontal)"));
    m_weighting->setToolTip(tr("ISO 2631-1 frequency weighting of the acceleration"));
    wl->addWidget(m_weighting, 1);
    sl->addLayout(wl);
    m_figures = new QLabel(side);
    m_figures->setObjectName("comfortFigures");
    m_figures->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_figures->setWordWrap(true);
    sl->addWidget(m_figures);
    m_time = new QLabel(side);
    m_time->setObjectName("comfortTime");
    m_time->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_time->setWordWrap(true);
    sl->addWidget(m_time);
    auto* run = new QHBoxLayout;
    m_progress = new QProgressBar(side);
    m_progress->setRange(0, 1000);
    m_progress->setMaximumHeight(14);
    m_progress->setTextVisible(false);
    m_progress->setVisible(false);
    m_cancel = new QPushButton(tr("Cancel"), side);
    m_cancel->setObjectName("comfortCancel");
    m_cancel->setToolTip(tr("Stop the time-domain run"));
    m_cancel->setEnabled(false);
    m_run = new QPushButton(tr("Run again"), side);
    m_run->setObjectName("comfortRun");
    m_run->setToolTip(tr("Start the time-domain run now"));
    run->addWidget(m_progress, 1);
    run->addWidget(m_cancel);
    run->addWidget(m_run);
    sl->addLayout(run);

    auto* tableTitle = new QLabel(tr("<b>Floor spectrum</b> (base acceleration PSD)"), side);
    sl->addWidget(tableTitle);
    m_table = new QTableWidget(0, 2, side);
    m_table->setObjectName("comfortSpectrum");
    m_table->setHorizontalHeaderLabels({tr("f (Hz)"), tr("S ((m/s²)²/Hz)")});
    m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    m_table->verticalHeader()->setDefaultSectionSize(20);
    m_table->setToolTip(tr("One-sided PSD of the base acceleration; log-log between points, zero "
                           "outside them. Each edit is one undo step."));
    sl->addWidget(m_table, 1);
    m_editMessage = new QLabel(side);
    m_editMessage->setObjectName("comfortEditMessage");
    m_editMessage->setWordWrap(true);
    m_editMessage->setStyleSheet(QStringLiteral("color: #b00020"));
    sl->addWidget(m_editMessage);
    auto* buttons = new QGridLayout;
    m_addRow = new QPushButton(tr("Add point"), side);
    m_addRow->setObjectName("comfortAddPoint");
    m_removeRow = new QPushButton(tr("Remove point"), side);
    m_removeRow->setObjectName("comfortRemovePoint");
    m_import = new QPushButton(tr("Import CSV…"), side);
    m_import->setObjectName("comfortImport");
    m_import->setToolTip(tr("Read f_hz, S pairs from a CSV file"));
    m_addSpectrum = new QPushButton(tr("Add floor spectrum"), side);
    m_addSpectrum->setObjectName("comfortAddSpectrum");
    m_removeSpectrum = new QPushButton(tr("Remove spectrum"), side);
    m_removeSpectrum->setObjectName("comfortRemoveSpectrum");
    buttons->addWidget(m_addRow, 0, 0);
    buttons->addWidget(m_removeRow, 0, 1);
    buttons->addWidget(m_import, 1, 0);
    buttons->addWidget(m_removeSpectrum, 1, 1);
    buttons->addWidget(m_addSpectrum, 2, 0, 1, 2);
    sl->addLayout(buttons);
    split->addWidget(side);

    m_spectra = plot::createPlot(split, QStringLiteral("comfortSpectra"), {260, 180});
    logAxes(m_spectra);
    m_spectra->xAxis->setLabel(tr("f (Hz)"));
    m_spectra->yAxis->setLabel(tr("acceleration PSD ((m/s²)²/Hz)"));
    legendTopRight(m_spectra);
    PlotExport::installContextMenu(m_spectra, QStringLiteral("comfort-spectra"));
    split->addWidget(m_spectra);

    m_vc = plot::createPlot(split, QStringLiteral("comfortVc"), {260, 180});
    logAxes(m_vc);
    m_vc->xAxis->setLabel(tr("one-third-octave band (Hz)"));
    m_vc->yAxis->setLabel(tr("rms velocity (µm/s)"));
    legendTopRight(m_vc);
    PlotExport::installContextMenu(m_vc, QStringLiteral("comfort-vc"));
    split->addWidget(m_vc);
    split->setStretchFactor(0, 0);
    split->setStretchFactor(1, 1);
    split->setStretchFactor(2, 1);

    connect(m_weighting, &QComboBox::currentIndexChanged, this, [this] { emit weightingChanged(); });
    connect(m_cancel, &QPushButton::clicked, this, &ComfortView::cancelRequested);
    connect(m_run, &QPushButton::clicked, this, &ComfortView::runRequested);
    connect(m_import, &QPushButton::clicked, this, &ComfortView::importRequested);
    connect(m_addSpectrum, &QPushButton::clicked, this, &ComfortView::addSpectrumRequested);
    connect(m_removeSpectrum, &QPushButton::clicked, this, &ComfortView::removeSpectrumRequested);
    connect(m_table, &QTableWidget::itemChanged, this, [this] {
        if (!m_filling)
            tableEdited();
    });
    connect(m_addRow, &QPushButton::clicked, this, [this] {
        // A new last point one octave above the last one, at its level: a valid spectrum.
        const int n = m_table->rowCount();
        double f = 1, s = 1e-3;
        if (n > 0) {
            f = m_table->item(n - 1, 0)->text().toDouble() * 2;
            s = m_table->item(n - 1, 1)->text().toDouble();
        }
        m_filling = true;
        m_table->insertRow(n);
        setRow(n, f, s);
        m_filling = false;
        tableEdited();
    });
    connect(m_removeRow, &QPushButton::clicked, this, [this] {
        int row = m_table->currentRow();
        if (row < 0)
            row = m_table->rowCount() - 1;
        if (row < 0)
            return;
        m_filling = true;
        m_table->removeRow(row);
        m_filling = false;
        tableEdited();
    });
    setSpectrum(std::nullopt);
    clearLinear(tr("No random excitation."));
}

std::optional<Weighting> ComfortView::weightingChoice() const {
    switch (m_weighting->currentIndex()) {
    case 1: return Weighting::Wk;
    case 2: return Weighting::Wd;
    default: return std::nullopt;
    }
}

void ComfortView::setRow(int row, double f, double s) {
    m_table->setItem(row, 0, new QTableWidgetItem(QString::number(f, 'g', 6)));
    m_table->setItem(row, 1, new QTableWidgetItem(QString::number(s, 'g', 6)));
}

void ComfortView::setSpectrum(const std::optional<RandomExcitation>& r) {
    m_filling = true;
    m_table->setRowCount(0);
    if (r) {
        m_table->setRowCount(int(r->psd.size()));
        for (int i = 0; i < int(r->psd.size()); ++i)
            setRow(i, r->psd[std::size_t(i)][0], r->psd[std::size_t(i)][1]);
    }
    m_filling = false;
    m_table->setEnabled(r.has_value());
    m_addRow->setEnabled(r.has_value());
    m_removeRow->setEnabled(r.has_value() && r->psd.size() > 2);
    m_import->setEnabled(true);
    m_removeSpectrum->setEnabled(r.has_value());
    m_addSpectrum->setVisible(!r.has_value());
    m_editMessage->clear();
}

void ComfortView::tableEdited() {
    std::vector<std::array<double, 2>> psd;
    for (int i = 0; i < m_table->rowCount(); ++i) {
        bool okF = false, okS = false;
        const QTableWidgetItem* fi = m_table->item(i, 0);
        const QTableWidgetItem* si = m_table->item(i, 1);
        const double f = fi ? fi->text().toDouble(&okF) : 0;
        const double s = si ? si->text().toDouble(&okS) : 0;
        if (!okF || !okS) {
            emit spectrumRefused(tr("row %1: expected two numbers f (Hz) and S").arg(i + 1));
            return;
        }
        psd.push_back({f, s});
    }
    RandomExcitation check;
    check.psd = psd;
    try {
        validateRandomExcitation(check);
    } catch (const DesignError& e) {
        emit spectrumRefused(QString::fromStdString(e.what()));
        return;
    }
    // After the editor has closed: the edit rebuilds this table (the design changed).
    QTimer::singleShot(0, this, [this, psd] { emit spectrumEdited(psd); });
}

void ComfortView::showEditMessage(const QString& text) { m_editMessage->setText(text); }

void ComfortView::setLinear(const ComfortResult& r, double fnHz) {
    const QString w = r.weighting == Weighting::Wk ? QStringLiteral("Wk") : QStringLiteral("Wd");
    m_figures->setText(
        tr("<table cellspacing=\"2\">"
           "<tr><td>fn</td><td align=\"right\"><b>%1 Hz</b></td></tr>"
           "<tr><td>a<sub>w</sub> floor (%2)</td><td align=\"right\">%3 m/s²</td></tr>"
           "<tr><td>a<sub>w</sub> payload</td><td align=\"right\"><b>%4 m/s²</b></td></tr>"
           "<tr><td>SEAT</td><td align=\"right\"><b>%5 %</b></td></tr>"
           "<tr><td>stroke rms</td><td align=\"right\">%6 mm</td></tr>"
           "<tr><td>VC class</td><td align=\"right\"><b>%7</b> (floor %8)</td></tr></table>")
            .arg(g(fnHz), w, g(r.baseWeightedRms), g(r.payloadWeightedRms), g(r.seatPercent),
                 g(r.strokeRms * 1000), className(r.vc.payloadClass), className(r.vc.baseClass)));
    drawSpectra(m_spectra, r);
    drawVc(m_vc, r);
}

void ComfortView::clearLinear(const QString& reason) {
    m_figures->setText(reason.toHtmlEscaped());
    for (QCustomPlot* p : {m_spectra, m_vc}) {
        p->clearGraphs();
        p->replot();
    }
}

void ComfortView::setTime(const std::optional<ComfortTime>& t, const QString& note) {
    if (!t) {
        m_time->setText(note.toHtmlEscaped());
        return;
    }
    if (t->status != Status::Ok && t->status != Status::Escaped) { // cancelled, unstable, invalid
        m_time->setText(tr("Time domain: %1").arg(QString::fromStdString(t->reason)).toHtmlEscaped());
        return;
    }
    QString text = tr("<b>Time domain</b> (%1 s at %2 Hz)<br>").arg(g(t->duration), g(t->sampleRate, 4));
    if (t->escaped) {
        text += tr("<b style=\"color:#b00020\">Escaped</b>: %1; largest stroke %2 mm")
                    .arg(QString::fromStdString(t->reason).toHtmlEscaped(), g(t->strokeMax * 1000));
    } else {
        text += tr("a<sub>w</sub> %1 m/s², SEAT %2 %<br>VDV %3 m/s<sup>1.75</sup>, crest factor %4"
                   "<br>largest stroke %5 mm")
                    .arg(g(t->payloadWeightedRms), g(t->seatPercent), g(t->vdv), g(t->crestFactor),
                         g(t->strokeMax * 1000));
    }
    if (!note.isEmpty())
        text += QStringLiteral("<br><i>%1</i>").arg(note.toHtmlEscaped());
    m_time->setText(text);
}

void ComfortView::setProgress(double fraction) {
    const bool busy = fraction >= 0;
    m_progress->setVisible(busy);
    m_cancel->setEnabled(busy);
    if (busy)
        m_progress->setValue(int(std::lround(fraction * 1000)));
}

QString ComfortView::figuresText() const { return m_figures->text(); }
QString ComfortView::timeText() const { return m_time->text(); }

void ComfortView::drawSpectra(QCustomPlot* p, const ComfortResult& r) {
    p->clearGraphs();
    const ComfortSpectra& s = r.spectra;
    const QString w = r.weighting == Weighting::Wk ? QStringLiteral("Wk") : QStringLiteral("Wd");
    QPen thinBase(plot::originalColor(), 1, Qt::DashLine), thinPay(plot::totalColor(), 1, Qt::DashLine);
    addCurve(p, tr("floor"), thinBase, s.frequencyHz, s.base);
    addCurve(p, tr("payload"), thinPay, s.frequencyHz, s.payload);
    addCurve(p, tr("floor, %1-weighted").arg(w), QPen(plot::originalColor(), 2), s.frequencyHz,
             s.baseWeighted);
    addCurve(p, tr("payload, %1-weighted").arg(w), QPen(plot::totalColor(), 2), s.frequencyHz,
             s.payloadWeighted);
    p->rescaleAxes();
    // Eight decades below the largest value are enough; the isolated tail goes further.
    double top = 0;
    for (double v : s.base)
        top = std::max(top, v);
    for (double v : s.payload)
        top = std::max(top, v);
    if (top > 0)
        p->yAxis->setRange(top * 1e-8, top * 3);
    titleOf(p)->setText(tr("a_w payload %1 m/s², SEAT %2 %").arg(g(r.payloadWeightedRms), g(r.seatPercent)));
    p->replot();
}

void ComfortView::drawVc(QCustomPlot* p, const ComfortResult& r) {
    p->clearGraphs();
    p->clearItems();
    const auto& names = vcClassNames();
    std::vector<double> fl;
    for (double f = 1; f <= 80.01; f *= std::pow(10.0, 0.05))
        fl.push_back(f);
    for (int c = 0; c < int(names.size()); ++c) {
        std::vector<double> v;
        for (double f : fl)
            v.push_back(vcLimit(c, f));
        QCPGraph* gr = addCurve(p, QString::fromStdString(names[std::size_t(c)]),
                                QPen(QColor(150, 150, 150), 1, Qt::DotLine), fl, v, 1e6);
        gr->removeFromLegend();
        // Name each line at its right end.
        auto* label = new QCPItemText(p);
        label->position->setCoords(80, vcLimit(c, 80) * 1e6);
        label->setPositionAlignment(Qt::AlignRight | Qt::AlignBottom);
        label->setText(QString::fromStdString(names[std::size_t(c)]));
        label->setColor(QColor(120, 120, 120));
        label->setFont(QFont(p->font().family(), 7));
    }
    QCPGraph* base = addCurve(p, tr("floor (%1)").arg(className(r.vc.baseClass)),
                              QPen(plot::originalColor(), 1.5), r.vc.bandsHz, r.vc.baseVelocityRms, 1e6);
    base->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCircle, 5));
    QCPGraph* pay = addCurve(p, tr("payload (%1)").arg(className(r.vc.payloadClass)),
                             QPen(plot::totalColor(), 2), r.vc.bandsHz, r.vc.payloadVelocityRms, 1e6);
    pay->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, 5));
    double lo = 1e9, hi = 0;
    for (const auto* v : {&r.vc.baseVelocityRms, &r.vc.payloadVelocityRms})
        for (double x : *v)
            if (x > 0) {
                lo = std::min(lo, x * 1e6);
                hi = std::max(hi, x * 1e6);
            }
    p->xAxis->setRange(0.9, 90);
    p->yAxis->setRange(std::min(lo, 0.5) / 2, std::max(hi, 400.0) * 2);
    titleOf(p)->setText(r.vc.payloadClass
                            ? tr("Payload meets %1 (floor: %2)").arg(className(r.vc.payloadClass),
                                                                     className(r.vc.baseClass))
                            : tr("Payload meets no VC class (floor: %1)").arg(className(r.vc.baseClass)));
    p->replot();
}

} // namespace isolab
