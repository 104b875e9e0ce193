#include "docks/DesignTreeDock.h"

#include "Project.h"
#include "model/BalanceFix.hpp"
#include "model/Catalogue.hpp"
#include "model/ElementDefaults.hpp"
#include "model/ElementPath.hpp"
#include "model/Model.hpp"

#include <QHeaderView>
#include <QInputDialog>
#include <QMenu>
#include <QToolBar>
#include <QToolButton>
#include <QTreeWidget>
#include <QVBoxLayout>

#include <optional>

namespace isolab {
namespace {
constexpr int kKindRole = Qt::UserRole + 1;
constexpr int kAddedRole = Qt::UserRole + 2;
constexpr int kIndexRole = Qt::UserRole + 3;

QString elementTitle(const ElementData& e) {
    const ElementType* t = findElementType(e.type);
    const QString type = t ? QString::fromStdString(t->label) : QString::fromStdString(e.type);
    return e.name.empty() ? type : QStringLiteral("%1 — %2").arg(QString::fromStdString(e.name), type);
}
} // namespace

ElementData* DesignTreeDock::selectedElement(Design& d) const {
    if (m_selection.kind != DesignSelection::Element)
        return nullptr;
    if (m_selection.index < 0)
        return nullptr;
    return findElement(d, {m_selection.added, static_cast<std::size_t>(m_selection.index), {}});
}

DesignTreeDock::DesignTreeDock(Project* project, QWidget* parent)
    : QDockWidget(tr("Design"), parent), m_project(project), m_deferred(this, [this] { sync(); }) {
    setObjectName("DesignTreeDock");
    auto* w = new QWidget(this);
    auto* lay = new QVBoxLayout(w);
    lay->setContentsMargins(2, 2, 2, 2);
    m_toolbar = new QToolBar(w);
    m_toolbar->setIconSize(QSize(16, 16));
    m_toolbar->setToolButtonStyle(Qt::ToolButtonTextOnly);
    auto* addBtn = new QToolButton(m_toolbar);
    addBtn->setText(tr("Add"));
    addBtn->setPopupMode(QToolButton::InstantPopup);
    auto* addMenu = new QMenu(addBtn);
    addMenu->addMenu(paletteMenu(false, addMenu))->setText(tr("To original system"));
    addMenu->addMenu(paletteMenu(true, addMenu))->setText(tr("To added system"));
    addBtn->setMenu(addMenu);
    addBtn->setToolTip(tr("Add an element from the catalogue"));
    m_toolbar->addWidget(addBtn);
    m_toolbar->addAction(tr("Remove"), this, &DesignTreeDock::removeSelected)
        ->setToolTip(tr("Remove the selected element"));
    m_toolbar->addAction(tr("Duplicate"), this, &DesignTreeDock::duplicateSelected);
    m_toolbar->addAction(QStringLiteral("▲"), this, [this] { moveSelected(-1); })
        ->setToolTip(tr("Move up"));
    m_toolbar->addAction(QStringLiteral("▼"), this, [this] { moveSelected(+1); })
        ->setToolTip(tr("Move down"));
    lay->addWidget(m_toolbar);

    m_tree = new QTreeWidget(w);
    m_tree->setHeaderHidden(true);
    m_tree->setContextMenuPolicy(Qt::CustomContextMenu);
    m_tree->setEditTriggers(QAbstractItemView::EditKeyPressed | QAbstractItemView::DoubleClicked);
    lay->addWidget(m_tree);
    setWidget(w);

    connect(m_tree, &QTreeWidget::currentItemChanged, this, [this](QTreeWidgetItem* it) {
        if (m_rebuilding)
            return;
        const auto scope = m_deferred.scope();
        DesignSelection s;
        if (it) {
            s.kind = static_cast<DesignSelection::Kind>(it->data(0, kKindRole).toInt());
            s.added = it->data(0, kAddedRole).toBool();
            s.index = it->data(0, kIndexRole).toInt();
        }
        if (s.kind == DesignSelection::None)
            s.kind = DesignSelection::None;
        m_selection = s;
        emit selectionChanged(s);
    });
    connect(m_tree, &QTreeWidget::itemChanged, this, &DesignTreeDock::onItemChanged);
    connect(m_tree, &QTreeWidget::customContextMenuRequested, this,
            &DesignTreeDock::showContextMenu);
    connect(project, &Project::designChanged, this, [this] {
        if (!m_project->isPreviewing())
            m_deferred.request();
    });
    rebuild();
}

QMenu* DesignTreeDock::paletteMenu(bool added, QWidget* parent) {
    auto* menu = new QMenu(parent);
    menu->setToolTipsVisible(true);
    for (const auto& t : elementCatalogue()) {
        const bool suits = t.role == Role::Either || (added ? t.role == Role::Added
                                                            : t.role == Role::Original);
        QAction* a = menu->addAction(QString::fromStdString(t.label));
        a->setToolTip(QString::fromStdString(t.description));
        a->setStatusTip(QString::fromStdString(t.description));
        if (!suits) {
            QFont f = a->font();
            f.setItalic(true);
            a->setFont(f);
        }
        const QString type = QString::fromStdString(t.type);
        connect(a, &QAction::triggered, this, [this, added, type] { addElement(added, type); });
    }
    return menu;
}

void DesignTreeDock::sync() {
    // The check box click that asked for it may still be inside QTreeWidgetItem::setData and
    // the view's mouse/key handler: m_deferred only runs this when that has returned.
    m_deferred.clearQueued();
    if (!updateInPlace())
        rebuild();
}

bool DesignTreeDock::updateInPlace() {
    const Design& d = m_project->committedDesign();
    if (m_tree->topLevelItemCount() != 4)
        return false;
    for (bool added : {false, true}) {
        const auto& list = added ? d.added : d.original;
        if (m_tree->topLevelItem(added ? 3 : 2)->childCount() != static_cast<int>(list.size()))
            return false;
    }
    m_rebuilding = true;
    m_tree->topLevelItem(0)->setText(
        0, tr("Design: %1").arg(d.title.empty() ? tr("(untitled)") : QString::fromStdString(d.title)));
    m_tree->topLevelItem(1)->setText(0, tr("Payload %1 kg, damping").arg(d.payload.mass));
    for (bool added : {false, true}) {
        const auto& list = added ? d.added : d.original;
        QTreeWidgetItem* group = m_tree->topLevelItem(added ? 3 : 2);
        for (std::size_t i = 0; i < list.size(); ++i) {
            QTreeWidgetItem* it = group->child(static_cast<int>(i));
            it->setText(0, elementTitle(list[i]));
            it->setCheckState(0, list[i].enabled ? Qt::Checked : Qt::Unchecked);
            const ElementType* t = findElementType(list[i].type);
            it->setToolTip(0, t ? QString::fromStdString(t->description) : QString());
        }
    }
    m_rebuilding = false;
    return true;
}

void DesignTreeDock::rebuild() {
    m_rebuilding = true;
    const Design& d = m_project->committedDesign();
    m_tree->clear();
    auto* design = new QTreeWidgetItem(m_tree, {tr("Design: %1").arg(
                                                   d.title.empty() ? tr("(untitled)")
                                                                   : QString::fromStdString(d.title))});
    design->setData(0, kKindRole, DesignSelection::Design);
    auto* payload = new QTreeWidgetItem(m_tree, {tr("Payload %1 kg, damping").arg(d.payload.mass)});
    payload->setData(0, kKindRole, DesignSelection::Payload);
    for (bool added : {false, true}) {
        const auto& list = added ? d.added : d.original;
        auto* group = new QTreeWidgetItem(m_tree, {added ? tr("Added system") : tr("Original system")});
        QFont f = group->font(0);
        f.setBold(true);
        group->setFont(0, f);
        group->setData(0, kKindRole, DesignSelection::None);
        group->setData(0, kAddedRole, added);
        for (std::size_t i = 0; i < list.size(); ++i) {
            auto* it = new QTreeWidgetItem(group, {elementTitle(list[i])});
            it->setData(0, kKindRole, DesignSelection::Element);
            it->setData(0, kAddedRole, added);
            it->setData(0, kIndexRole, static_cast<int>(i));
            it->setFlags(it->flags() | Qt::ItemIsUserCheckable | Qt::ItemIsEditable);
            it->setCheckState(0, list[i].enabled ? Qt::Checked : Qt::Unchecked);
            const ElementType* t = findElementType(list[i].type);
            if (t)
                it->setToolTip(0, QString::fromStdString(t->description));
        }
        group->setExpanded(true);
    }
    m_rebuilding = false;
    select(m_selection);
}

void DesignTreeDock::select(const DesignSelection& s) {
    if (m_deferred.isQueued() && !m_deferred.inHandler())
        sync(); // the item to select may not be in the tree yet
    QTreeWidgetItemIterator it(m_tree);
    for (; *it; ++it) {
        QTreeWidgetItem* item = *it;
        DesignSelection k;
        k.kind = static_cast<DesignSelection::Kind>(item->data(0, kKindRole).toInt());
        k.added = item->data(0, kAddedRole).toBool();
        k.index = item->data(0, kIndexRole).toInt();
        if (k.kind == DesignSelection::None)
            continue;
        const bool same = k.kind == s.kind &&
                          (k.kind != DesignSelection::Element ||
                           (k.added == s.added && k.index == s.index));
        if (same) {
            m_tree->setCurrentItem(item);
            return;
        }
    }
    if (s.kind != DesignSelection::None) {
        m_selection = {};
        emit selectionChanged(m_selection);
    }
}

void DesignTreeDock::addElement(bool added, const QString& type) {
    Design d = m_project->committedDesign();
    ElementData e = defaultElementFor(type.toStdString(), d, added); // valid in this design
    auto& list = added ? d.added : d.original;
    // A second "balance" would be ambiguous: the new element gets fixed values instead.
    bool hasBalance = false;
    for (const auto* l : {&d.original, &d.added})
        for (const auto& x : *l)
            hasBalance = hasBalance || !x.balance.empty();
    if (hasBalance || added)
        fixBalance(e); // only one "balance" per design
    list.push_back(e);
    const ElementType* t = findElementType(e.type);
    m_project->editDesign(d, tr("Add %1").arg(t ? QString::fromStdString(t->label) : type));
    select({DesignSelection::Element, added, static_cast<int>(list.size()) - 1});
}

void DesignTreeDock::removeSelected() {
    Design d = m_project->committedDesign();
    const ElementData* e = selectedElement(d);
    if (!e)
        return;
    const QString title = elementTitle(*e);
    auto& list = m_selection.added ? d.added : d.original;
    list.erase(list.begin() + m_selection.index);
    m_selection = {};
    m_project->editDesign(d, tr("Remove %1").arg(title));
    emit selectionChanged(m_selection);
}

void DesignTreeDock::duplicateSelected() {
    Design d = m_project->committedDesign();
    const ElementData* e = selectedElement(d);
    if (!e)
        return;
    ElementData copy = *e;
    // Only one "balance" per design: the copy keeps the value the original's balance solved
    // (the catalogue's default when the design does not build), never 0.
    std::optional<Model> solved;
    try {
        solved = Model::build(d);
    } catch (const DesignError&) {
    }
    fixBalance(copy, solved ? findElement(solved->design(), {m_selection.added,
                                                             std::size_t(m_selection.index), {}})
                            : nullptr);
    auto& list = m_selection.added ? d.added : d.original;
    list.insert(list.begin() + m_selection.index + 1, copy);
    const DesignSelection s{DesignSelection::Element, m_selection.added, m_selection.index + 1};
    m_project->editDesign(d, tr("Duplicate %1").arg(elementTitle(copy)));
    select(s);
}

void DesignTreeDock::moveSelected(int delta) {
    if (m_selection.kind != DesignSelection::Element)
        return;
    Design d = m_project->committedDesign();
    auto& list = m_selection.added ? d.added : d.original;
    const int i = m_selection.index, j = i + delta;
    if (i < 0 || j < 0 || i >= static_cast<int>(list.size()) || j >= static_cast<int>(list.size()))
        return;
    std::swap(list[static_cast<std::size_t>(i)], list[static_cast<std::size_t>(j)]);
    const DesignSelection s{DesignSelection::Element, m_selection.added, j};
    m_project->editDesign(d, delta < 0 ? tr("Move up") : tr("Move down"));
    select(s);
}

void DesignTreeDock::setSelectedEnabled(bool enabled) {
    Design d = m_project->committedDesign();
    ElementData* e = selectedElement(d);
    if (!e || e->enabled == enabled)
        return;
    e->enabled = enabled;
    m_project->editDesign(d, enabled ? tr("Enable %1").arg(elementTitle(*e))
                                     : tr("Disable %1").arg(elementTitle(*e)));
}

void DesignTreeDock::renameSelected(const QString& name) {
    Design d = m_project->committedDesign();
    ElementData* e = selectedElement(d);
    if (!e || e->name == name.toStdString())
        return;
    e->name = name.toStdString();
    m_project->editDesign(d, tr("Rename to %1").arg(name));
}

void DesignTreeDock::onItemChanged(QTreeWidgetItem* item, int) {
    if (m_rebuilding || item->data(0, kKindRole).toInt() != DesignSelection::Element)
        return;
    const auto scope = m_deferred.scope();
    const DesignSelection s{DesignSelection::Element, item->data(0, kAddedRole).toBool(),
                            item->data(0, kIndexRole).toInt()};
    const auto& list = s.added ? m_project->committedDesign().added
                               : m_project->committedDesign().original;
    if (s.index < 0 || s.index >= static_cast<int>(list.size()))
        return;
    const ElementData& e = list[static_cast<std::size_t>(s.index)];
    m_selection = s;
    const bool enabled = item->checkState(0) == Qt::Checked;
    if (enabled != e.enabled) {
        setSelectedEnabled(enabled);
        return;
    }
    // Edited text: the part before " — type" is the name.
    QString text = item->text(0);
    const ElementType* t = findElementType(e.type);
    const QString suffix = QStringLiteral(" — ") + QString::fromStdString(t ? t->label : e.type);
    if (text.endsWith(suffix))
        text.chop(suffix.size());
    if (t && text == QString::fromStdString(t->label))
        text.clear();
    if (text != elementTitle(e))
        renameSelected(text.trimmed());
}

void DesignTreeDock::showContextMenu(const QPoint& pos) {
    QTreeWidgetItem* it = m_tree->itemAt(pos);
    QMenu menu(this);
    if (it)
        m_tree->setCurrentItem(it);
    const bool onElement = m_selection.kind == DesignSelection::Element;
    const bool added = it ? it->data(0, kAddedRole).toBool() : false;
    menu.addMenu(paletteMenu(added, &menu))
        ->setText(added ? tr("Add to added system") : tr("Add to original system"));
    if (onElement) {
        menu.addSeparator();
        menu.addAction(tr("Rename…"), this, [this, it] { m_tree->editItem(it, 0); });
        menu.addAction(tr("Duplicate"), this, &DesignTreeDock::duplicateSelected);
        menu.addAction(tr("Move up"), this, [this] { moveSelected(-1); });
        menu.addAction(tr("Move down"), this, [this] { moveSelected(+1); });
        const auto& list = m_selection.added ? m_project->committedDesign().added
                                             : m_project->committedDesign().original;
        const bool en = list[static_cast<std::size_t>(m_selection.index)].enabled;
        menu.addAction(en ? tr("Disable") : tr("Enable"), this,
                       [this, en] { setSelectedEnabled(!en); });
        menu.addSeparator();
        menu.addAction(tr("Remove"), this, &DesignTreeDock::removeSelected);
    }
    menu.exec(m_tree->viewport()->mapToGlobal(pos));
}

} // namespace isolab
