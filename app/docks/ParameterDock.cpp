#include "docks/ParameterDock.h"

#include "HelpBrowser.h"
#include "Project.h"
#include "ValueSpinBox.h"
#include "docks/ForceTableDialog.h"
#include "model/Catalogue.hpp"
#include "model/ElementPath.hpp"
#include "model/Model.hpp"
#include "model/ParamPath.hpp"

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QScrollArea>
#include <QSlider>
#include <QToolButton>
#include <QVBoxLayout>

#include <cmath>
#include <limits>

namespace isolab {

ParameterDock::ParameterDock(Project* project, QWidget* parent)
    : QDockWidget(tr("Parameters"), parent), m_project(project),
      m_deferred(this, [this] { rebuild(); }) {
    setObjectName("ParameterDock");
    auto* outer = new QWidget(this);
    auto* lay = new QVBoxLayout(outer);
    lay->setContentsMargins(4, 4, 4, 4);
    m_title = new QLabel(outer);
    QFont f = m_title->font();
    f.setBold(true);
    m_title->setFont(f);
    m_title->setWordWrap(true);
    lay->addWidget(m_title);
    m_error = new QLabel(outer);
    m_error->setWordWrap(true);
    m_error->setStyleSheet(QStringLiteral("color:#cc0000;"));
    m_error->setVisible(false);
    m_scroll = new QScrollArea(outer);
    m_scroll->setWidgetResizable(true);
    m_scroll->setFrameShape(QFrame::NoFrame);
    m_scroll->setFocusPolicy(Qt::NoFocus); // Tab goes to the fields, not to the scroll area
    lay->addWidget(m_scroll, 1);
    lay->addWidget(m_error);
    setWidget(outer);
    connect(project, &Project::designChanged, this, [this] {
        // Values change far more often than structure: keep the widgets (and the focus) and
        // only rebuild when what the panel shows has a different shape.
        if (m_project->isPreviewing() || structureKey() == m_structureKey)
            refreshValues();
        else
            m_deferred.request();
    });
    rebuild();
}

void ParameterDock::setSelection(const DesignSelection& s) {
    if (s == m_selection && structureKey() == m_structureKey) {
        // The tree re-announces the same selection after every edit: keep the widgets, the
        // focus and a refusal's message.
        refreshValues();
        return;
    }
    m_selection = s;
    m_error->setVisible(false);
    m_deferred.request();
}

bool ParameterDock::tryEditDesign(const Design& after, const QString& text) {
    QString why;
    if (!m_project->tryEditDesign(after, text, &why)) {
        showError(tr("Refused: %1").arg(why));
        return false;
    }
    showError({});
    return true;
}

QString ParameterDock::errorText() const { return m_error->isVisible() ? m_error->text() : QString(); }

void ParameterDock::showError(const QString& message) {
    m_error->setText(message);
    m_error->setVisible(!message.isEmpty());
}

void ParameterDock::commit(const QString& path, double si) {
    QString error;
    if (!m_project->setParameter(path, si, &error)) {
        showError(tr("Refused: %1").arg(error));
        refreshValues();
    } else {
        showError({});
    }
}

bool ParameterDock::enter(const QString& path, double displayValue) {
    auto it = m_rows.find(path);
    if (it == m_rows.end())
        return false;
    const double si = displayValue / it->unit.factor;
    if (const QString why = it->boundProblem(si); !why.isEmpty()) {
        showError(tr("Refused: %1").arg(why));
        return false;
    }
    it->spin->setValue(displayValue);
    commit(path, si);
    return errorText().isEmpty();
}

void ParameterDock::addNumber(const QString& path, const QString& label,
                              const units::DisplayUnit& unit, bool log, Bound bound,
                              const QString& tooltip, bool balanceAllowed, bool integer) {
    ParameterRow r;
    r.unit = unit;
    r.label = label;
    r.path = path;
    r.bound = bound;
    r.log = log;
    auto* w = new QWidget(m_body);
    auto* h = new QHBoxLayout(w);
    h->setContentsMargins(0, 0, 0, 0);
    auto* spin = new ValueSpinBox(w);
    if (integer)
        spin->setSignificantDigits(12);
    r.spin = spin;
    // No range of its own: a value out of bounds is refused with the reason (boundProblem), never
    // clamped silently.
    r.spin->setRange(-std::numeric_limits<double>::max(), std::numeric_limits<double>::max());
    r.spin->setKeyboardTracking(false);
    r.spin->setSuffix(unit.symbol.isEmpty() ? QString() : QStringLiteral(" ") + unit.symbol);
    r.spin->setToolTip(tooltip);
    r.spin->setMinimumWidth(120);
    h->addWidget(r.spin, 2);
    r.slider = new QSlider(Qt::Horizontal, w);
    r.slider->setRange(0, ParameterRow::kSliderSteps);
    r.slider->setToolTip(log ? tr("Drag: ×0.1 … ×10 (logarithmic)") : tr("Drag: 0 … ×2"));
    h->addWidget(r.slider, 1);
    if (balanceAllowed) {
        r.balance = new QCheckBox(tr("balance"), w);
        r.balance->setToolTip(tr("Solve this parameter so the operating point is an equilibrium"));
        h->addWidget(r.balance);
    }
    auto* l = new QLabel(label + ":", m_body);
    l->setToolTip(tooltip);
    m_form->addRow(l, w);
    m_rows.insert(path, r);

    connect(spin, &ValueSpinBox::textRefused, this, [this, label](const QString& text) {
        showError(tr("Refused: %1: \"%2\" is not a number").arg(label, text));
    });
    connect(r.spin, &QDoubleSpinBox::editingFinished, this, [this, path] {
        const auto scope = m_deferred.scope();
        const auto it = m_rows.constFind(path);
        if (it == m_rows.constEnd())
            return; // a row of a panel being replaced
        const ParameterRow& row = *it;
        if (row.balance && row.balance->isChecked())
            return;
        const double si = row.spin->value() / row.unit.factor;
        if (const QString why = row.boundProblem(si); !why.isEmpty()) {
            showError(tr("Refused: %1").arg(why));
            refreshValues();
            return;
        }
        double current = std::numeric_limits<double>::quiet_NaN();
        try {
            current = getParameter(m_project->committedDesign(), path.toStdString());
        } catch (const DesignError&) {
        }
        if (std::isfinite(current) &&
            std::abs(si - current) <= 1e-12 * std::max(std::abs(current), 1e-300))
            return;
        commit(path, si);
    });
    connect(r.slider, &QSlider::sliderPressed, this, [this, path] {
        const auto scope = m_deferred.scope();
        const auto it = m_rows.find(path);
        if (it == m_rows.end())
            return;
        ParameterRow& row = *it;
        row.sliderBase = row.spin->value() / row.unit.factor;
        if (row.log && !(row.sliderBase > 0))
            row.sliderBase = 1.0;
    });
    connect(r.slider, &QSlider::sliderMoved, this, [this, path](int pos) {
        const auto scope = m_deferred.scope();
        const auto it = m_rows.constFind(path);
        if (it == m_rows.constEnd())
            return;
        m_project->preview({{path.toStdString(), it->sliderToValue(pos)}});
    });
    connect(r.slider, &QSlider::sliderReleased, this, [this, path] {
        const auto scope = m_deferred.scope();
        const auto it = m_rows.constFind(path);
        if (it == m_rows.constEnd())
            return;
        const ParameterRow& row = *it;
        const double v = row.sliderToValue(row.slider->value());
        QString error;
        if (!m_project->commitPreview({{path.toStdString(), v}}, &error))
            showError(tr("Refused: %1").arg(error));
        else
            showError({});
    });
    if (r.balance)
        connect(r.balance, &QCheckBox::toggled, this, [this, path](bool on) {
            const auto scope = m_deferred.scope();
            // "balance" where the design cannot solve it (a second one, one inside a series
            // chain) broke the design, and a saved file could not be opened again (found by the
            // monkey, seed 7): refused like any other edit that breaks a design that builds.
            if (on) {
                Design candidate = m_project->committedDesign();
                QString why;
                bool wasValid = true;
                try {
                    Model::build(candidate);
                } catch (const DesignError&) {
                    wasValid = false;
                }
                try {
                    setBalance(candidate, path.toStdString());
                    Model::build(candidate);
                } catch (const DesignError& e) {
                    why = QString::fromStdString(e.what());
                }
                if (wasValid && !why.isEmpty()) {
                    showError(tr("Refused: %1").arg(why));
                    refreshValues();
                    return;
                }
            }
            QString error;
            if (!m_project->setBalanced(path, on, &error))
                showError(error);
        });
}

void ParameterDock::addText(const QString& label, const QString& value,
                            std::function<bool(const QString&)> apply, bool fullWidth) {
    auto* e = new QLineEdit(value, m_body);
    e->setObjectName(label);
    // A long text shows its beginning and, in full, in the tooltip.
    e->setCursorPosition(0);
    e->setToolTip(value);
    m_texts.insert(label, e);
    connect(e, &QLineEdit::editingFinished, this, [this, e, apply, value] {
        const auto scope = m_deferred.scope();
        if (e->text() == value || e->property("refusedText").toString() == e->text())
            return;
        if (apply(e->text())) {
            e->setStyleSheet({});
            e->setProperty("refusedText", {});
        } else {
            // Refused: the typed text stays for the user to repair; the reason is shown.
            e->setStyleSheet(QStringLiteral("QLineEdit{background:#ffe0e0;}"));
            e->setProperty("refusedText", e->text());
        }
    });
    if (fullWidth) {
        // Label above a field as wide as the panel: long names are not clipped.
        m_form->addRow(new QLabel(label + ":", m_body));
        m_form->addRow(e);
    } else {
        m_form->addRow(label + ":", e);
    }
}

void ParameterDock::addChoice(const QString& label, const QStringList& values,
                              const QString& current, std::function<void(const QString&)> apply) {
    auto* c = new QComboBox(m_body);
    c->addItems(values);
    c->setCurrentText(current);
    connect(c, &QComboBox::currentTextChanged, this, [this, apply](const QString& v) {
        const auto scope = m_deferred.scope();
        apply(v);
    });
    m_form->addRow(label + ":", c);
}

void ParameterDock::addElementRows(const ElementData& e, const QString& path, Coordinate c) {
    const ElementType* t = findElementType(e.type);
    if (!t) {
        m_form->addRow(new QLabel(tr("Unknown element type %1").arg(QString::fromStdString(e.type))));
        return;
    }
    for (const auto& p : t->params) {
        units::DisplayUnit u = units::forQuantity(p.quantity, c);
        if (p.quantity == Quantity::Coefficient)
            u.symbol = QString::fromStdString(p.unit);
        QString tip = QString::fromStdString(p.tooltip);
        if (!p.unit.empty())
            tip += tr(" (stored in %1)").arg(QString::fromStdString(p.unit));
        addNumber(path + "." + QString::fromStdString(p.key), QString::fromStdString(p.label), u,
                  p.logScale, p.bound, tip, p.balanceAllowed, p.integer);
    }
    for (const auto& ch : t->choices) {
        QStringList values;
        for (const auto& v : ch.values)
            values << QString::fromStdString(v);
        const QString key = QString::fromStdString(ch.key);
        addChoice(QString::fromStdString(ch.label), values,
                  QString::fromStdString(e.choice(ch.key, ch.defaultValue)),
                  [this, path, key](const QString& v) {
                      // `path` may name a series child: the choice is the child's own.
                      Design d = m_project->committedDesign();
                      elementAt(d, path.toStdString()).choices[key.toStdString()] = v.toStdString();
                      if (!tryEditDesign(d, tr("Set %1.%2").arg(path, key)))
                          refreshValues();
                  });
    }
    if (t->extra == ElementExtra::Expression) {
        addText(tr("Energy U(q)"), QString::fromStdString(e.expression),
                [this, path](const QString& v) {
                    Design d = m_project->committedDesign();
                    elementAt(d, path.toStdString()).expression = v.toStdString();
                    return tryEditDesign(d, tr("Edit expression"));
                });
        for (const auto& [name, value] : e.constants)
            addNumber(path + ".constants." + QString::fromStdString(name),
                      QString::fromStdString(name), {}, false, Bound::Any, tr("Named constant"),
                      false);
    }
    if (t->extra == ElementExtra::Table) {
        auto* w = new QWidget(m_body);
        auto* h = new QHBoxLayout(w);
        h->setContentsMargins(0, 0, 0, 0);
        h->addWidget(new QLabel(tr("%1 measured points%2")
                                    .arg(e.points.size())
                                    .arg(e.pointsFile.empty()
                                             ? QString()
                                             : tr(" from %1").arg(QString::fromStdString(e.pointsFile))),
                                w),
                     1);
        auto* edit = new QPushButton(tr("Edit points…"), w);
        edit->setObjectName("editPoints");
        edit->setToolTip(tr("Edit the points in a table or import them from a CSV file"));
        h->addWidget(edit);
        m_form->addRow(tr("Points:"), w);
        connect(edit, &QPushButton::clicked, this, [this, path] {
            // Parented to the dock, not to the panel's body: a rebuild does not delete it.
            auto* dlg = new ForceTableDialog(m_project, path, this);
            dlg->setAttribute(Qt::WA_DeleteOnClose);
            dlg->setWindowModality(Qt::WindowModal);
            dlg->open();
        });
    }
    for (std::size_t k = 0; k < e.children.size(); ++k) {
        const ElementType* ct = findElementType(e.children[k].type);
        auto* head = new QLabel(tr("<b>Series element %1: %2</b>")
                                    .arg(k + 1)
                                    .arg(ct ? QString::fromStdString(ct->label) : QString()),
                                m_body);
        m_form->addRow(head);
        addElementRows(e.children[k], path + QStringLiteral(".elements[%1]").arg(k), c);
    }
    addNumber(path + ".center", tr("Center"), units::forCoordinate(c), false, Bound::Any,
              tr("The element's own zero: its potential is evaluated at q − center"), false);
}

QString ParameterDock::structureKey() const {
    const Design& d = m_project->committedDesign();
    QString key = QStringLiteral("%1/%2/%3/%4/")
                      .arg(int(m_selection.kind))
                      .arg(m_selection.added)
                      .arg(m_selection.index)
                      .arg(int(d.payload.coordinate));
    if (m_selection.kind == DesignSelection::Element) {
        const auto& list = m_selection.added ? d.added : d.original;
        if (m_selection.index >= 0 && m_selection.index < static_cast<int>(list.size())) {
            const ElementData& e = list[static_cast<std::size_t>(m_selection.index)];
            auto add = [&](auto&& self, const ElementData& x) -> void {
                key += QString::fromStdString(x.type + "|" + x.name + "|" + x.expression + "|");
                for (const auto& [k, v] : x.choices)
                    key += QString::fromStdString(k + "=" + v + ";");
                for (const auto& [k, v] : x.constants)
                    key += QString::fromStdString(k + ";");
                key += QString::number(x.points.size());
                for (const auto& c : x.children)
                    self(self, c);
            };
            add(add, e);
        }
    } else if (m_selection.kind == DesignSelection::Design) {
        key += QString::fromStdString(d.title + "|" + d.description);
    } else if (m_selection.kind == DesignSelection::Payload) {
        key += QString::number(int(d.payload.orientation));
    }
    return key;
}

void ParameterDock::rebuild() {
    m_deferred.clearQueued();
    m_structureKey = structureKey();
    m_rows.clear();
    m_texts.clear();
    // The old widgets must not act any more: taking them out moves the focus, which would fire
    // their editingFinished on a panel that no longer has their rows.
    if (QWidget* old = m_scroll->widget()) {
        const bool hadFocus = old->isAncestorOf(QApplication::focusWidget());
        for (QWidget* child : old->findChildren<QWidget*>())
            child->blockSignals(true);
        m_scroll->takeWidget();
        old->hide();
        old->deleteLater();
        if (hadFocus)
            m_scroll->setFocus(Qt::OtherFocusReason);
    }
    m_body = new QWidget;
    m_form = new QFormLayout(m_body);
    m_form->setLabelAlignment(Qt::AlignRight);
    m_form->setFieldGrowthPolicy(QFormLayout::ExpandingFieldsGrow);
    const Design& d = m_project->committedDesign();
    const Coordinate c = d.payload.coordinate;
    switch (m_selection.kind) {
    case DesignSelection::None:
        m_title->setText(tr("Select an item of the design tree."));
        break;
    case DesignSelection::Design:
        m_title->setText(tr("Design"));
        addDesignFieldRows(FieldPanel::Design);
        break;
    case DesignSelection::Payload:
        m_title->setText(tr("Payload and damping"));
        addDesignFieldRows(FieldPanel::Payload);
        break;
    case DesignSelection::Element: {
        const auto& list = m_selection.added ? d.added : d.original;
        if (m_selection.index < 0 || m_selection.index >= static_cast<int>(list.size())) {
            m_title->setText(tr("Select an item of the design tree."));
            break;
        }
        const ElementData& e = list[static_cast<std::size_t>(m_selection.index)];
        const QString path = QStringLiteral("%1[%2]")
                                 .arg(m_selection.added ? "added" : "original")
                                 .arg(m_selection.index);
        const ElementType* t = findElementType(e.type);
        m_title->setText(QStringLiteral("%1 (%2)").arg(
            t ? QString::fromStdString(t->label) : QString::fromStdString(e.type), path));
        if (t) {
            auto* desc = new QLabel(QString::fromStdString(t->description), m_body);
            desc->setWordWrap(true);
            desc->setStyleSheet("color:#555;");
            // "?" opens the element's page of the manual (formula, diagram, every parameter).
            auto* help = new QToolButton(m_body);
            help->setText(QStringLiteral("?"));
            help->setObjectName("ElementHelp");
            help->setToolTip(tr("This element in the user manual"));
            connect(help, &QToolButton::clicked, this, [this, type = e.type] {
                HelpBrowser::open(this, HelpBrowser::elementPage(type));
            });
            m_form->addRow(help, desc);
        }
        const bool added = m_selection.added;
        const int index = m_selection.index;
        addText(tr("Name"), QString::fromStdString(e.name), [this, added, index](const QString& v) {
            Design x = m_project->committedDesign();
            auto& l = added ? x.added : x.original;
            l[static_cast<std::size_t>(index)].name = v.toStdString();
            return tryEditDesign(x, tr("Rename to %1").arg(v));
        }, true);
        addElementRows(e, path, c);
        break;
    }
    }
    m_scroll->setWidget(m_body);
    // Widgets made now would come last in the window's tab chain (after every plot), and Tab
    // from the design tree would never reach them: chain them right after the scroll area,
    // which is where the panel sits in the chain.
    // (setTabOrder ignores a widget without focus: the scroll area takes it for the moment.)
    m_scroll->setFocusPolicy(Qt::TabFocus);
    QWidget* previous = m_scroll;
    for (QWidget* w : m_body->findChildren<QWidget*>()) {
        if (!(w->focusPolicy() & Qt::TabFocus) || w->window() != m_body->window() ||
            qobject_cast<QAbstractSpinBox*>(w->parent()))
            continue;
        QWidget::setTabOrder(previous, w);
        previous = w;
    }
    m_scroll->setFocusPolicy(Qt::NoFocus);
    refreshValues();
}

void ParameterDock::refreshValues() {
    const Design& d = m_project->design();
    // Solved "balance" values are shown greyed with their solved value.
    // Solving "balance" costs a model build: only when a shown parameter is balanced.
    bool anyBalanced = false;
    for (auto it = m_rows.cbegin(); it != m_rows.cend() && !anyBalanced; ++it) {
        try {
            anyBalanced = isBalanced(d, it.key().toStdString());
        } catch (const DesignError&) {
        }
    }
    std::optional<Design> resolved;
    if (anyBalanced) {
        try {
            resolved = Model::build(d).design();
        } catch (const DesignError&) {
        }
    }
    for (auto it = m_rows.begin(); it != m_rows.end(); ++it) {
        ParameterRow& r = it.value();
        const std::string p = it.key().toStdString();
        bool balanced = false;
        double v = std::numeric_limits<double>::quiet_NaN();
        try {
            balanced = isBalanced(d, p);
            if (balanced) {
                if (resolved)
                    v = getParameter(*resolved, p);
            } else {
                v = getParameter(d, p);
            }
        } catch (const DesignError&) {
        }
        const QSignalBlocker b1(r.spin), b2(r.slider);
        if (std::isfinite(v))
            r.spin->setValue(v * r.unit.factor);
        r.spin->setEnabled(!balanced);
        r.slider->setEnabled(!balanced);
        if (r.balance) {
            const QSignalBlocker b3(r.balance);
            r.balance->setChecked(balanced);
        }
        if (!r.slider->isSliderDown()) {
            r.sliderBase = std::isfinite(v) ? v : 0.0;
            if (r.log && !(r.sliderBase > 0))
                r.sliderBase = 1.0;
            r.slider->setValue(r.valueToSlider(v));
        }
    }
}

} // namespace isolab
