#include "MainWindow.h"

#include "AnalysisRunner.h"
#include "HelpBrowser.h"
#include "Autosave.h"
#include "AxisTabs.h"
#include "CurveViews.h"
#include "DesignText.h"
#include "Handles.h"
#include "PlotExport.h"
#include "PotentialEditor.h"
#include "Project.h"
#include "ProjectFile.h"
#include "ResultsPanel.h"
#include "report/ReportExport.h"
#include "FreeResponseView.h"
#include "SweepView.h"
#include "TransmissibilityView.h"
#include "Units.h"
#include "docks/AnalysisDocks.h"
#include "docks/ComfortDock.h"
#include "docks/OptimisePanel.h"
#include "docks/StudiesDock.h"
#include "docks/TolerancePanel.h"
#include "docks/DesignTreeDock.h"
#include "docks/ParameterDock.h"
#include "model/ElementDefaults.hpp"

#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QLocale>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QScreen>
#include <QScrollArea>
#include <QSettings>
#include <QStatusBar>
#include <QToolBar>
#include <qcustomplot.h>
#include <QUndoStack>
#include <QVBoxLayout>

#include <optional>

namespace isolab {

namespace {
constexpr int kMaxRecent = 8;
const char* kFileFilter = QT_TRANSLATE_NOOP("MainWindow", "Isolab projects (*.isolab);;All files (*)");

/// The platform's bindings for a standard key, plus the common one when the platform lacks it
/// (the generic Unix theme binds neither Ctrl+Y nor Ctrl+Shift+S).
QList<QKeySequence> withFallback(QKeySequence::StandardKey key, QKeyCombination common) {
    QList<QKeySequence> keys = QKeySequence::keyBindings(key);
    if (!keys.contains(QKeySequence(common)))
        keys.append(QKeySequence(common));
    return keys;
}
} // namespace

MainWindow::MainWindow(QWidget* parent, bool askRecovery) : QMainWindow(parent) {
    setObjectName("MainWindow");
    m_project = new Project(this);
    m_runner = new AnalysisRunner(m_project, this);
    m_autosave = new Autosave(m_project, this);

    m_editor = new PotentialEditor(this);
    // A multi-axis project: the axis tabs above the editor, its 3-D summary in the Results dock.
    auto* central = new QWidget(this);
    auto* centralLayout = new QVBoxLayout(central);
    centralLayout->setContentsMargins(0, 0, 0, 0);
    centralLayout->setSpacing(0);
    m_axisTabs = new AxisTabs(m_project, central);
    centralLayout->addWidget(m_axisTabs);
    centralLayout->addWidget(m_editor, 1);
    setCentralWidget(central);
    buildDocks();
    buildActions();
    setAcceptDrops(true);

    connect(m_runner, &AnalysisRunner::cheapReady, this, &MainWindow::onCheapResults);
    connect(m_project, &Project::fileStateChanged, this, &MainWindow::updateTitle);
    connect(m_editor, &PotentialEditor::previewRequested, m_project,
            [this](const QList<ParamChange>& c) { m_project->preview(c); });
    connect(m_editor, &PotentialEditor::commitRequested, this, [this](const QList<ParamChange>& c) {
        QString error;
        if (!m_project->commitPreview(c, &error)) {
            m_project->cancelPreview();
            statusBar()->showMessage(tr("Refused: %1").arg(error), 8000);
        }
    });
    connect(m_editor, &PotentialEditor::dragCancelled, m_project, &Project::cancelPreview);

    resize(1400, 900);
    restoreLayout();
    rebuildRecentMenu();
    updateTitle();
    if (askRecovery)
        offerRecovery();
}

MainWindow::~MainWindow() = default;

void MainWindow::buildDocks() {
    m_tree = new DesignTreeDock(m_project, this);
    addDockWidget(Qt::LeftDockWidgetArea, m_tree);
    m_params = new ParameterDock(m_project, this);
    addDockWidget(Qt::LeftDockWidgetArea, m_params);
    connect(m_tree, &DesignTreeDock::selectionChanged, m_params, &ParameterDock::setSelection);

    auto* resultsDock = new QDockWidget(tr("Results"), this);
    resultsDock->setObjectName("ResultsDock");
    // A multi-axis project's 3-D summary first (every axis at a glance), then the results of
    // the axis shown.
    auto* resultsBox = new QWidget(resultsDock);
    auto* resultsLayout = new QVBoxLayout(resultsBox);
    resultsLayout->setContentsMargins(0, 0, 0, 0);
    m_results = new ResultsPanel(resultsBox);
    resultsLayout->addWidget(m_axisTabs->summaryLabel());
    resultsLayout->addWidget(m_results);
    resultsLayout->addStretch(1);
    resultsDock->setWidget(resultsBox);
    addDockWidget(Qt::RightDockWidgetArea, resultsDock);

    auto* forceDock = new QDockWidget(tr("Force & stiffness"), this);
    forceDock->setObjectName("ForceStiffnessDock");
    m_forceView = new ForceStiffnessView(forceDock);
    forceDock->setWidget(m_forceView);
    addDockWidget(Qt::RightDockWidgetArea, forceDock);

    auto* fnDock = new QDockWidget(tr("fn vs amplitude"), this);
    fnDock->setObjectName("FnAmplitudeDock");
    m_fnView = new FnAmplitudeView(fnDock);
    fnDock->setWidget(m_fnView);
    addDockWidget(Qt::RightDockWidgetArea, fnDock);
    // Transmissibility, free response and studies: tabs under the potential editor.
    m_analysis = new AnalysisDocks(this, m_project, m_runner, m_results);
    // Comfort & criteria: one more tab beside them.
    auto* comfort = new ComfortDock(this, m_project, m_runner);
    tabifyDockWidget(m_analysis->docks().last(), comfort->dock());
    // Design studies (optimisation): one more tab.
    m_studies = new StudiesDock(this, m_project);
    tabifyDockWidget(comfort->dock(), m_studies->dock());
    connect(m_studies, &StudiesDock::openDesignRequested, this,
            [this](const Design& d, const QString&) {
                if (maybeSave())
                    m_project->reset(d);
            });
    // The transmissibility is what a new window shows first, not the last tab added.
    m_analysis->docks().first()->raise();
    PlotExport::installContextMenu(m_editor->plot(), QStringLiteral("potentials"));
    PlotExport::installContextMenu(m_forceView->plot(), QStringLiteral("force-stiffness"));
    PlotExport::installContextMenu(m_fnView->plot(), QStringLiteral("fn-vs-amplitude"));
    makeDocksShrinkable();
    resizeDocks({m_tree, m_params}, {260, 520}, Qt::Vertical);
    resizeDocks({m_tree, resultsDock}, {300, 330}, Qt::Horizontal);
    // On a short screen the results scroll rather than squeezing the two plots under them.
    resizeDocks({resultsDock, forceDock, fnDock}, {320, 240, 240}, Qt::Vertical);
}

void MainWindow::makeDocksShrinkable() {
    // The docks' contents stacked up to a minimum window of 1149×829 (results rows, plots,
    // the studies' controls): wrapped in scroll areas they give way on a small screen and
    // scroll only when it is really tight. The tree and the parameter panel scroll themselves.
    for (QDockWidget* d : findChildren<QDockWidget*>()) {
        if (d == m_tree || d == m_params || qobject_cast<QScrollArea*>(d->widget()))
            continue;
        QWidget* content = d->widget();
        auto* area = new QScrollArea(d);
        area->setObjectName(d->objectName() + QStringLiteral("Scroll"));
        area->setFrameShape(QFrame::NoFrame);
        area->setWidgetResizable(true);
        area->setWidget(content);
        d->setWidget(area);
    }
}

void MainWindow::buildActions() {
    QMenu* file = menuBar()->addMenu(tr("&File"));
    QMenu* newMenu = file->addMenu(tr("&New"));
    QAction* newEmptyAct = newMenu->addAction(tr("&Empty design"), this, &MainWindow::newEmpty);
    newEmptyAct->setShortcut(QKeySequence::New);
    newMenu->addAction(tr("&3-D project (axes z, x, y)"), this, &MainWindow::newMultiAxis)
        ->setObjectName(QStringLiteral("newMultiAxis"));
    newMenu->addSeparator();
    QMenu* examples = file->addMenu(tr("Open &Example"));
    for (const QString& name : ProjectFile::exampleNames()) {
        const QString title = ProjectFile::exampleTitle(name);
        auto open = [this, name] {
            if (maybeSave())
                openFile(QStringLiteral("example:") + name);
        };
        examples->addAction(QStringLiteral("%1 — %2").arg(name, title), this, open);
        newMenu->addAction(tr("From %1").arg(name), this, open);
    }
    file->addAction(tr("&Open…"), this, &MainWindow::open)->setShortcut(QKeySequence::Open);
    m_recentMenu = file->addMenu(tr("Open &Recent"));
    file->addSeparator();
    file->addAction(tr("&Save"), this, &MainWindow::save)->setShortcut(QKeySequence::Save);
    file->addAction(tr("Save &As…"), this, &MainWindow::saveAs)
        ->setShortcuts(withFallback(QKeySequence::SaveAs, Qt::CTRL | Qt::SHIFT | Qt::Key_S));
    file->addAction(tr("Re&vert"), this, &MainWindow::revert);
    file->addSeparator();
    buildExportMenus(file);
    file->addAction(tr("Export &Report (PDF)…"), this, [this] {
        const QString name = m_project->isUntitled() ? m_project->displayName()
                                                     : m_project->filePath();
        exportReportInteractive(this, m_project->committedDesign(), name,
                                m_project->displayName(), m_studies->optimise()->lastRun(),
                                m_studies->tolerance()->lastStudy(),
                                m_project->multiAxisProject());
    })->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_P));
    file->addSeparator();
    QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
    quit->setShortcut(QKeySequence::Quit);

    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    m_axisTabs->buildMenu(menuBar()->addMenu(tr("A&xes")));
    QAction* undo = m_project->undoStack()->createUndoAction(this, tr("&Undo"));
    undo->setShortcut(QKeySequence::Undo);
    QAction* redo = m_project->undoStack()->createRedoAction(this, tr("&Redo"));
    // Linux themes bind Redo to Ctrl+Shift+Z only; Ctrl+Y is what most users press.
    redo->setShortcuts(withFallback(QKeySequence::Redo, Qt::CTRL | Qt::Key_Y));
    edit->addAction(undo);
    edit->addAction(redo);

    m_viewMenu = menuBar()->addMenu(tr("&View"));
    m_viewMenu->addAction(tr("&Fit potential plot"), m_editor, &PotentialEditor::fitView)
        ->setShortcut(Qt::Key_F);
    m_viewMenu->addSeparator();
    for (QDockWidget* d : findChildren<QDockWidget*>()) {
        // A menu reads '&' as a mnemonic marker: "Force & stiffness" must be written "&&".
        QAction* toggle = d->toggleViewAction();
        toggle->setText(d->windowTitle().replace(QLatin1Char('&'), QStringLiteral("&&")));
        m_viewMenu->addAction(toggle);
    }

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    help->addAction(tr("User &Manual"), this, [this] { HelpBrowser::open(this); })
        ->setShortcut(Qt::Key_F1);
    help->addAction(tr("&About Isolab"), this, [this] {
        QMessageBox::about(
            this, tr("About Isolab"),
            tr("<b>Isolab %1</b><p>Design workbench for passive vibration isolators with a very "
               "low natural frequency, by the potential method: add an unstable system to the "
               "original one until the total potential is nearly flat but still convex.</p>"
               "<p>Drag the square handles on the added system's curve; Shift for fine steps, "
               "Esc cancels a drag.</p>")
                .arg(QStringLiteral(ISOLAB_VERSION)));
    });

    QToolBar* tb = addToolBar(tr("Main"));
    tb->setObjectName("MainToolBar");
    tb->addAction(tr("Open"), this, &MainWindow::open);
    tb->addAction(tr("Save"), this, &MainWindow::save);
    tb->addSeparator();
    tb->addAction(undo);
    tb->addAction(redo);
    tb->addSeparator();
    tb->addAction(tr("Fit"), m_editor, &PotentialEditor::fitView);

    m_statusFn = new QLabel(this);
    statusBar()->addPermanentWidget(m_statusFn);
}

