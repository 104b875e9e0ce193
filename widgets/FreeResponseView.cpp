#include "FreeResponseView.h"

#include "AutoRange.h"

#include "PlotExport.h"
#include "PlotStyle.h"
#include "Units.h"
#include "ValueSpinBox.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QVBoxLayout>
#include <qcustomplot.h>

#include <cmath>

namespace isolab {

FreeResponseView::FreeResponseView(QWidget* parent) : QWidget(parent) {
    auto* lay = new QVBoxLayout(this);
    lay->setContentsMargins(2, 2, 2, 2);
    lay->setSpacing(2);
    auto* top = new QHBoxLayout;
    m_initial = new ValueSpinBox(this);
    m_initial->setObjectName("initialDisplacement");
    m_initial->setRange(0, 1e9);
    m_initial->setSpecialValueText(tr("auto"));
    m_initial->setKeyboardTracking(false);
    m_initial->setMinimumWidth(90);
    m_initial->setToolTip(tr("Initial displacement from the operating point; auto: a quarter of "
                             "the well's escape amplitude, at most a tenth of the range"));
    top->addWidget(new QLabel(tr("Initial displacement"), this));
    top->addWidget(m_initial);
    m_summary = new QLabel(this);
    m_summary->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_summary->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
    m_summary->setWordWrap(true);
    top->addWidget(m_summary, 1);
    lay->addLayout(top);

    m_plot = plot::createPlot(this, QStringLiteral("freeResponse"));
    lay->addWidget(m_plot, 1);
    m_original = m_plot->addGraph();
    m_original->setName(tr("Original alone"));
    m_original->setPen(QPen(plot::originalColor(), 1.5));
    m_combined = m_plot->addGraph();
    m_combined->setName(tr("Combined"));
    m_combined->setPen(QPen(plot::totalColor(), 2));
    m_plot->xAxis->setLabel(tr("t (s)"));
    m_plot->legend->setVisible(true);
    m_autoRange = new AutoRange(m_plot, [this] {
        m_plot->rescaleAxes();
        const QCPRange y = m_plot->yAxis->range();
        const double pad = std::max(std::abs(y.upper), std::abs(y.lower)) * 1.08;
        if (pad > 0)
            m_plot->yAxis->setRange(-pad, pad);
    });
    QFont lf = m_plot->legend->font();
    lf.setPointSizeF(8);
    m_plot->legend->setFont(lf);
    m_plot->axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignTop | Qt::AlignRight);
    PlotExport::installContextMenu(m_plot, QStringLiteral("free-response"));

    connect(m_initial, &QDoubleSpinBox::valueChanged, this,
            [this](double v) { emit initialDisplacementChanged(v / m_factor); });
}

double FreeResponseView::initialDisplacement() const { return m_initial->value() / m_factor; }

void FreeResponseView::setUsedInitial(double si) {
    m_initial->setSpecialValueText(tr("auto (%1)").arg(si * m_factor, 0, 'g', 3));
}

void FreeResponseView::setData(const std::optional<FreeResponse>& original, double originalQop,
                               const std::optional<FreeResponse>& combined, double combinedQop,
                               Coordinate coordinate, const QString& reason) {
    const auto u = units::forCoordinate(coordinate);
    if (u.factor != m_factor) {
        const QSignalBlocker block(m_initial);
        m_initial->setValue(m_initial->value() / m_factor * u.factor);
        m_factor = u.factor;
    }
    m_initial->setSuffix(QLatin1Char(' ') + u.symbol);
    m_plot->yAxis->setLabel(tr("q − q_op (%1)").arg(u.symbol));
    auto fill = [&](QCPGraph* g, const std::optional<FreeResponse>& r, double qop) {
        QVector<double> t, q;
        if (r)
            for (std::size_t i = 0; i < r->t.size() && i < r->q.size(); ++i) {
                t.push_back(r->t[i]);
                q.push_back((r->q[i] - qop) * u.factor);
            }
        g->setData(t, q, true);
    };
    fill(m_original, original, originalQop);
    fill(m_combined, combined, combinedQop);
    auto describe = [](const QString& name, const std::optional<FreeResponse>& r) {
        if (!r)
            return QString();
        if (r->status != Status::Ok)
            return QStringLiteral("%1: %2").arg(name, QString::fromStdString(r->reason.empty() ? statusSentence(r->status) : r->reason));
        QString s = name + QStringLiteral(": ");
        s += r->periodS ? tr("T = %1 s (%2 Hz)").arg(*r->periodS, 0, 'g', 4).arg(1.0 / *r->periodS, 0, 'g', 4)
                        : tr("no period");
        if (r->logDecrement)
            s += tr(", δ = %1 (ζ ≈ %2)")
                     .arg(*r->logDecrement, 0, 'g', 3)
                     .arg(*r->logDecrement / std::sqrt(4 * M_PI * M_PI + *r->logDecrement * *r->logDecrement), 0, 'g', 3);
        return s;
    };
    QStringList parts;
    for (const QString& p : {describe(tr("original"), original), describe(tr("combined"), combined)})
        if (!p.isEmpty())
            parts << p;
    if (!reason.isEmpty())
        parts << reason;
    m_summary->setText(parts.join(QStringLiteral("   ·   ")));
    m_autoRange->dataChanged(); // re-fits unless the user zoomed by hand
}

void FreeResponseView::clear(const QString& reason) {
    m_original->data()->clear();
    m_combined->data()->clear();
    m_summary->setText(reason);
    m_plot->replot(QCustomPlot::rpQueuedReplot);
}

QString FreeResponseView::summaryText() const { return m_summary->text(); }

} // namespace isolab
