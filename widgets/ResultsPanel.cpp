#include "ResultsPanel.h"

#include "PlotStyle.h"
#include "Units.h"

#include <QFormLayout>
#include <QLabel>
#include <QVBoxLayout>

#include <cmath>

namespace isolab {

namespace {
/// Long text (a reason, a long number list) wraps inside the dock instead of widening it: a
/// label's minimum width is otherwise its longest line, which pushes the window off the screen.
/// The tooltip holds the whole text for a word too long for the width.
void makeWrapping(QLabel* l) {
    l->setWordWrap(true);
    l->setMinimumWidth(40);
    l->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
}
void setWrappedText(QLabel* l, const QString& text) {
    // Only a change: each new text re-lays out the panel's wrapped labels (a drag sets every
    // row on every mouse move, most of them unchanged).
    if (l->text() == text)
        return;
    l->setText(text);
    l->setToolTip(text.size() > 40 ? text : QString());
}
} // namespace

ResultsPanel::ResultsPanel(QWidget* parent) : QWidget(parent) {
    auto* lay = new QVBoxLayout(this);
    m_badge = new QLabel(this);
    m_badge->setAlignment(Qt::AlignCenter);
    m_badge->setMinimumHeight(30);
    QFont bf = m_badge->font();
    bf.setBold(true);
    bf.setPointSizeF(bf.pointSizeF() * 1.25);
    m_badge->setFont(bf);
    lay->addWidget(m_badge);

    m_comparison = new QLabel(this);
    m_comparison->setAlignment(Qt::AlignCenter);
    makeWrapping(m_comparison);
    QFont cf = m_comparison->font();
    cf.setPointSizeF(cf.pointSizeF() * 1.1);
    m_comparison->setFont(cf);
    lay->addWidget(m_comparison);

    m_error = new QLabel(this);
    makeWrapping(m_error);
    m_error->setStyleSheet(QStringLiteral("color: #cc0000;"));
    m_error->setVisible(false);
    lay->addWidget(m_error);

    m_form = new QFormLayout;
    m_form->setLabelAlignment(Qt::AlignRight);
    lay->addLayout(m_form);
    addRow("q", tr("Operating point"));
    addRow("stiffness", tr("Stiffness"));
    addRow("fn", tr("Natural frequency (linear)"));
    addRow("fnA", tr("fn at excitation amplitude"));
    addRow("qzs", tr("QZS band"));
    addRow("depth", tr("Well depth"));
    addRow("escape", tr("Escape amplitude"));
    addRow("equilibria", tr("Equilibria in range"));
    lay->addStretch(1);
}

QLabel* ResultsPanel::addRow(const QString& key, const QString& label) {
    auto* v = new QLabel(QStringLiteral("—"), this);
    v->setTextInteractionFlags(Qt::TextSelectableByMouse);
    makeWrapping(v);
    m_form->addRow(label + ":", v);
    m_rows.insert(key, v);
    return v;
}

void ResultsPanel::setExtraRow(const QString& key, const QString& label, const QString& value) {
    QLabel* l = m_rows.value(key);
    if (!l)
        l = addRow(key, label);
    setWrappedText(l, value);
}

QString ResultsPanel::text(const QString& row) const {
    if (row == "badge")
        return m_badge->text();
    if (row == "comparison")
        return m_comparison->text();
    if (row == "error")
        return m_error->isVisible() ? m_error->text() : QString();
    QLabel* l = m_rows.value(row);
    return l ? l->text() : QString();
}

void ResultsPanel::setSummary(const ResultsSummary& s) {
    m_error->setVisible(!s.error.isEmpty());
    setWrappedText(m_error, s.error);
    const QString dash = QStringLiteral("—");
    if (!s.error.isEmpty()) {
        m_badge->setText(tr("INVALID"));
        m_badge->setStyleSheet("background:#777; color:white; border-radius:4px;");
        m_comparison->clear();
        for (QLabel* l : m_rows)
            l->setText(dash);
        return;
    }
    const auto& st = s.statics;
    const QString badge = QString::fromLatin1(toString(st.stability)).toUpper();
    QString color = "#009e73";
    if (st.stability == StabilityClass::Neutral)
        color = "#b58900";
    else if (st.stability == StabilityClass::Unstable)
        color = "#cc0000";
    else if (st.stability == StabilityClass::Bistable)
        color = "#7b3294";
    m_badge->setText(badge);
    m_badge->setStyleSheet(QStringLiteral("background:%1; color:white; border-radius:4px;")
                               .arg(color));

    const auto qu = units::forCoordinate(s.coordinate);
    const auto ku = units::forStiffness(s.coordinate);
    const units::DisplayUnit hz{QStringLiteral("Hz"), 1.0};
    const units::DisplayUnit joule{QStringLiteral("J"), 1.0};
    if (st.operatingPoint) {
        const auto& op = *st.operatingPoint;
        setWrappedText(m_rows["q"], units::format(op.q, qu, 4, s.qResolution));
        m_rows["stiffness"]->setText(units::format(op.stiffness, ku));
        m_rows["fn"]->setText(units::format(op.fnHz, hz));
    } else {
        setWrappedText(m_rows["q"], tr("none stable: %1")
                                        .arg(QString::fromStdString(st.operatingPointReason)));
        m_rows["stiffness"]->setText(dash);
        m_rows["fn"]->setText(dash);
    }
    m_rows["fnA"]->setText(s.fnAtExcitationHz
                               ? tr("%1 at %2").arg(units::format(*s.fnAtExcitationHz, hz),
                                                    units::format(s.excitationAmplitude, qu, 4, s.qResolution))
                               : dash);
    m_rows["qzs"]->setText(st.qzsBand ? QStringLiteral("%1 … %2")
                                            .arg(units::format(st.qzsBand->lo, qu, 4, s.qResolution),
                                                 units::format(st.qzsBand->hi, qu, 4, s.qResolution))
                                      : tr("none"));
    m_rows["depth"]->setText(st.well ? units::format(st.well->depthJ, joule) +
                                           (st.well->barrierIsRangeEnd ? tr(" (to range end)")
                                                                       : QString())
                                     : dash);
    m_rows["escape"]->setText(st.well ? units::format(st.well->escapeAmplitude, qu, 4, s.qResolution) : dash);
    int nStable = 0;
    for (const auto& e : st.equilibria)
        nStable += e.stable;
    m_rows["equilibria"]->setText(tr("%1 (%2 stable)").arg(st.equilibria.size()).arg(nStable));

    const QString orig = s.originalAlone ? units::format(s.originalAlone->fnHz, hz)
                                         : tr("unstable");
    const QString comb = st.operatingPoint ? units::format(st.operatingPoint->fnHz, hz)
                                           : tr("unstable");
    m_comparison->setText(tr("original alone: <b>%1</b> → combined: <b>%2</b>").arg(orig, comb));
}

} // namespace isolab
