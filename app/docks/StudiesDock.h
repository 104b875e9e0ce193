#pragma once
// The "Design studies" dock: a tab widget whose pages are the studies of a whole design (the
// Optimise page; more pages, e.g. tolerance, are added with addPage).
#include <QObject>

class QDockWidget;
class QMainWindow;
class QTabWidget;
class QWidget;

namespace isolab {

class OptimisePanel;
class Project;

class StudiesDock : public QObject {
    Q_OBJECT
public:
    StudiesDock(QMainWindow* window, Project* project);

    QDockWidget* dock() const { return m_dock; }
    QTabWidget* tabs() const { return m_tabs; }
    OptimisePanel* optimise() const { return m_optimise; }
    /// Adds a page (the dock takes ownership).
    void addPage(QWidget* page, const QString& title);

private:
    QDockWidget* m_dock;
    QTabWidget* m_tabs;
    OptimisePanel* m_optimise;
};

} // namespace isolab