void MainWindow::buildExportMenus(QMenu* file) {
    struct Entry {
        QString title, base;
        QCustomPlot* plot;
    };
    const QList<Entry> plots = {
        {tr("Potentials"), QStringLiteral("potentials"), m_editor->plot()},
        {tr("Force && stiffness"), QStringLiteral("force-stiffness"), m_forceView->plot()},
        {tr("fn vs amplitude"), QStringLiteral("fn-vs-amplitude"), m_fnView->plot()},
        {tr("Transmissibility"), QStringLiteral("transmissibility"),
         m_analysis->transmissibilityView()->plot()},
        {tr("Free response"), QStringLiteral("free-response"), m_analysis->freeResponseView()->plot()},
        {tr("Studies"), QStringLiteral("sweep"), m_analysis->sweepView()->plot()},
    };
    QMenu* pictures = file->addMenu(tr("E&xport plot"));
    QMenu* dataMenu = file->addMenu(tr("Export &data"));
    for (const Entry& e : plots) {
        QCustomPlot* p = e.plot;
        const QString base = e.base;
        pictures->addAction(e.title + QStringLiteral("…"), this,
                            [this, p, base] { PlotExport::exportPlotDialog(p, this, base); });
        dataMenu->addAction(e.title + QStringLiteral("…"), this,
                        [this, p, base] { PlotExport::exportDataDialog(p, this, base); });
    }
}

