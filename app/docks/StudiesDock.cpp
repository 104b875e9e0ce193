#include "docks/StudiesDock.h"

#include "Project.h"
#include "docks/OptimisePanel.h"
#include "docks/TolerancePanel.h"

#include <QDockWidget>
#include <QMainWindow>
#include <QScrollArea>
#include <QTabWidget>

namespace isolab {

StudiesDock::StudiesDock(QMainWindow* window, Project* project) : QObject(window) {
    m_dock = new QDockWidget(tr("Design studies"), window);
    m_dock->setObjectName(QStringLiteral("DesignStudiesDock"));
    m_tabs = new QTabWidget(m_dock);
    m_tabs->setDocumentMode(true);
    m_optimise = new OptimisePanel(project);
    addPage(m_optimise, tr("Optimise"));
    m_tolerance = new TolerancePanel;
    addPage(m_tolerance, tr("Tolerance"));
    // The tolerance page samples the committed design (not a drag's preview).
    m_tolerance->setDesign(project->committedDesign());
    connect(project, &Project::designChanged, m_tolerance, [this, project] {
        if (!project->isPreviewing())
            m_tolerance->setDesign(project->committedDesign());
    });
    connect(m_tolerance, &TolerancePanel::openDesignRequested, this,
            &StudiesDock::openDesignRequested);
    m_dock->setWidget(m_tabs);
    window->addDockWidget(Qt::BottomDockWidgetArea, m_dock);
}

void StudiesDock::addPage(QWidget* page, const QString& title) {
    // A page scrolls rather than squeezing its controls in a low dock.
    auto* scroll = new QScrollArea(m_tabs);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setWidget(page);
    m_tabs->addTab(scroll, title);
}

} // namespace isolab
