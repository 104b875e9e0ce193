#pragma once
// The thin main window: builds docks and actions and wires them to the Project.
#include <QMainWindow>

#include <memory>

class QLabel;
class QMenu;

namespace isolab {

class Project;
class AnalysisRunner;
class Autosave;
class PotentialEditor;
class ResultsPanel;
class ForceStiffnessView;
class FnAmplitudeView;
class DesignTreeDock;
class ParameterDock;
class AnalysisDocks;
class StudiesDock;
class AxisTabs;
struct CheapResults;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    /// `askRecovery`: offer crash recovery at start (off in tests and screenshots).
    explicit MainWindow(QWidget* parent = nullptr, bool askRecovery = false);
    ~MainWindow() override;

    Project* project() const { return m_project; }
    PotentialEditor* potentialEditor() const { return m_editor; }
    ResultsPanel* resultsPanel() const { return m_results; }
    DesignTreeDock* designTree() const { return m_tree; }
    ParameterDock* parameterDock() const { return m_params; }
    ForceStiffnessView* forceStiffnessView() const { return m_forceView; }
    FnAmplitudeView* fnAmplitudeView() const { return m_fnView; }
    AnalysisRunner* runner() const { return m_runner; }
    Autosave* autosave() const { return m_autosave; }
    AnalysisDocks* analysisDocks() const { return m_analysis; }
    StudiesDock* studiesDock() const { return m_studies; }
    AxisTabs* axisTabs() const { return m_axisTabs; }

    /// Opens a file or "example:NAME"; shows an error box (or returns false quietly in tests).
    bool openFile(const QString& pathOrExample, bool quiet = false);
    bool saveTo(const QString& path, bool quiet = false);
    /// Offers recovery of a dead session's autosave; returns true if one was restored.
    bool offerRecovery(bool autoAccept = false);

protected:
    void closeEvent(QCloseEvent* e) override;
    void dragEnterEvent(QDragEnterEvent* e) override;
    void dropEvent(QDropEvent* e) override;

private:
    void buildDocks();
    void makeDocksShrinkable();
    void buildActions();
    void onCheapResults(const std::shared_ptr<const CheapResults>& r);
    void updateTitle();
    bool maybeSave();
    bool save();
    bool saveAs();
    void open();
    void revert();
    void newEmpty();
    void newMultiAxis();
    void addRecent(const QString& path);
    void rebuildRecentMenu();
    void buildExportMenus(QMenu* file);
    void saveLayout() const;
    void restoreLayout();

    Project* m_project;
    AnalysisRunner* m_runner;
    Autosave* m_autosave;
    PotentialEditor* m_editor;
    ResultsPanel* m_results;
    ForceStiffnessView* m_forceView;
    FnAmplitudeView* m_fnView;
    DesignTreeDock* m_tree;
    ParameterDock* m_params;
    AnalysisDocks* m_analysis = nullptr;
    StudiesDock* m_studies = nullptr;
    AxisTabs* m_axisTabs = nullptr;
    QMenu* m_recentMenu = nullptr;
    QMenu* m_viewMenu = nullptr;
    QLabel* m_statusFn = nullptr;
};

} // namespace isolab