void MainWindow::onCheapResults(const std::shared_ptr<const CheapResults>& r) {
    const Design& d = m_project->design();
    const Coordinate c = d.payload.coordinate;
    ResultsSummary s;
    s.coordinate = c;
    s.excitationAmplitude = d.excitation.amplitude;
    s.qResolution = units::resolution(d);
    if (!r->model) {
        s.error = DesignText::displayError(r->error, d);
        m_editor->setMessage(s.error);
        m_forceView->clear();
        m_fnView->clear();
        m_results->setSummary(s);
        m_statusFn->setText(tr("invalid design"));
        return;
    }
    m_editor->setData(r->curves, r->statics, c);
    if (!m_editor->isDragging())
        m_editor->setHandles(handlesFor(m_project->committedDesign()));
    m_forceView->setData(r->curves, c);
    std::optional<double> lin;
    if (r->statics.operatingPoint)
        lin = r->statics.operatingPoint->fnHz;
    m_fnView->setData(r->fnVsAmplitude, lin, c);
    s.statics = r->statics;
    s.originalAlone = r->originalAlone;
    s.originalAloneReason = r->originalAloneReason;
    s.fnAtExcitationHz = r->fnAtExcitationHz;
    m_results->setSummary(s);
    m_statusFn->setText(lin ? tr("fn = %1  ·  %2")
                                  .arg(units::format(*lin, {QStringLiteral("Hz"), 1.0}),
                                       QString::fromLatin1(toString(r->statics.stability)).toUpper())
                            : tr("no stable operating point"));
}

