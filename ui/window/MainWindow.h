#pragma once
// The main window: menus and toolbar, the model tree and editor (left), the problems list
// (bottom), the 3D view, the results charts and the model-problems page (centre), the run
// progress in the status bar. Files: new/open/save/recent, autosave and recovery.

#include "AnimationExport.h"

#include <QMainWindow>
#include <QStringList>

#include <memory>

class QAction;
class QLabel;
class QListWidget;
class QMenu;
class QProgressBar;
class QPushButton;
class QTabWidget;
class QTimer;

namespace catenary {
struct JobResult;
struct Model;
struct RunRecord;
}

namespace catenary::ui {

class ComparePanel;
class EditorPanel;
class ModelDocument;
class ModelProblemPage;
class ModelTree;
class ResultsPanel;
class RunController;
class StudyPanel;
class ViewPanel;
class WorkEstimateLabel;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    // Interactive (default): questions and errors are dialogs. Otherwise (tests, --screenshot)
    // unsaved changes are discarded without asking and errors go to the status bar and the
    // `errorReported` signal.
    void setInteractive(bool on) { m_interactive = on; }
    // Persistent (default): the session keeps an autosave of unsaved edits and the recent files.
    // Unattended runs (--screenshot, --dxf, ...) are not: they leave both as they found them, so a
    // crashed session's autosave is still offered at the next interactive start.
    void setPersistent(bool on) { m_persistent = on; }

    ModelDocument* document() const { return m_document; }
    RunController* runner() const { return m_runner; }
    ModelTree* tree() const { return m_tree; }
    EditorPanel* editor() const { return m_editor; }
    ResultsPanel* results() const { return m_results; }
    ViewPanel* viewPanel() const { return m_view; }
    ModelProblemPage* modelProblems() const { return m_problemsPage; }
    QTabWidget* centralTabs() const { return m_tabs; }
    WorkEstimateLabel* workEstimate() const { return m_estimate; }
    ComparePanel* comparePanel() const { return m_compare; }
    StudyPanel* studyPanel() const { return m_studyPanel; }

    bool openFile(const QString& path); // false (and a reported error) when it cannot be loaded
    // Comparison of runs (MainWindowCompare.cpp). A results folder opens its model (model.json)
    // and its run (run/ResultReopen: every chart, table and view) without running again, what an
    // older folder lacks in the status bar; false and a reported error when it is not a result
    // folder or has no model.
    bool openResultsFolder(const QString& folder);
    bool addComparison(const QString& folder); // adds a results folder to the Compare tab
    // The last two runs of the document (kept across model edits) on the Compare tab; false when
    // there has not been a second run yet.
    bool compareWithPreviousRun();
    bool hasPreviousRun() const;
    bool saveFile(const QString& path);
    void newModel();
    bool startRun(bool withDynamics);   // false when refused (invalid model, running)
    void cancelRun();
    // Dynamic runs followed by a second run at twice h and dt (JobResult::errorEstimate).
    void setErrorEstimate(bool on);
    bool errorEstimate() const;
    bool saveScreenshot(const QString& path, QString* error = nullptr);
    // Exports of the current results (false and a reported error when there are none or the
    // file cannot be written). The report includes a 3D picture when OpenGL can render.
    bool exportReport(const QString& pdfPath);
    bool exportDxf(const QString& dxfPath);
    // Saves the animation frames of the 3D view or the elevation (the extension chooses the format,
    // see AnimationExport) at `size` (empty: the view's size); with `progress` a progress dialog
    // that can cancel it. Errors are reported; a cancelled export writes no file.
    AnimationExportResult exportAnimation(const QString& path, const QSize& size = QSize(), bool progress = false,
                                          AnimationView view = AnimationView::View3D);
    // Shows a central tab by name: "3d", "results", "assessment", "problems", "study"; or a results chart:
    // "displacement", "velocity", "heights", "lengths", "forces", "contact", "histogram", "spectrum",
    // "uplift". False for an unknown name.
    bool showTab(const QString& name);
    static QStringList tabNames();

