#pragma once
// The axes of a multi-axis project in the workbench (SPEC §5): one tab per axis above the
// potential editor (the editor, views and drag handles show the axis of the selected tab), the
// 3-D summary (fn, stability, peak T, isolation onset, T at f_min per axis; MainWindow puts it
// at the top of the Results dock), and the Axes menu (add an axis, remove the one shown: undoable edits). Hidden for a one-axis
// design.
#include <QWidget>

class QLabel;
class QMenu;
class QTabBar;

namespace isolab {

class Project;

class AxisTabs : public QWidget {
    Q_OBJECT
public:
    explicit AxisTabs(Project* project, QWidget* parent = nullptr);
    QTabBar* tabBar() const { return m_tabs; }
    QLabel* summaryLabel() const { return m_summary; }
    /// Fills `menu` with "Add axis z/x/y" and "Remove axis shown", kept enabled as they apply.
    void buildMenu(QMenu* menu);

private:
    void rebuild();
    void updateSummary();

    Project* m_project;
    QTabBar* m_tabs;
    QLabel* m_summary;
    bool m_rebuilding = false;
};

} // namespace isolab
