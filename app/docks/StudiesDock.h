#pragma once
// The "Design studies" dock: a tab widget whose pages are the studies of a whole design: the
// Optimise page and the Tolerance page (more are added with addPage).
#include "model/Design.hpp"

#include <QObject>

class QDockWidget;
class QMainWindow;
class QTabWidget;
class QWidget;

namespace isolab {

class OptimisePanel;
class Project;
class TolerancePanel;

class StudiesDock : public QObject {
    Q_OBJECT
public:
    StudiesDock(QMainWindow* window, Project* project);

    QDockWidget* dock() const { return m_dock; }
    QTabWidget* tabs() const { return m_tabs; }
    OptimisePanel* optimise() const { return m_optimise; }
    TolerancePanel* tolerance() const { return m_tolerance; }
    /// Adds a page (the dock takes ownership).
    void addPage(QWidget* page, const QString& title);

signals:
    /// The tolerance page asks to open its worst sample as a design (the window asks to save
    /// first).
    void openDesignRequested(const isolab::Design& design, const QString& title);

private:
    QDockWidget* m_dock;
    QTabWidget* m_tabs;
    OptimisePanel* m_optimise;
    TolerancePanel* m_tolerance;
};

} // namespace isolab
