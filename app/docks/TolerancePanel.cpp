#include "docks/TolerancePanel.h"

#include "PlotStyle.h"
#include "model/ParamPath.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QFutureWatcher>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QTableWidget>
#include <QTimer>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>

#include <qcustomplot.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace isolab {
namespace {

constexpr int kPathColumn = 0, kDistColumn = 1;

QComboBox* pathCombo(QTableWidget* t, int row) {
    return qobject_cast<QComboBox*>(t->cellWidget(row, kPathColumn));
}

void fillPaths(QComboBox* box, const Design& d, const QString& keep) {
    const QSignalBlocker block(box);
    box->clear();
    for (const auto& p : continuousParameterPaths(d))
        box->addItem(QString::fromStdString(p));
    const int i = box->findText(keep);
    if (i >= 0)
        box->setCurrentIndex(i);
}

} // namespace

TolerancePanel::TolerancePanel(QWidget* parent) : QWidget(parent) {
    setObjectName(QStringLiteral("tolerancePanel"));
    auto* layout = new QVBoxLayout(this);

    m_table = new QTableWidget(0, 2, this);
    m_table->setObjectName(QStringLiteral("toleranceTable"));
    m_table->setHorizontalHeaderLabels({tr("Parameter"), tr("Distribution")});
    m_table->horizontalHeader()->setSectionResizeMode(kPathColumn, QHeaderView::Stretch);
    m_table->horizontalHeader()->setSectionResizeMode(kDistColumn, QHeaderView::Stretch);
    m_table->verticalHeader()->hide();
    m_table->setToolTip(tr("Distribution: normal:SD% (standard deviation relative to the design "
                           "value), uniform:LO:HI (absolute bounds) or uniform:±P%"));
    layout->addWidget(m_table, 1);

    auto* rowButtons = new QHBoxLayout;
    m_add = new QPushButton(tr("Add parameter"), this);
    m_add->setObjectName(QStringLiteral("toleranceAdd"));
    m_remove = new QPushButton(tr("Remove"), this);
    m_remove->setObjectName(QStringLiteral("toleranceRemove"));
    rowButtons->addWidget(m_add);
    rowButtons->addWidget(m_remove);
    rowButtons->addStretch();
    layout->addLayout(rowButtons);

    auto* form = new QFormLayout;
    m_samples = new QSpinBox(this);
    m_samples->setObjectName(QStringLiteral("toleranceSamples"));
    m_samples->setRange(1, 1000000);
    m_samples->setValue(200);
    m_seed = new QSpinBox(this);
    m_seed->setObjectName(QStringLiteral("toleranceSeed"));
    m_seed->setRange(0, std::numeric_limits<int>::max());
    m_seed->setValue(1);
    m_peak = new QCheckBox(tr("Peak transmissibility (harmonic balance; slower)"), this);
    m_peak->setObjectName(QStringLiteral("tolerancePeak"));
    m_peak->setChecked(true);
    form->addRow(tr("Samples"), m_samples);
    form->addRow(tr("Seed"), m_seed);
    form->addRow(QString(), m_peak);
    layout->addLayout(form);

    auto* runRow = new QHBoxLayout;
    m_run = new QPushButton(tr("Run"), this);
    m_run->setObjectName(QStringLiteral("toleranceRun"));
    m_cancel = new QPushButton(tr("Cancel"), this);
    m_cancel->setObjectName(QStringLiteral("toleranceCancel"));
    m_progress = new QProgressBar(this);
    m_progress->setObjectName(QStringLiteral("toleranceProgress"));
    m_progress->setRange(0, 1000);
    m_progress->setTextVisible(false);
    runRow->addWidget(m_run);
    runRow->addWidget(m_cancel);
    runRow->addWidget(m_progress, 1);
    layout->addLayout(runRow);

    m_status = new QLabel(tr("Add the parameters that scatter, then Run."), this);
    m_status->setObjectName(QStringLiteral("toleranceStatus"));
    m_status->setWordWrap(true);
    // Two lines at least: the plots below give way, not the sentence.
    m_status->setMinimumHeight(2 * m_status->fontMetrics().lineSpacing() + 4);
    m_status->setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Minimum);
    layout->addWidget(m_status);

    m_fnPlot = plot::createPlot(this, QStringLiteral("toleranceFnHistogram"), {260, 150});
    m_peakPlot = plot::createPlot(this, QStringLiteral("tolerancePeakHistogram"), {260, 150});
    layout->addWidget(m_fnPlot, 2);
    layout->addWidget(m_peakPlot, 2);

    m_openWorst = new QPushButton(tr("Open the worst sample as a design"), this);
    m_openWorst->setObjectName(QStringLiteral("toleranceOpenWorst"));
    layout->addWidget(m_openWorst);

    connect(m_add, &QPushButton::clicked, this, [this] { addRow(); });
    connect(m_remove, &QPushButton::clicked, this, [this] {
        const int r = m_table->currentRow();
        m_table->removeRow(r >= 0 ? r : m_table->rowCount() - 1);
        updateButtons();
    });
    connect(m_run, &QPushButton::clicked, this, &TolerancePanel::run);
    connect(m_cancel, &QPushButton::clicked, this, &TolerancePanel::cancel);
    connect(m_openWorst, &QPushButton::clicked, this, &TolerancePanel::openWorst);
    updateButtons();
}

