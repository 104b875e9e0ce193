#include "AxisTabs.h"

#include "Project.h"
#include "analysis/AxisSummary.hpp"
#include "model/DesignFields.hpp"

#include <QLabel>
#include <QLocale>
#include <QMenu>
#include <QTabBar>
#include <QVBoxLayout>

#include <cmath>

namespace isolab {
namespace {

QString axisName(Axis a) {
    return QString::fromUtf8(toString(a).data());
}

QString num(std::optional<double> v, const QString& unit = {}) {
    if (!v || !std::isfinite(*v))
        return QStringLiteral("—");
    return QLocale().toString(*v, 'g', 4) + (unit.isEmpty() ? QString() : " " + unit);
}

} // namespace

AxisTabs::AxisTabs(Project* project, QWidget* parent)
    : QWidget(parent), m_project(project), m_tabs(new QTabBar(this)), m_summary(new QLabel(this)) {
    setObjectName(QStringLiteral("AxisTabs"));
    m_tabs->setObjectName(QStringLiteral("AxisTabBar"));
    m_tabs->setDrawBase(false);
    m_tabs->setExpanding(false);
    m_summary->setObjectName(QStringLiteral("AxesSummary"));
    m_summary->setTextFormat(Qt::RichText);
    m_summary->setToolTip(tr("3-D summary, linear at each axis's operating point: the mass the "
                             "axis carries, fn, stability, peak transmissibility, isolation "
                             "onset, and T at the axis's lowest excitation frequency (f_min)"));
    m_summary->setWordWrap(true);
    m_summary->setMargin(4);
    // The summary lives in the Results dock (MainWindow places it) with the other numbers;
    // until then, and in a window without that dock, under the tabs.
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 2, 4, 2);
    layout->setSpacing(2);
    layout->addWidget(m_tabs);
    layout->addWidget(m_summary);
    connect(m_tabs, &QTabBar::currentChanged, this, [this](int i) {
        if (m_rebuilding || i < 0)
            return;
        if (const auto a = axisFromString(m_tabs->tabData(i).toString().toStdString()))
            m_project->setCurrentAxis(*a);
    });
    connect(project, &Project::axesChanged, this, &AxisTabs::rebuild);
    connect(project, &Project::designChanged, this, &AxisTabs::updateSummary);
    rebuild();
}

void AxisTabs::rebuild() {
    m_rebuilding = true;
    while (m_tabs->count() > 0)
        m_tabs->removeTab(0);
    if (m_project->isMultiAxis()) {
        const MultiAxisDesign p = *m_project->multiAxisProject();
        for (Axis a : m_project->axes()) {
            const Design d = axisDesign(p, a);
            const int i = m_tabs->addTab(
                tr("Axis %1 (%2)")
                    .arg(axisName(a), QString::fromUtf8(toString(d.payload.orientation).data())));
            m_tabs->setTabData(i, axisName(a));
            if (a == m_project->currentAxis())
                m_tabs->setCurrentIndex(i);
        }
    }
    m_rebuilding = false;
    setVisible(m_project->isMultiAxis());
    m_summary->setVisible(m_project->isMultiAxis());
    updateSummary();
}

void AxisTabs::updateSummary() {
    if (!m_project->isMultiAxis())
        return;
    const MultiAxisDesign p = *m_project->multiAxisProject();
    // One column per axis, one row per quantity: it fits the Results dock's width.
    const QString shownStyle = QStringLiteral(" style=\"background-color:#e8f0fe\"");
    QString head = QStringLiteral("<tr><th></th>");
    QStringList cells[7];
    for (Axis a : m_project->axes()) {
        // The axis shown as the views show it (a drag previews), the others as committed.
        const bool shown = a == m_project->currentAxis();
        Design d = shown ? m_project->design() : axisDesign(p, a);
        AxisSummary s;
        try {
            s = summarizeDesign(d);
        } catch (const std::exception& e) {
            s.reason = e.what();
        }
        head += QStringLiteral("<th align=\"right\"%1>%2</th>")
                    .arg(shown ? shownStyle : QString(), axisName(a));
        const QString values[7] = {
            QLocale().toString(d.payload.mass, 'g', 5) + " kg",
            num(s.fnHz, QStringLiteral("Hz")),
            s.fnHz ? QString::fromUtf8(toString(s.stability)) : tr("unstable"),
            num(s.peakTransmissibility),
            num(s.isolationOnsetHz, QStringLiteral("Hz")),
            num(s.excitationHz, QStringLiteral("Hz")),
            num(s.transmissibilityAtExcitation)};
        for (int r = 0; r < 7; ++r)
            cells[r] << QStringLiteral("<td align=\"right\"%1>%2</td>")
                            .arg(shown ? shownStyle : QString(), values[r]);
    }
    const QString labels[7] = {tr("Mass carried"), tr("fn"),         tr("Stability"),
                               tr("Peak T"),       tr("Isolation from"), tr("f_min"),
                               tr("T(f_min)")};
    QString rows = head + QStringLiteral("</tr>");
    for (int r = 0; r < 7; ++r)
        rows += QStringLiteral("<tr><td>%1</td>%2</tr>").arg(labels[r], cells[r].join(QString()));
    m_summary->setText(tr("<b>3-D summary</b> (linear, at each axis's operating point)"
                          "<table cellspacing=\"0\" cellpadding=\"2\">%1</table>")
                           .arg(rows));
}

void AxisTabs::buildMenu(QMenu* menu) {
    for (Axis a : allAxes()) {
        QAction* add = menu->addAction(tr("Add axis &%1").arg(axisName(a)), this,
                                       [this, a] { m_project->addAxis(a); });
        add->setObjectName(QStringLiteral("addAxis_") + axisName(a));
        auto update = [this, add, a] {
            const auto axes = m_project->axes();
            add->setEnabled(std::find(axes.begin(), axes.end(), a) == axes.end());
        };
        connect(m_project, &Project::axesChanged, add, update);
        connect(m_project, &Project::designChanged, add, update); // a one-axis design's own axis
        update();
    }
    menu->addSeparator();
    QAction* remove = menu->addAction(tr("&Remove axis shown"), this,
                                      [this] { m_project->removeAxis(m_project->currentAxis()); });
    remove->setObjectName(QStringLiteral("removeAxis"));
    auto update = [this, remove] { remove->setEnabled(m_project->axes().size() > 1); };
    connect(m_project, &Project::axesChanged, remove, update);
    update();
}

} // namespace isolab
