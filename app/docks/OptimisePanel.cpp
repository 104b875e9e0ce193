#include "docks/OptimisePanel.h"

#include "DesignText.h"
#include "Project.h"
#include "cli/CliTable.h"
#include "model/ParamPath.hpp"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFutureWatcher>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QTableWidget>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>

#include <cmath>

namespace isolab {
namespace {

/// The constraint kinds the "add" row offers: the text before the limit, and a default limit.
struct ConstraintChoice {
    const char* label;
    const char* prefix;
    const char* limit; ///< nullptr: no limit (stable)
};
// The texts parseConstraint reads: the combo builds one of them and the table keeps the text.
constexpr ConstraintChoice kChoices[] = {
    {"stable (not bistable)", "stable", nullptr},
    {"fn ≥ F (Hz)", "fn>=", "0.8"},
    {"fn ≤ F (Hz)", "fn<=", "1.5"},
    {"well depth ≥ J", "well_depth>=", "0.1"},
    {"escape amplitude ≥ M", "escape_amplitude>=", "0.01"},
    {"QZS band half-width ≥ M", "qzs_band>=", "0.005"},
    {"stroke ≤ M (harmonic balance)", "stroke<=", "0.02"},
    {"fn ≤ F over masses M1..M2 kg", "load:", "60..100:fn<=1.2"},
};

QString num(double v, int digits = 6) {
    return std::isfinite(v) ? QString::number(v, 'g', digits) : QStringLiteral("—");
}
QString num(const std::optional<double>& v, int digits = 6) {
    return v ? num(*v, digits) : QStringLiteral("—");
}

QDoubleSpinBox* boundBox(double value) {
    auto* s = new QDoubleSpinBox;
    s->setDecimals(6);
    s->setRange(-1e9, 1e9);
    s->setMinimumWidth(40);
    s->setValue(value);
    s->setFrame(false);
    s->setButtonSymbols(QAbstractSpinBox::NoButtons);
    s->setKeyboardTracking(false);
    return s;
}

QTableWidgetItem* readOnly(const QString& text) {
    auto* it = new QTableWidgetItem(text);
    it->setFlags(it->flags() & ~Qt::ItemIsEditable);
    return it;
}

} // namespace

OptimisePanel::OptimisePanel(Project* project, QWidget* parent)
    : QWidget(parent), m_project(project) {
    // Two columns in the low, wide bottom dock: the set-up on the left, Run and the result
    // beside it on the right.
    auto* columns = new QHBoxLayout(this);
    auto* top = new QVBoxLayout;
    auto* right = new QVBoxLayout;
    columns->addLayout(top, 1);
    columns->addLayout(right, 1);

    // Parameters.
    auto* paramBox = new QGroupBox(tr("Parameters"), this);
    auto* pl = new QVBoxLayout(paramBox);
    auto* pick = new QHBoxLayout;
    m_paramCombo = new QComboBox(paramBox);
    m_paramCombo->setObjectName(QStringLiteral("optimiseParameter"));
    m_paramCombo->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    m_paramCombo->setMinimumContentsLength(12);
    m_addParam = new QPushButton(tr("Add"), paramBox);
    m_removeParam = new QPushButton(tr("Remove"), paramBox);
    pick->addWidget(m_paramCombo, 1);
    pick->addWidget(m_addParam);
    pick->addWidget(m_removeParam);
    pl->addLayout(pick);
    m_params = new QTableWidget(0, 4, paramBox);
    m_params->setHorizontalHeaderLabels({tr("Parameter"), tr("Low"), tr("High"), tr("Unit")});
    m_params->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
    m_params->verticalHeader()->hide();
    m_params->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_params->setMinimumHeight(60);
    m_params->setMaximumHeight(110);
    pl->addWidget(m_params);
    top->addWidget(paramBox);

    // Objective and constraints.
    auto* goalBox = new QGroupBox(tr("Objective and constraints"), this);
    auto* gl = new QVBoxLayout(goalBox);
    auto* objRow = new QHBoxLayout;
    m_objective = new QComboBox(goalBox);
    m_objective->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    m_objective->setMinimumContentsLength(10);
    m_objective->addItem(tr("fn: linear natural frequency"), QStringLiteral("fn"));
    m_objective->addItem(tr("peak T (harmonic balance)"), QStringLiteral("peak_t"));
    m_objective->addItem(tr("T at a frequency (harmonic balance)"), QStringLiteral("t_at"));
    m_objective->addItem(tr("SEAT % (random excitation)"), QStringLiteral("seat"));
    m_objectiveHz = new QDoubleSpinBox(goalBox);
    m_objectiveHz->setRange(0.001, 1000);
    m_objectiveHz->setDecimals(2);
    m_objectiveHz->setValue(5);
    m_objectiveHz->setSuffix(QStringLiteral(" Hz"));
    m_objectiveHz->setEnabled(false);
    m_budget = new QSpinBox(goalBox);
    m_budget->setRange(10, 100000);
    m_budget->setValue(200);
    m_budget->setToolTip(tr("Evaluation budget of the whole search"));
    objRow->addWidget(new QLabel(tr("Minimise"), goalBox));
    objRow->addWidget(m_objective, 1);
    objRow->addWidget(m_objectiveHz);
    gl->addLayout(objRow);
    auto* addRow = new QHBoxLayout;
    m_constraintKind = new QComboBox(goalBox);
    m_constraintKind->setObjectName(QStringLiteral("optimiseConstraintKind"));
    m_constraintKind->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    m_constraintKind->setMinimumContentsLength(10);
    for (const auto& c : kChoices)
        m_constraintKind->addItem(tr(c.label), QString::fromLatin1(c.prefix));
    m_constraintLimit = new QLineEdit(goalBox);
    m_constraintLimit->setPlaceholderText(tr("limit"));
    m_constraintLimit->setMaximumWidth(110);
    m_constraintLimit->setMinimumWidth(50);
    m_addConstraint = new QPushButton(tr("Add"), goalBox);
    m_removeConstraint = new QPushButton(tr("Remove"), goalBox);
    addRow->addWidget(m_constraintKind, 1);
    addRow->addWidget(m_constraintLimit);
    addRow->addWidget(m_addConstraint);
    addRow->addWidget(m_removeConstraint);
    gl->addLayout(addRow);
    m_constraints = new QTableWidget(0, 1, goalBox);
    m_constraints->setHorizontalHeaderLabels({tr("Constraint (editable)")});
    m_constraints->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
    m_constraints->verticalHeader()->hide();
    m_constraints->setMinimumHeight(60);
    m_constraints->setMaximumHeight(100);
    gl->addWidget(m_constraints);
    top->addWidget(goalBox);
    top->addStretch(1);

    // Run, progress, result.
    auto* runRow = new QHBoxLayout;
    m_run = new QPushButton(tr("Run"), this);
    m_cancel = new QPushButton(tr("Cancel"), this);
    m_apply = new QPushButton(tr("Apply optimum"), this);
    m_progress = new QProgressBar(this);
    m_progress->setRange(0, 1000);
    m_progress->setTextVisible(false);
    m_progress->setMaximumHeight(14);
    runRow->addWidget(m_run);
    runRow->addWidget(m_cancel);
    runRow->addWidget(m_progress, 1);
    auto* resultBox = new QGroupBox(tr("Result"), this);
    auto* rl = new QVBoxLayout(resultBox);
    right->addWidget(resultBox);
    rl->addLayout(runRow);
    m_status =
        new QLabel(tr("Pick the parameters, the objective and the constraints, then Run."), this);
    m_status->setWordWrap(true);
    m_status->setTextInteractionFlags(Qt::TextSelectableByMouse);
    rl->addWidget(m_status);
    m_result = new QTableWidget(0, 3, this);
    m_result->setHorizontalHeaderLabels({QString(), tr("Design at Run"), tr("Optimum")});
    m_result->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    m_result->setWordWrap(true);
    m_result->verticalHeader()->hide();
    m_result->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_result->setMinimumHeight(110);
    rl->addWidget(m_result, 1);
    auto* applyRow = new QHBoxLayout;
    applyRow->addWidget(new QLabel(tr("Budget"), this));
    applyRow->addWidget(m_budget);
    applyRow->addWidget(new QLabel(tr("evaluations"), this));
    applyRow->addStretch(1);
    applyRow->addWidget(m_apply);
    rl->addLayout(applyRow);

    connect(m_addParam, &QPushButton::clicked, this,
            [this] { addParameter(m_paramCombo->currentData().toString()); });
    connect(m_removeParam, &QPushButton::clicked, this, [this] {
        if (m_params->currentRow() >= 0)
            m_params->removeRow(m_params->currentRow());
        updateButtons();
    });
    connect(m_objective, &QComboBox::currentIndexChanged, this, [this] {
        m_objectiveHz->setEnabled(m_objective->currentData().toString() == QLatin1String("t_at"));
    });
    connect(m_constraintKind, &QComboBox::currentIndexChanged, this, [this](int i) {
        const char* limit = kChoices[std::size_t(std::max(0, i))].limit;
        m_constraintLimit->setEnabled(limit != nullptr);
        m_constraintLimit->setText(limit ? QString::fromLatin1(limit) : QString());
    });
    m_constraintLimit->setEnabled(false);
    connect(m_addConstraint, &QPushButton::clicked, this, &OptimisePanel::addConstraint);
    connect(m_constraintLimit, &QLineEdit::returnPressed, this, &OptimisePanel::addConstraint);
    connect(m_removeConstraint, &QPushButton::clicked, this, [this] {
        if (m_constraints->currentRow() >= 0)
            m_constraints->removeRow(m_constraints->currentRow());
    });
    connect(m_run, &QPushButton::clicked, this, &OptimisePanel::run);
    connect(m_cancel, &QPushButton::clicked, this, &OptimisePanel::cancel);
    connect(m_apply, &QPushButton::clicked, this, &OptimisePanel::apply);
    if (m_project)
        connect(m_project, &Project::designChanged, this, &OptimisePanel::refreshPaths);
    refreshPaths();
    updateButtons();
}

OptimisePanel::~OptimisePanel() {
    if (m_stop)
        m_stop->store(true);
    if (m_watcher)
        m_watcher->waitForFinished();
}

void OptimisePanel::refreshPaths() {
    // Not on every move of a drag: the committed design it lists does not change until the
    // release (the tolerance page skips previews the same way).
    if (!m_project || m_project->isPreviewing())
        return;
    const Design& d = m_project->committedDesign();
    QStringList paths;
    for (const auto& p : continuousParameterPaths(d))
        paths << QString::fromStdString(p);
    QStringList shown;
    for (int i = 0; i < m_paramCombo->count(); ++i)
        shown << m_paramCombo->itemData(i).toString();
    if (shown == paths) {
        for (int i = 0; i < m_paramCombo->count(); ++i) // names may change (rename)
            m_paramCombo->setItemText(i, paths[i] + QStringLiteral(" — ") +
                                             DesignText::parameterTitle(d, paths[i]));
        return;
    }
    const QString current = m_paramCombo->currentData().toString();
    m_paramCombo->clear();
    for (const auto& p : paths)
        m_paramCombo->addItem(p + QStringLiteral(" — ") + DesignText::parameterTitle(d, p), p);
    if (const int i = m_paramCombo->findData(current); i >= 0)
        m_paramCombo->setCurrentIndex(i);
}

void OptimisePanel::addParameter(const QString& path) {
    if (!m_project || path.isEmpty())
        return;
    for (int r = 0; r < m_params->rowCount(); ++r)
        if (m_params->item(r, 0)->data(Qt::UserRole).toString() == path)
            return; // already there
    const Design& d = m_project->committedDesign();
    double v = 0;
    try {
        v = getParameter(d, path.toStdString());
    } catch (const DesignError&) {
        return;
    }
    // Default bounds: half to one and a half times the value (±1 about zero).
    const double lo = v != 0 ? std::min(0.5 * v, 1.5 * v) : -1;
    const double hi = v != 0 ? std::max(0.5 * v, 1.5 * v) : 1;
    const int r = m_params->rowCount();
    m_params->insertRow(r);
    auto* name = readOnly(DesignText::parameterTitle(d, path) + QStringLiteral(" (") + path + ")");
    name->setData(Qt::UserRole, path);
    m_params->setItem(r, 0, name);
    m_params->setCellWidget(r, 1, boundBox(lo));
    m_params->setCellWidget(r, 2, boundBox(hi));
    m_params->setItem(r, 3, readOnly(cli::parameterUnit(d, path)));
    m_params->resizeColumnToContents(3);
    updateButtons();
}

void OptimisePanel::addConstraint() {
    const int i = m_constraintKind->currentIndex();
    if (i < 0)
        return;
    const ConstraintChoice& c = kChoices[std::size_t(i)];
    const QString text =
        QString::fromLatin1(c.prefix) + (c.limit ? m_constraintLimit->text().trimmed() : QString());
    try {
        (void)parseConstraint(text.toStdString());
    } catch (const OptimizeSpecError& e) {
        m_status->setText(tr("Constraint not added: %1").arg(QString::fromUtf8(e.what())));
        return;
    }
    const int r = m_constraints->rowCount();
    m_constraints->insertRow(r);
    m_constraints->setItem(r, 0, new QTableWidgetItem(text));
    m_status->clear();
}

OptimizeProblem OptimisePanel::problem() const {
    OptimizeProblem p;
    for (int r = 0; r < m_params->rowCount(); ++r) {
        OptParameter par;
        par.path = m_params->item(r, 0)->data(Qt::UserRole).toString().toStdString();
        par.lo = static_cast<QDoubleSpinBox*>(m_params->cellWidget(r, 1))->value();
        par.hi = static_cast<QDoubleSpinBox*>(m_params->cellWidget(r, 2))->value();
        p.parameters.push_back(par);
    }
    QString obj = m_objective->currentData().toString();
    if (obj == QLatin1String("t_at"))
        obj += ':' + QString::number(m_objectiveHz->value(), 'g', 12);
    p.objective = parseObjective(obj.toStdString());
    for (int r = 0; r < m_constraints->rowCount(); ++r)
        if (auto* it = m_constraints->item(r, 0); it && !it->text().trimmed().isEmpty())
            p.constraints.push_back(parseConstraint(it->text().trimmed().toStdString()));
    p.maxEvaluations = m_budget->value();
    return p;
}

void OptimisePanel::run() {
    if (!m_project || m_watcher)
        return;
    OptimisationRun pending;
    pending.start = m_project->committedDesign();
    try {
        pending.problem = problem();
        checkProblem(pending.start, pending.problem);
    } catch (const std::exception& e) {
        m_status->setText(tr("Cannot run: %1").arg(QString::fromUtf8(e.what())));
        return;
    }
    m_pending = pending;
    auto stop = std::make_shared<std::atomic<bool>>(false);
    m_stop = stop;
    Progress progress;
    progress.cancel = stop.get();
    QPointer<QProgressBar> bar = m_progress;
    progress.report = [bar](double f) {
        QMetaObject::invokeMethod(
            bar,
            [bar, f] {
                if (bar)
                    bar->setValue(int(f * 1000));
            },
            Qt::QueuedConnection);
    };
    auto* watcher = new QFutureWatcher<OptimizeResult>(this);
    m_watcher = watcher;
    connect(watcher, &QFutureWatcherBase::finished, this, [this, watcher] {
        watcher->deleteLater();
        m_watcher = nullptr;
        if (m_pending) {
            m_pending->result = watcher->result();
            m_last = std::move(m_pending);
            m_pending.reset();
        }
        m_progress->setValue(0);
        showResult();
        updateButtons();
        emit runFinished();
    });
    m_status->setText(tr("Searching…"));
    m_progress->setValue(0);
    const Design design = pending.start;
    const OptimizeProblem prob = pending.problem;
    watcher->setFuture(QtConcurrent::run([design, prob, progress, stop] {
        try {
            return optimizeDesign(design, prob, progress);
        } catch (const std::exception& e) {
            OptimizeResult r;
            r.status = Status::Invalid;
            r.reason = e.what();
            return r;
        }
    }));
    updateButtons();
}

void OptimisePanel::cancel() {
    if (m_stop)
        m_stop->store(true);
}

void OptimisePanel::apply() {
    if (!m_project || !m_last || m_last->result.values.empty())
        return;
    QList<ParamChange> changes;
    for (std::size_t i = 0; i < m_last->problem.parameters.size(); ++i)
        changes.append({m_last->problem.parameters[i].path, m_last->result.values[i]});
    QString error;
    if (!m_project->setParameters(changes, tr("Apply optimum"), &error))
        m_status->setText(tr("Refused: %1").arg(error));
}

void OptimisePanel::showResult() {
    m_result->setRowCount(0);
    updateButtons();
    if (!m_last || !m_project)
        return;
    const OptimisationRun& run = *m_last;
    const OptimizeResult& r = run.result;
    const Design& now = m_project->committedDesign();
    m_status->setText(tr("%1 after %2 evaluations (%3 s)%4")
                          .arg(QString::fromUtf8(statusSentence(r.status)))
                          .arg(r.evaluations)
                          .arg(r.seconds, 0, 'f', 2)
                          .arg(r.reason.empty()
                                   ? QString()
                                   : QStringLiteral(": ") + QString::fromStdString(r.reason)));
    // The design the search started from (the current one when Run was pressed), evaluated
    // the same way, beside the optimum.
    const OptEvaluation& cur = r.atStart;
    auto add = [this](const QString& label, const QString& a, const QString& b) {
        const int row = m_result->rowCount();
        m_result->insertRow(row);
        m_result->setItem(row, 0, readOnly(label));
        m_result->setItem(row, 1, readOnly(a));
        m_result->setItem(row, 2, readOnly(b));
    };
    for (std::size_t i = 0; i < run.problem.parameters.size(); ++i) {
        const QString path = QString::fromStdString(run.problem.parameters[i].path);
        const QString unit = cli::parameterUnit(now, path);
        double v = std::nan("");
        try {
            v = getParameter(run.start, path.toStdString());
        } catch (const DesignError&) {
        }
        add(DesignText::parameterTitle(now, path) + (unit.isEmpty() ? "" : " (" + unit + ")"),
            num(v, 8), i < r.values.size() ? num(r.values[i], 8) : QStringLiteral("—"));
    }
    const QString objUnit = QString::fromStdString(objectiveUnit(run.problem.objective));
    add(tr("Objective %1%2")
            .arg(QString::fromStdString(toText(run.problem.objective)),
                 objUnit.isEmpty() ? QString() : " (" + objUnit + ")"),
        num(cur.objective), num(r.atOptimum.objective));
    auto margin = [](const ConstraintValue& c) {
        if (c.text == "stable")
            return QString::fromStdString(c.note) + (c.satisfied ? " ✓" : " ✗");
        return tr("%1 (margin %2) %3")
            .arg(num(c.value), num(c.margin, 3),
                 c.satisfied ? QStringLiteral("✓") : QStringLiteral("✗"));
    };
    for (std::size_t i = 0; i < r.atOptimum.constraints.size(); ++i) {
        const ConstraintValue& c = r.atOptimum.constraints[i];
        const QString unit = QString::fromStdString(
            constraintUnit(run.problem.constraints[i], now.payload.coordinate));
        add(QString::fromStdString(c.text) + (unit.isEmpty() ? "" : " (" + unit + ")"),
            i < cur.constraints.size() ? margin(cur.constraints[i]) : QString(), margin(c));
    }
    m_result->resizeRowsToContents();
}

void OptimisePanel::updateButtons() {
    const bool running = m_watcher != nullptr;
    m_run->setEnabled(!running && m_params->rowCount() > 0);
    m_cancel->setEnabled(running);
    m_apply->setEnabled(!running && m_last && !m_last->result.values.empty());
    m_addParam->setEnabled(!running);
}

} // namespace isolab