TolerancePanel::~TolerancePanel() {
    if (m_watcher) {
        m_cancelFlag->store(true);
        m_watcher->waitForFinished();
    }
}

void TolerancePanel::setDesign(const Design& design) {
    m_design = design;
    for (int r = 0; r < m_table->rowCount(); ++r)
        if (QComboBox* box = pathCombo(m_table, r))
            fillPaths(box, m_design, box->currentText());
}

void TolerancePanel::addRow(const QString& path, const QString& dist) {
    const int r = m_table->rowCount();
    m_table->insertRow(r);
    auto* box = new QComboBox(m_table);
    box->setObjectName(QStringLiteral("toleranceParameter%1").arg(r));
    fillPaths(box, m_design, path);
    m_table->setCellWidget(r, kPathColumn, box);
    m_table->setItem(r, kDistColumn, new QTableWidgetItem(dist));
    m_table->setCurrentCell(r, kDistColumn);
    updateButtons();
}

ToleranceOptions TolerancePanel::options() const {
    ToleranceOptions o;
    for (int r = 0; r < m_table->rowCount(); ++r) {
        const QComboBox* box = pathCombo(m_table, r);
        const QTableWidgetItem* item = m_table->item(r, kDistColumn);
        const std::string path = box ? box->currentText().toStdString() : std::string();
        o.vary.push_back(
            {path,
             parseDistribution(item ? item->text().trimmed().toStdString() : std::string(), path)});
    }
    o.samples = m_samples->value();
    o.seed = std::uint64_t(m_seed->value());
    o.metrics.harmonicBalance = m_peak->isChecked();
    validateTolerance(m_design, o);
    return o;
}

void TolerancePanel::run() {
    if (m_watcher)
        return;
    try {
        m_running = options();
    } catch (const DesignError& e) {
        m_status->setText(tr("Cannot run: %1").arg(QString::fromUtf8(e.what())));
        return;
    }
    m_runningDesign = m_design;
    m_cancelFlag = std::make_shared<std::atomic<bool>>(false);
    m_fraction = std::make_shared<std::atomic<double>>(0.0);
    m_progress->setValue(0);
    m_status->setText(tr("Running %1 samples…").arg(m_running.samples));
    m_watcher = new QFutureWatcher<ToleranceResult>(this);
    connect(m_watcher, &QFutureWatcherBase::finished, this, &TolerancePanel::finish);
    auto* poll = new QTimer(m_watcher);
    poll->setInterval(100);
    connect(poll, &QTimer::timeout, this,
            [this] { m_progress->setValue(int(std::lround(m_fraction->load() * 1000))); });
    poll->start();
    m_watcher->setFuture(QtConcurrent::run(
        [design = m_runningDesign, o = m_running, flag = m_cancelFlag, fraction = m_fraction] {
            Progress p;
            p.cancel = flag.get();
            p.report = [fraction](double f) { fraction->store(f); };
            return isolab::runTolerance(design, o, p);
        }));
    updateButtons();
}

void TolerancePanel::cancel() {
    if (m_cancelFlag)
        m_cancelFlag->store(true);
}

void TolerancePanel::finish() {
    const ToleranceResult r = m_watcher->result();
    m_watcher->deleteLater();
    m_watcher = nullptr;
    ToleranceStudy s;
    s.options = m_running;
    s.samples = r.samples;
    s.summary = summarizeTolerance(r.samples);
    s.status = r.status;
    m_study = std::move(s);
    m_studyDesign = m_runningDesign;
    m_progress->setValue(r.status == Status::Ok ? 1000 : m_progress->value());
    showStudy();
    updateButtons();
    emit studyFinished();
}