void MainWindow::updateTitle() {
    setWindowTitle(QStringLiteral("%1[*] — Isolab").arg(m_project->displayName()));
    setWindowModified(m_project->isDirty());
}

bool MainWindow::openFile(const QString& pathOrExample, bool quiet) {
    try {
        m_project->open(pathOrExample);
    } catch (const std::exception& e) {
        if (!quiet)
            QMessageBox::critical(this, tr("Cannot open"), QString::fromUtf8(e.what()));
        return false;
    }
    if (!pathOrExample.startsWith(QStringLiteral("example:")))
        addRecent(QFileInfo(pathOrExample).absoluteFilePath());
    if (!m_project->loadWarnings().isEmpty())
        statusBar()->showMessage(m_project->loadWarnings().join(QStringLiteral("; ")), 10000);
    m_tree->select({DesignSelection::Element, true, 0});
    return true;
}

bool MainWindow::saveTo(const QString& path, bool quiet) {
    try {
        m_project->save(path);
    } catch (const std::exception& e) {
        if (!quiet)
            QMessageBox::critical(this, tr("Cannot save"),
                                  tr("%1\n\nThe design is still open and unsaved.")
                                      .arg(QString::fromUtf8(e.what())));
        return false;
    }
    addRecent(m_project->filePath());
    statusBar()->showMessage(tr("Saved %1").arg(m_project->filePath()), 4000);
    return true;
}

