#include "docks/ForceTableDialog.h"

#include "Project.h"
#include "PointsCsv.h"
#include "ProjectFile.h"
#include "Units.h"
#include "model/ElementPath.hpp"
#include "model/Model.hpp"

#include <QDialogButtonBox>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include <cmath>
#include <set>

namespace isolab {
namespace {
// A cell keeps the exact SI value it was filled with: a point whose text was not edited comes
// back bit for bit (12 digits of text would round 0.03 m to 30 mm and back to 0.03000000000000001).
constexpr int kSiRole = Qt::UserRole + 1;
constexpr int kTextRole = Qt::UserRole + 2;

QTableWidgetItem* cell(double si, double factor) {
    const QString text = QString::number(si * factor, 'g', 12);
    auto* it = new QTableWidgetItem(text);
    it->setData(kSiRole, si);
    it->setData(kTextRole, text);
    return it;
}
} // namespace

ForceTableDialog::ForceTableDialog(Project* project, const QString& elementPath, QWidget* parent)
    : QDialog(parent), m_project(project), m_path(elementPath) {
    setObjectName("ForceTableDialog");
    setWindowTitle(tr("Force table points — %1").arg(elementPath));
    const Coordinate c = project->committedDesign().payload.coordinate;
    const units::DisplayUnit q = units::forCoordinate(c);
    const units::DisplayUnit f = units::forQuantity(Quantity::Force, c);
    m_qFactor = q.factor;
    m_fFactor = f.factor;

    auto* lay = new QVBoxLayout(this);
    auto* hint = new QLabel(tr("Measured force-deflection points, q increasing. The curve between "
                               "them is a monotone cubic; its integral is the potential."),
                            this);
    hint->setWordWrap(true);
    lay->addWidget(hint);
    m_table = new QTableWidget(0, 2, this);
    m_table->setHorizontalHeaderLabels({tr("q (%1)").arg(q.symbol), tr("F (%1)").arg(f.symbol)});
    m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    lay->addWidget(m_table, 1);

    auto* row = new QHBoxLayout;
    auto* add = new QPushButton(tr("&Add row"), this);
    auto* remove = new QPushButton(tr("&Remove rows"), this);
    auto* import = new QPushButton(tr("&Import CSV…"), this);
    add->setObjectName("addRow");
    remove->setObjectName("removeRows");
    import->setObjectName("importCsv");
    import->setToolTip(tr("Two columns q, F in SI units (m or rad, N or N·m); a header line is "
                          "skipped. Replaces the rows; nothing changes before OK."));
    row->addWidget(add);
    row->addWidget(remove);
    row->addWidget(import);
    row->addStretch(1);
    lay->addLayout(row);
    connect(add, &QPushButton::clicked, this, &ForceTableDialog::addRow);
    connect(remove, &QPushButton::clicked, this, &ForceTableDialog::removeRows);
    connect(import, &QPushButton::clicked, this, &ForceTableDialog::chooseCsv);

    m_error = new QLabel(this);
    m_error->setWordWrap(true);
    m_error->setStyleSheet(QStringLiteral("color:#cc0000;"));
    m_error->setVisible(false);
    lay->addWidget(m_error);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    connect(buttons, &QDialogButtonBox::accepted, this, &ForceTableDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &ForceTableDialog::reject);
    lay->addWidget(buttons);

    Design d = project->committedDesign();
    if (const ElementData* e = element(d))
        setPoints(e->points);
    resize(420, 480);
}

ElementData* ForceTableDialog::element(Design& d) const {
    try {
        const auto parts = splitElementPath(m_path.toStdString());
        ElementData* e = parts && parts->rest.empty() ? findElement(d, parts->element) : nullptr;
        const ElementType* t = e ? findElementType(e->type) : nullptr;
        return t && t->extra == ElementExtra::Table ? e : nullptr; // the element may have changed type meanwhile
    } catch (const DesignError&) {
        return nullptr;
    }
}

QString ForceTableDialog::errorText() const {
    return m_error->isHidden() ? QString() : m_error->text();
}

void ForceTableDialog::showError(const QString& message) {
    m_error->setText(message);
    m_error->setVisible(!message.isEmpty());
}

void ForceTableDialog::setPoints(const std::vector<std::array<double, 2>>& pts) {
    m_table->setRowCount(0);
    m_table->setRowCount(static_cast<int>(pts.size()));
    for (int r = 0; r < static_cast<int>(pts.size()); ++r) {
        const auto& p = pts[static_cast<std::size_t>(r)];
        m_table->setItem(r, 0, cell(p[0], m_qFactor));
        m_table->setItem(r, 1, cell(p[1], m_fFactor));
    }
}

void ForceTableDialog::addRow() {
    // A new row continues the table by the last step, so it is valid as it stands.
    std::vector<std::array<double, 2>> pts;
    QString why;
    const int n = m_table->rowCount();
    double q = 0, f = 0;
    if (points(&pts, &why) && n >= 2) {
        q = 2 * pts[n - 1][0] - pts[n - 2][0];
        f = 2 * pts[n - 1][1] - pts[n - 2][1];
    } else if (n == 1 && points(&pts, &why)) {
        q = pts[0][0] + 0.001;
        f = pts[0][1];
    }
    m_table->insertRow(n);
    m_table->setItem(n, 0, cell(q, m_qFactor));
    m_table->setItem(n, 1, cell(f, m_fFactor));
    m_table->setCurrentCell(n, 0);
}

void ForceTableDialog::removeRows() {
    std::set<int> rows;
    for (const QModelIndex& i : m_table->selectionModel()->selectedIndexes())
        rows.insert(i.row());
    if (rows.empty() && m_table->currentRow() >= 0)
        rows.insert(m_table->currentRow());
    for (auto it = rows.rbegin(); it != rows.rend(); ++it)
        m_table->removeRow(*it);
}

void ForceTableDialog::chooseCsv() {
    const QString file = QFileDialog::getOpenFileName(this, tr("Import force table"), {},
                                                      tr("CSV files (*.csv *.txt);;All files (*)"));
    if (!file.isEmpty())
        importCsv(file);
}

bool ForceTableDialog::importCsv(const QString& file) {
    try {
        setPoints(ProjectFile::readPointsCsv(file));
        showError({});
        return true;
    } catch (const ProjectFileError& e) {
        showError(tr("Not imported: %1").arg(e.message()));
        return false;
    }
}

bool ForceTableDialog::points(std::vector<std::array<double, 2>>* out, QString* why) const {
    out->clear();
    for (int r = 0; r < m_table->rowCount(); ++r) {
        double v[2] = {0, 0};
        for (int c = 0; c < 2; ++c) {
            const QTableWidgetItem* it = m_table->item(r, c);
            const double factor = c == 0 ? m_qFactor : m_fFactor;
            if (it && it->text() == it->data(kTextRole).toString()) {
                v[c] = it->data(kSiRole).toDouble();
                continue;
            }
            bool ok = false;
            v[c] = it ? it->text().trimmed().toDouble(&ok) / factor : 0.0;
            if (!ok || !std::isfinite(v[c])) {
                *why = tr("row %1, %2: \"%3\" is not a number")
                           .arg(r + 1)
                           .arg(c == 0 ? QStringLiteral("q") : QStringLiteral("F"))
                           .arg(it ? it->text() : QString());
                return false;
            }
        }
        out->push_back({v[0], v[1]});
    }
    return true;
}

void ForceTableDialog::accept() {
    std::vector<std::array<double, 2>> pts;
    QString why;
    if (!points(&pts, &why)) {
        showError(tr("Refused: %1").arg(why));
        return;
    }
    if (pts.size() < 2) {
        showError(tr("Refused: a force table needs at least 2 points, got %1").arg(pts.size()));
        return;
    }
    for (std::size_t i = 1; i < pts.size(); ++i)
        if (!(pts[i][0] > pts[i - 1][0])) {
            showError(tr("Refused: row %1: q must increase from one point to the next").arg(i + 1));
            return;
        }
    Design d = m_project->committedDesign();
    ElementData* e = element(d);
    if (!e) {
        showError(tr("Refused: %1 is no longer a force table").arg(m_path));
        return;
    }
    if (e->points == pts) {
        QDialog::accept();
        return;
    }
    e->points = pts;
    e->pointsFile.clear(); // the edited points are written into the project file
    bool wasValid = true, isValid = true;
    try {
        Model::build(m_project->committedDesign());
    } catch (const DesignError&) {
        wasValid = false;
    }
    try {
        Model::build(d);
    } catch (const DesignError& err) {
        isValid = false;
        why = QString::fromStdString(err.what());
    }
    if (wasValid && !isValid) {
        showError(tr("Refused: %1").arg(why));
        return;
    }
    m_project->editDesign(d, tr("Edit force table points (%1)").arg(pts.size()));
    QDialog::accept();
}

} // namespace isolab