void TolerancePanel::showStudy() {
    const ToleranceStudy& s = *m_study;
    const ToleranceSummary& sum = s.summary;
    QString text = tr("Stable fraction <b>%1</b> (%2 of %3 samples stable")
                       .arg(QString::number(sum.stableFraction, 'f', 3))
                       .arg(sum.stableCount)
                       .arg(sum.count);
    if (sum.failedCount)
        text += tr("; %1 could not be built").arg(sum.failedCount);
    text += ")";
    if (s.status == Status::Cancelled)
        text += tr(" — cancelled after %1 of %2 samples").arg(sum.count).arg(s.options.samples);
    if (sum.fnHz.mean)
        text += tr(". fn %1 ± %2 Hz (p5 %3, p95 %4)")
                    .arg(*sum.fnHz.mean, 0, 'g', 4)
                    .arg(sum.fnHz.std.value_or(0), 0, 'g', 3)
                    .arg(*sum.fnHz.p5, 0, 'g', 4)
                    .arg(*sum.fnHz.p95, 0, 'g', 4);
    if (!sum.worst.empty())
        text += tr(". Worst: sample %1").arg(sum.worst.front());
    m_status->setText(text);
    const StableFigures stable = stableFigures(s.samples);
    const std::vector<double>& fn = stable.fnHz;
    const std::vector<double>& peak = stable.peakT;
    drawHistogram(m_fnPlot, fn, tr("Natural frequency fn (Hz), stable samples"));
    drawHistogram(m_peakPlot, peak,
                  s.options.metrics.harmonicBalance ? tr("Peak transmissibility, stable samples")
                                                    : tr("Peak transmissibility (not computed)"));
}

void TolerancePanel::openWorst() {
    if (!m_study || m_study->summary.worst.empty())
        return;
    const std::int64_t i = m_study->summary.worst.front();
    try {
        Design d = toleranceDesign(m_studyDesign, m_study->options, i);
        const QString title =
            tr("%1 — tolerance sample %2").arg(QString::fromStdString(m_studyDesign.title)).arg(i);
        d.title = title.toStdString();
        emit openDesignRequested(d, title);
    } catch (const DesignError& e) {
        m_status->setText(tr("Cannot open sample %1: %2").arg(i).arg(QString::fromUtf8(e.what())));
    }
}

void TolerancePanel::updateButtons() {
    const bool running = m_watcher != nullptr;
    m_run->setEnabled(!running && m_table->rowCount() > 0);
    m_cancel->setEnabled(running);
    m_add->setEnabled(!running);
    m_remove->setEnabled(!running && m_table->rowCount() > 0);
    m_table->setEnabled(!running);
    m_openWorst->setEnabled(!running && m_study && !m_study->summary.worst.empty());
}

void TolerancePanel::drawHistogram(QCustomPlot* plot, const std::vector<double>& values,
                                   const QString& xLabel) {
    plot->clearPlottables();
    plot->xAxis->setLabel(xLabel);
    plot->yAxis->setLabel(QObject::tr("samples"));
    if (values.empty()) {
        plot->replot();
        return;
    }
    const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
    const int bins = std::clamp(int(std::ceil(std::sqrt(double(values.size())))), 1, 40);
    const double width = *hi > *lo ? (*hi - *lo) / bins : std::max(std::abs(*lo) * 1e-3, 1e-12);
    QVector<double> keys(bins), counts(bins, 0);
    for (int b = 0; b < bins; ++b)
        keys[b] = *lo + (b + 0.5) * width;
    for (double v : values)
        counts[std::clamp(int((v - *lo) / width), 0, bins - 1)] += 1;
    auto* bars = new QCPBars(plot->xAxis, plot->yAxis);
    bars->setName(xLabel);
    bars->setWidth(width);
    bars->setPen(QPen(plot::totalColor()));
    QColor fill = plot::totalColor();
    fill.setAlpha(110);
    bars->setBrush(fill);
    bars->setData(keys, counts, true);
    plot->xAxis->setRange(*lo - width, *lo + (bins + 1) * width);
    plot->yAxis->setRange(0, *std::max_element(counts.begin(), counts.end()) * 1.1);
    plot->replot();
}

} // namespace isolab