bool MainWindow::save() {
    if (m_project->isUntitled())
        return saveAs();
    return saveTo(m_project->filePath());
}

bool MainWindow::saveAs() {
    QString suggestion = m_project->isUntitled() ? m_project->displayName() : m_project->filePath();
    QString path = QFileDialog::getSaveFileName(this, tr("Save design"), suggestion, tr(kFileFilter));
    if (path.isEmpty())
        return false;
    if (!path.endsWith(QStringLiteral(".isolab")))
        path += QStringLiteral(".isolab");
    return saveTo(path);
}

void MainWindow::open() {
    if (!maybeSave())
        return;
    const QString path = QFileDialog::getOpenFileName(this, tr("Open design"), QString(), tr(kFileFilter));
    if (!path.isEmpty())
        openFile(path);
}

void MainWindow::revert() {
    if (m_project->isUntitled() || !m_project->isDirty())
        return;
    if (QMessageBox::question(this, tr("Revert"), tr("Discard all changes since the last save?")) ==
        QMessageBox::Yes)
        openFile(m_project->filePath());
}

void MainWindow::newMultiAxis() {
    if (!maybeSave())
        return;
    // The bundled 3-D table is the starting point: a working stage per axis.
    ProjectDocument doc = ProjectFile::read(QStringLiteral("example:3d-table"));
    doc.multiAxis->title = tr("New 3-D project").toStdString();
    doc.design.title = doc.multiAxis->title;
    m_project->resetDocument(doc);
}

void MainWindow::newEmpty() {
    if (!maybeSave())
        return;
    m_project->reset(starterDesign(tr("New design").toStdString()));
}

