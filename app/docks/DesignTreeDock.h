#pragma once
// The design tree: payload, damping, the original and the added system with their elements.
// Add (from the catalogue palette), remove, duplicate, reorder, rename, enable/disable.
#include "docks/DeferredUpdate.h"
#include "model/Design.hpp"

#include <QDockWidget>

class QTreeWidget;
class QTreeWidgetItem;
class QToolBar;
class QMenu;

namespace isolab {

class Project;

/// What is selected in the tree.
struct DesignSelection {
    enum Kind { None, Design, Payload, Element } kind = None;
    bool added = false; ///< for Element: in the added system
    int index = -1;     ///< for Element
    bool operator==(const DesignSelection&) const = default;
};

class DesignTreeDock : public QDockWidget {
    Q_OBJECT
public:
    explicit DesignTreeDock(Project* project, QWidget* parent = nullptr);
    DesignSelection selection() const { return m_selection; }
    void select(const DesignSelection& s);
    QTreeWidget* tree() const { return m_tree; }

    // The edits, also used by the toolbar and tests.
    void addElement(bool added, const QString& type);
    void removeSelected();
    void duplicateSelected();
    void moveSelected(int delta);
    void setSelectedEnabled(bool enabled);
    void renameSelected(const QString& name);

signals:
    void selectionChanged(const isolab::DesignSelection& s);

private:
    /// Brings the tree up to the committed design: in place when only texts and check states
    /// changed (the items survive), else a rebuild. Asked for through m_deferred: from inside
    /// the tree's own item handlers (the view still uses the item that emitted) it runs once
    /// they have returned.
    void sync();
    /// Updates texts and check states in place; false when the shape differs.
    bool updateInPlace();
    void rebuild();
    /// The selected element of `d` (a copy of the design being edited), or nullptr.
    ElementData* selectedElement(Design& d) const;
    void onItemChanged(QTreeWidgetItem* item, int column);
    void showContextMenu(const QPoint& pos);
    QMenu* paletteMenu(bool added, QWidget* parent);

    Project* m_project;
    QTreeWidget* m_tree;
    QToolBar* m_toolbar;
    DesignSelection m_selection;
    bool m_rebuilding = false;
    /// sync(), deferred while a handler of the tree's item signals runs.
    DeferredUpdate m_deferred;
};

} // namespace isolab