    // Autosave: the file the unsaved model is written to (valid or not), and the recovery offer
    // at start (true when the autosave was recovered into the window).
    static QString autosavePath();
    void autosaveNow();
    bool offerRecovery();
    // The file named on the command line at start. After a recovery of that same file the
    // recovered edits stay (the file is not read over them); another file is opened once the
    // recovered edits are saved or discarded (asked). False when it cannot be opened.
    bool openAtStart(const QString& path);
    void setAutosaveInterval(int milliseconds);

    static Model newModelTemplate();

Q_SIGNALS:
    void runFinished(bool succeeded); // after a run ends in any way (cancelled: false)
    void errorReported(const QString& message);

protected:
    void closeEvent(QCloseEvent* event) override;

private:
    void createActions();
    void createDocks();
    void createStatusBar();
    void connectDocument();
    void connectRunner();
    void startAutosave();
    QString finishedMessage(const JobResult& r) const;
    void updateTitle();
    void updateActions();
    void updateProblems();
    void updateRecentMenu();
    void addRecentFile(const QString& path);
    bool maybeSave();
    bool save();
    bool saveAs();
    void open();
    void saveResults();
    void exportReportInteractive();
    void exportDxfInteractive();
    void exportAnimationInteractive();
    void reportError(const QString& title, const QString& message);
    void removeAutosave();
    void createCompare(); // the Compare tab (MainWindowCompare.cpp)
    void addCompareFileActions(QMenu* file);
    void addCompareRunActions(QMenu* run);
    void keepRun(std::shared_ptr<const JobResult> result); // after each run: the previous one kept
    void forgetRuns();                                    // a new document
    bool showCompareTab(const QString& key);
    void openResultsFolderInteractive();
    void addComparisonInteractive();

    ModelDocument* m_document = nullptr;
    RunController* m_runner = nullptr;
    ModelTree* m_tree = nullptr;
    EditorPanel* m_editor = nullptr;
    ResultsPanel* m_results = nullptr;
    ViewPanel* m_view = nullptr;
    ModelProblemPage* m_problemsPage = nullptr;
    StudyPanel* m_studyPanel = nullptr; // the parameter-study page
    QTabWidget* m_tabs = nullptr;
    QListWidget* m_problemList = nullptr;
    QProgressBar* m_progress = nullptr;
    QLabel* m_stage = nullptr;
    QPushButton* m_cancelButton = nullptr;
    QTimer* m_autosave = nullptr;
    QMenu* m_recentMenu = nullptr;
    WorkEstimateLabel* m_estimate = nullptr; // next to the Run actions in the toolbar
    ComparePanel* m_compare = nullptr;
    std::shared_ptr<const RunRecord> m_lastRun;     // the latest run of the document (or the folder opened)
    std::shared_ptr<const RunRecord> m_previousRun; // the one before it
    QAction* m_comparePreviousAction = nullptr;

    QAction* m_newAction = nullptr;
    QAction* m_openAction = nullptr;
    QAction* m_saveAction = nullptr;
    QAction* m_saveAsAction = nullptr;
    QAction* m_saveResultsAction = nullptr;
    QAction* m_reportAction = nullptr;
    QAction* m_dxfAction = nullptr;
    QAction* m_animationAction = nullptr;
    QAction* m_staticAction = nullptr;
    QAction* m_dynamicAction = nullptr;
    QAction* m_cancelAction = nullptr;
    QAction* m_errorEstimateAction = nullptr; // checkable: dynamic runs with an error estimate
    QAction* m_addAction = nullptr;
    QAction* m_removeAction = nullptr;

    bool m_interactive = true;
    bool m_persistent = true;
    QString m_recoveredFrom; // the model file a recovered autosave belongs to ("" for a new model)
    bool m_recovered = false;
    int m_runGeneration = -1; // model generation the running job was started from
    int m_generation = 0;     // incremented on every model change
};

} // namespace catenary::ui