bool MainWindow::maybeSave() {
    if (!m_project->isDirty())
        return true;
    const auto answer = QMessageBox::warning(
        this, tr("Unsaved changes"),
        tr("%1 has unsaved changes. Save them?").arg(m_project->displayName()),
        QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    if (answer == QMessageBox::Cancel)
        return false;
    if (answer == QMessageBox::Save)
        return save();
    return true;
}

void MainWindow::closeEvent(QCloseEvent* e) {
    if (!maybeSave()) {
        e->ignore();
        return;
    }
    saveLayout();
    m_autosave->discard();
    e->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* e) {
    for (const QUrl& u : e->mimeData()->urls())
        if (u.isLocalFile() && u.toLocalFile().endsWith(QStringLiteral(".isolab"))) {
            e->acceptProposedAction();
            return;
        }
}

void MainWindow::dropEvent(QDropEvent* e) {
    for (const QUrl& u : e->mimeData()->urls())
        if (u.isLocalFile() && u.toLocalFile().endsWith(QStringLiteral(".isolab"))) {
            if (maybeSave())
                openFile(u.toLocalFile());
            return;
        }
}

void MainWindow::saveLayout() const {
    QSettings s;
    s.setValue("window/geometry", saveGeometry());
    s.setValue("window/state", saveState());
    s.setValue("window/size", size());
}

void MainWindow::restoreLayout() {
    QSettings s;
    // A layout that does not fit the screen it opens on (another monitor, or saved after the
    // window ran away) would make the window unusable: start from the default one instead.
    const QSize saved = s.value("window/size").toSize();
    const QScreen* scr = screen();
    const QSize avail = scr ? scr->availableSize() : QSize();
    if (!saved.isValid() || (avail.isValid() && (saved.width() > avail.width() ||
                                                 saved.height() > avail.height()))) {
        if (avail.isValid())
            resize(size().boundedTo(avail));
        return;
    }
    restoreGeometry(s.value("window/geometry").toByteArray());
    restoreState(s.value("window/state").toByteArray());
}

void MainWindow::addRecent(const QString& path) {
    QSettings s;
    QStringList list = s.value("recentFiles").toStringList();
    list.removeAll(path);
    list.prepend(path);
    while (list.size() > kMaxRecent)
        list.removeLast();
    s.setValue("recentFiles", list);
    rebuildRecentMenu();
}

void MainWindow::rebuildRecentMenu() {
    m_recentMenu->clear();
    const QStringList list = QSettings().value("recentFiles").toStringList();
    for (const QString& p : list)
        m_recentMenu->addAction(QFileInfo(p).fileName(), this, [this, p] {
            if (maybeSave())
                openFile(p);
        })->setToolTip(p);
    m_recentMenu->setEnabled(!list.isEmpty());
}

bool MainWindow::offerRecovery(bool autoAccept) {
    const QStringList files = Autosave::recoverable();
    if (files.isEmpty())
        return false;
    const QString file = files.front();
    QString origin;
    if (QFile f(file + QStringLiteral(".origin")); f.open(QIODevice::ReadOnly))
        origin = QString::fromUtf8(f.readAll());
    std::optional<ProjectDocument> doc;
    QString readError;
    try {
        doc = ProjectFile::read(file);
    } catch (const std::exception& e) {
        readError = QString::fromUtf8(e.what());
    }
    bool restored = false;
    if (!doc) {
        if (!autoAccept)
            QMessageBox::warning(this, tr("Recovery failed"),
                                 tr("Isolab was not closed properly, but its autosaved design "
                                    "cannot be read:\n%1")
                                     .arg(readError));
    } else {
        // Say which design it is: its file (or example) name, its title and when it was saved.
        const QString name = Project::originDisplayName(origin);
        const QString title = QString::fromStdString(doc->design.title);
        const QString when = QLocale().toString(QFileInfo(file).lastModified(), QLocale::ShortFormat);
        const QString what = title.isEmpty() ? tr("<b>%1</b>").arg(name.toHtmlEscaped())
                                             : tr("<b>%1</b> (“%2”)")
                                                   .arg(name.toHtmlEscaped(), title.toHtmlEscaped());
        bool accept = autoAccept;
        if (!autoAccept) {
            QMessageBox box(QMessageBox::Question, tr("Recover design"),
                            tr("Isolab was not closed properly. Unsaved changes to %1, "
                               "autosaved at %2, can be recovered.<p>Recover them?")
                                .arg(what, when),
                            QMessageBox::Yes | QMessageBox::No, this);
            box.setObjectName(QStringLiteral("RecoveryDialog"));
            box.setDefaultButton(QMessageBox::Yes);
            accept = box.exec() == QMessageBox::Yes;
        }
        if (accept) {
            m_project->resetDocument(*doc, origin);
            // Recovered work is unsaved work: mark it dirty so it is not lost again.
            m_project->editDesign(doc->design, tr("Recovered design"));
            restored = true;
        }
    }
    for (const QString& f : files)
        Autosave::removeRecovered(f);
    return restored;
}

} // namespace isolab
