#include "MainWindow.h"

#include "AssessmentPanel.h"
#include "DesignCriteriaPanel.h"
#include "DxfExport.h"
#include "EditorPanel.h"
#include "LineView3D.h"
#include "ModelDocument.h"
#include "ModelProblemPage.h"
#include "ModelTree.h"
#include "ReportWriter.h"
#include "ResultsPanel.h"
#include "RunController.h"
#include "TimeCursor.h"
#include "StudyPanel.h"
#include "ViewExport.h"
#include "ViewPanel.h"
#include "WorkEstimateLabel.h"
#include "ImageFile.h"

#include "io/ModelError.h"
#include "io/ModelIO.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QColor>
#include <QDir>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QMenuBar>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QSplitter>
#include <QStatusBar>
#include <QTabWidget>
#include <QTimer>
#include <QToolBar>
#include <QUndoStack>
#include <QVBoxLayout>

// The resources live in this static library: register them before the first use.
static void initCatenaryResources() { Q_INIT_RESOURCE(catenary); }

namespace catenary::ui {

namespace {

constexpr int kMaxRecentFiles = 8;
constexpr int kAutosaveMs = 30000;

QString formatSeconds(double seconds) {
    if (seconds < 0.0) {
        return QString();
    }
    const int s = static_cast<int>(seconds + 0.5);
    return s >= 60 ? QStringLiteral("%1 min %2 s").arg(s / 60).arg(s % 60, 2, 10, QLatin1Char('0'))
                   : QStringLiteral("%1 s").arg(s);
}

} // namespace

Model MainWindow::newModelTemplate() {
    Model model;
    model.name = "New catenary";
    SectionSpec section;
    section.name = "main";
    section.spanLengths = {50.0, 50.0};
    WireSpec messenger;
    messenger.name = "MW";
    messenger.role = WireRole::Messenger;
    messenger.tension = 16000.0;
    messenger.massPerLength = 1.07;
    messenger.axialStiffness = 1.16e7;
    WireSpec contact;
    contact.name = "CW";
    contact.role = WireRole::Contact;
    contact.tension = 20000.0;
    contact.massPerLength = 1.35;
    contact.axialStiffness = 1.5e7;
    contact.stagger = {0.2, -0.2};
    section.wires = {messenger, contact};
    DropperSpec droppers;
    droppers.upperWire = "MW";
    droppers.lowerWire = "CW";
    droppers.positions = {5.0, 15.0, 25.0, 35.0, 45.0};
    droppers.massPerLength = 0.117;
    droppers.axialStiffness = 2.0e5;
    section.droppers = {droppers};
    model.sections = {section};
    ProbeSpec probe;
    probe.name = "cw_mid1";
    probe.wire = "CW";
    probe.x = 25.0;
    model.probes = {probe};
    LoadSpec load;
    load.kind = LoadKind::Moving;
    load.wire = "CW";
    load.force = 100.0;
    load.speed = 50.0;
    model.loads = {load};
    model.dynamics.integrator = *namedIntegrator("generalized-alpha-0.1");
    model.dynamics.timeStep = 1e-3;
    model.dynamics.duration = 2.0;
    return model;
}

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
    initCatenaryResources();
    setObjectName(QStringLiteral("mainWindow"));
    setWindowIcon(QIcon(QStringLiteral(":/icons/app.svg")));
    m_document = new ModelDocument(this);
    m_runner = new RunController(this);

    m_tabs = new QTabWidget;
    m_tabs->setObjectName(QStringLiteral("centralTabs"));
    m_view = new ViewPanel(m_document);
    m_results = new ResultsPanel(m_document);
    m_problemsPage = new ModelProblemPage;
    m_tabs->addTab(m_view, tr("3D view"));
    m_tabs->addTab(m_results, tr("Results"));
    m_tabs->addTab(m_problemsPage, tr("Model problems"));
    createCompare();
    linkTimeCursor(m_view, m_results, m_document);
    m_studyPanel = new StudyPanel(m_document);
    m_tabs->addTab(m_studyPanel, tr("Study"));
    setCentralWidget(m_tabs);

    createDocks();
    createActions();

    createStatusBar();
    connectDocument();
    connectRunner();
    startAutosave();

    m_document->reset(newModelTemplate(), QString());
    resize(1400, 900);
    updateTitle();
    updateActions();
    updateRecentMenu();
}

MainWindow::~MainWindow() = default;

// Status bar: stage, progress with the remaining time, cancel.
void MainWindow::createStatusBar() {
    m_stage = new QLabel;
    m_progress = new QProgressBar;
    m_progress->setObjectName(QStringLiteral("runProgress"));
    m_progress->setRange(0, 1000);
    m_progress->setMaximumWidth(260);
    m_progress->setTextVisible(true);
    m_progress->hide();
    m_cancelButton = new QPushButton(tr("Cancel"));
    m_cancelButton->setObjectName(QStringLiteral("cancelRunButton"));
    m_cancelButton->hide();
    statusBar()->addPermanentWidget(m_stage);
    statusBar()->addPermanentWidget(m_progress);
    statusBar()->addPermanentWidget(m_cancelButton);
    connect(m_cancelButton, &QPushButton::clicked, this, &MainWindow::cancelRun);
}

void MainWindow::connectDocument() {
    connect(m_document, &ModelDocument::modelChanged, this, [this] {
        ++m_generation;
        updateActions();
    });
    connect(m_document, &ModelDocument::problemsChanged, this, &MainWindow::updateProblems);
    connect(m_document, &ModelDocument::modifiedChanged, this, &MainWindow::updateTitle);
    connect(m_document, &ModelDocument::filePathChanged, this, &MainWindow::updateTitle);
    connect(m_document, &ModelDocument::resultsChanged, this, &MainWindow::updateActions);
}

// A run's start, progress, live contact force, end and failure, shown in the status bar and the charts.
void MainWindow::connectRunner() {
    connect(m_runner, &RunController::started, this, [this](bool withDynamics) {
        m_stage->setText(withDynamics ? tr("Dynamic run…") : tr("Static analysis…"));
        if (withDynamics && !m_document->model().train.pantographs.empty()) {
            m_results->beginLiveContact(m_document->model());
        }
        m_progress->setValue(0);
        m_progress->setFormat(tr("starting"));
        m_progress->show();
        m_cancelButton->show();
        updateActions();
    });
    connect(m_runner, &RunController::partialContact, this,
            [this](std::shared_ptr<const ProgressObserver::PartialContact> partial) {
                m_results->appendLiveContact(*partial);
            });
    connect(m_runner, &RunController::errorEstimateFailed, this, [this](const QString& message) {
        statusBar()->showMessage(tr("No error estimate: %1").arg(message), 15000);
    });
    connect(m_runner, &RunController::progress, this, [this](const QString& stage, double fraction, double remaining) {
        m_progress->setValue(static_cast<int>(fraction * 1000.0));
        QString text = QStringLiteral("%1 %2 %").arg(stage).arg(100.0 * fraction, 0, 'f', 0);
        if (remaining >= 0.0) {
            text += tr(", %1 left").arg(formatSeconds(remaining));
        }
        m_progress->setFormat(text);
    });
    connect(m_runner, &RunController::finished, this, [this](std::shared_ptr<const JobResult> result) {
        if (m_generation != m_runGeneration) {
            statusBar()->showMessage(tr("The model changed during the run: results discarded."), 8000);
            return;
        }
        keepRun(result);
        m_document->setResults(std::move(result));
        statusBar()->showMessage(finishedMessage(*m_document->results()), 15000);
    });
    connect(m_runner, &RunController::failed, this,
            [this](const QString& message) { reportError(tr("Run failed"), message); });
    connect(m_runner, &RunController::cancelled, this,
            [this] { statusBar()->showMessage(tr("Run cancelled."), 8000); });
    connect(m_runner, &RunController::stopped, this, [this] {
        m_results->endLiveContact(); // cancelled, failed or discarded: the charts of the results kept
        m_progress->hide();
        m_cancelButton->hide();
        m_stage->clear();
        updateActions();
    });
    connect(m_runner, &RunController::finished, this, [this] { Q_EMIT runFinished(true); });
    connect(m_runner, &RunController::failed, this, [this] { Q_EMIT runFinished(false); });
    connect(m_runner, &RunController::cancelled, this, [this] { Q_EMIT runFinished(false); });
}

QString MainWindow::finishedMessage(const JobResult& r) const {
    QString message = r.staticsReused ? tr("Statics reused from the previous run")
                      : r.statics.converged ? tr("Statics converged in %1 iterations").arg(r.statics.iterations)
                                            : tr("Statics did not converge: %1")
                                                  .arg(QString::fromStdString(r.statics.message));
    if (r.dynamics) {
        message += tr("; dynamics: %1 steps of %2 s in %3 s")
                       .arg(r.dynamics->steps).arg(r.dynamics->timeStep).arg(r.dynamics->wallSeconds, 0, 'f', 1);
    }
    if (r.errorEstimate) {
        message += tr("; estimated error at most %1 % (%2)")
                       .arg(100.0 * r.errorEstimate->largestRelative, 0, 'f', 1)
                       .arg(QString::fromStdString(r.errorEstimate->largestQuantity));
    }
    if (!r.warnings.empty()) {
        message += tr("; %n warning(s), see Problems", nullptr, static_cast<int>(r.warnings.size()));
    }
    return message;
}

void MainWindow::startAutosave() {
    m_autosave = new QTimer(this);
    m_autosave->setInterval(kAutosaveMs);
    connect(m_autosave, &QTimer::timeout, this, &MainWindow::autosaveNow);
    m_autosave->start();
}

void MainWindow::createDocks() {
    auto* left = new QWidget;
    auto* leftLayout = new QVBoxLayout(left);
    leftLayout->setContentsMargins(2, 2, 2, 2);
    auto* splitter = new QSplitter(Qt::Vertical);
    auto* treeBox = new QWidget;
    auto* treeLayout = new QVBoxLayout(treeBox);
    treeLayout->setContentsMargins(0, 0, 0, 0);
    m_tree = new ModelTree(m_document);
    treeLayout->addWidget(m_tree);
    auto* buttons = new QHBoxLayout;
    auto* add = new QPushButton(tr("Add"));
    add->setObjectName(QStringLiteral("addItemButton"));
    auto* remove = new QPushButton(tr("Remove"));
    remove->setObjectName(QStringLiteral("removeItemButton"));
    buttons->addWidget(add);
    buttons->addWidget(remove);
    treeLayout->addLayout(buttons);
    m_editor = new EditorPanel(m_document);
    splitter->addWidget(treeBox);
    splitter->addWidget(m_editor);
    splitter->setStretchFactor(0, 2);
    splitter->setStretchFactor(1, 3);
    leftLayout->addWidget(splitter);
    auto* modelDock = new QDockWidget(tr("Model"), this);
    modelDock->setObjectName(QStringLiteral("modelDock"));
    modelDock->setWidget(left);
    modelDock->setMinimumWidth(400); // the editor's fields beside their labels
    addDockWidget(Qt::LeftDockWidgetArea, modelDock);

    connect(m_tree, &ModelTree::currentRefChanged, m_editor, &EditorPanel::showItem);
    connect(m_tree, &ModelTree::currentRefChanged, this, &MainWindow::updateActions);
    connect(add, &QPushButton::clicked, m_tree, &ModelTree::addItem);
    connect(remove, &QPushButton::clicked, m_tree, &ModelTree::removeItem);
    m_editor->showItem(m_tree->currentRef());

    m_problemList = new QListWidget;
    m_problemList->setObjectName(QStringLiteral("problemList"));
    m_problemList->setWordWrap(true); // warnings are one long line each
    auto* problemDock = new QDockWidget(tr("Problems"), this);
    problemDock->setObjectName(QStringLiteral("problemDock"));
    problemDock->setWidget(m_problemList);
    addDockWidget(Qt::BottomDockWidgetArea, problemDock);
    resizeDocks({problemDock}, {90}, Qt::Vertical);
}

void MainWindow::createActions() {
    QMenu* file = menuBar()->addMenu(tr("&File"));
    m_newAction = file->addAction(QIcon(QStringLiteral(":/icons/new.svg")), tr("&New"), this, [this] {
        if (maybeSave()) {
            newModel();
        }
    });
    m_newAction->setShortcut(QKeySequence::New);
    m_openAction = file->addAction(QIcon(QStringLiteral(":/icons/open.svg")), tr("&Open…"), this, &MainWindow::open);
    m_openAction->setShortcut(QKeySequence::Open);
    m_recentMenu = file->addMenu(tr("Open &recent"));
    m_saveAction = file->addAction(QIcon(QStringLiteral(":/icons/save.svg")), tr("&Save"), this, &MainWindow::save);
    m_saveAction->setShortcut(QKeySequence::Save);
    m_saveAsAction = file->addAction(tr("Save &as…"), this, &MainWindow::saveAs);
    m_saveAsAction->setShortcut(QKeySequence::SaveAs);
    file->addSeparator();
    m_saveResultsAction = file->addAction(tr("Save &results…"), this, &MainWindow::saveResults);
    m_reportAction = file->addAction(tr("Export &report…"), this, &MainWindow::exportReportInteractive);
    m_reportAction->setObjectName(QStringLiteral("exportReportAction"));
    m_dxfAction = file->addAction(tr("Export &DXF…"), this, &MainWindow::exportDxfInteractive);
    m_dxfAction->setObjectName(QStringLiteral("exportDxfAction"));
    addCompareFileActions(file);
    m_animationAction = file->addAction(tr("Export &animation…"), this, &MainWindow::exportAnimationInteractive);
    m_animationAction->setObjectName(QStringLiteral("exportAnimationAction"));
    file->addAction(tr("Export all &views…"), this, [this] { exportAllViewsInteractive(*this); })
        ->setObjectName(QStringLiteral("exportAllViewsAction"));
    file->addSeparator();
    QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
    quit->setShortcut(QKeySequence::Quit);

    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    QAction* undo = m_document->undoStack()->createUndoAction(this, tr("&Undo"));
    undo->setShortcut(QKeySequence::Undo);
    QAction* redo = m_document->undoStack()->createRedoAction(this, tr("&Redo"));
    redo->setShortcut(QKeySequence::Redo);
    edit->addAction(undo);
    edit->addAction(redo);
    edit->addSeparator();
    m_addAction = edit->addAction(tr("&Add item"), m_tree, &ModelTree::addItem);
    m_removeAction = edit->addAction(tr("&Remove item"), m_tree, &ModelTree::removeItem);
    edit->addSeparator();
    QAction* stitch = edit->addAction(tr("Add or remove &stitch wire in section"), this, [this] {
        QString reason;
        if (!m_tree->toggleStitchWire(&reason)) {
            QMessageBox::information(this, tr("Stitch wire"), reason);
        }
    });
    stitch->setObjectName(QStringLiteral("toggleStitchAction"));
    stitch->setToolTip(tr("A stitch wire at every intermediate support of the selected section (18 m at 2.8 kN where "
                          "the spans are 55 m or more, else 14 m), carrying the messenger's droppers that lie on it"));

    QMenu* run = menuBar()->addMenu(tr("&Run"));
    m_staticAction = run->addAction(QIcon(QStringLiteral(":/icons/static.svg")), tr("&Static analysis"), this,
                                    [this] { startRun(false); });
    m_staticAction->setShortcut(QKeySequence(Qt::Key_F6));
    m_dynamicAction = run->addAction(QIcon(QStringLiteral(":/icons/run.svg")), tr("&Dynamic run"), this,
                                     [this] { startRun(true); });
    m_dynamicAction->setShortcut(QKeySequence(Qt::Key_F5));
    m_errorEstimateAction = run->addAction(tr("with &error estimate"));
    m_errorEstimateAction->setObjectName(QStringLiteral("errorEstimateAction"));
    m_errorEstimateAction->setCheckable(true);
    m_errorEstimateAction->setToolTip(tr("After a dynamic run, a second run at twice the element length and time "
                                         "step estimates the discretization error of every statistic (about 1/4 "
                                         "more time)"));
    m_cancelAction = run->addAction(QIcon(QStringLiteral(":/icons/cancel.svg")), tr("&Cancel"), this,
                                    &MainWindow::cancelRun);
    m_cancelAction->setShortcut(QKeySequence(Qt::Key_Escape));
    addCompareRunActions(run);

    QMenu* view = menuBar()->addMenu(tr("&View"));
    for (QDockWidget* dock : findChildren<QDockWidget*>()) {
        view->addAction(dock->toggleViewAction());
    }
    view->addSeparator();
    view->addAction(tr("3D view"), this, [this] { m_tabs->setCurrentWidget(m_view); });
    view->addAction(tr("Results"), this, [this] { m_tabs->setCurrentWidget(m_results); });
    view->addAction(tr("Assessment"), this, [this] { showTab(QStringLiteral("assessment")); });
    view->addAction(tr("Model problems"), this, [this] { m_tabs->setCurrentWidget(m_problemsPage); });
    view->addAction(tr("Parameter study"), this, [this] { showTab(QStringLiteral("study")); });

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    help->addAction(tr("&About Catenary Studio"), this, [this] {
        QMessageBox::about(this, tr("About Catenary Studio"),
                           tr("<b>Catenary Studio %1</b><p>Design and dynamic simulation of railway overhead "
                              "contact lines.</p><p>Licensed under the GNU GPL version 3 or later.</p>")
                               .arg(QStringLiteral(CATENARY_VERSION)));
    });

    QToolBar* toolbar = addToolBar(tr("Main"));
    toolbar->setObjectName(QStringLiteral("mainToolbar"));
    toolbar->addAction(m_newAction);
    toolbar->addAction(m_openAction);
    toolbar->addAction(m_saveAction);
    toolbar->addSeparator();
    toolbar->addAction(undo);
    toolbar->addAction(redo);
    toolbar->addSeparator();
    toolbar->addAction(m_staticAction);
    toolbar->addAction(m_dynamicAction);
    toolbar->addAction(m_errorEstimateAction);
    toolbar->addAction(m_cancelAction);
    m_estimate = new WorkEstimateLabel;
    toolbar->addWidget(m_estimate);
    m_estimate->showEstimate(m_document->model(), m_document->problems().isEmpty());
}

void MainWindow::updateTitle() {
    const QString path = m_document->filePath();
    const QString name = path.isEmpty() ? tr("untitled.json") : QFileInfo(path).fileName();
    setWindowTitle(tr("%1[*] — Catenary Studio").arg(name));
    setWindowModified(m_document->isModified());
}

void MainWindow::updateActions() {
    const bool running = m_runner->isRunning();
    m_staticAction->setEnabled(!running);
    m_dynamicAction->setEnabled(!running);
    m_cancelAction->setEnabled(running);
    m_saveResultsAction->setEnabled(m_document->results() != nullptr);
    m_reportAction->setEnabled(m_document->results() != nullptr);
    m_animationAction->setEnabled(!running && m_view->view()->frameCount() > 0);
    m_addAction->setEnabled(m_tree->canAdd());
    m_removeAction->setEnabled(m_tree->canRemove());
}

void MainWindow::updateProblems() {
    m_problemList->clear();
    const QList<ModelProblem>& problems = m_document->problems();
    const QList<ModelProblem>& warnings = m_document->warnings();
    m_estimate->showEstimate(m_document->model(), problems.isEmpty());
    if (problems.isEmpty()) {
        m_problemList->addItem(warnings.isEmpty() ? tr("No problems: the model can be saved and run.")
                                                  : tr("No problems: the model can be saved and run, but:"));
    }
    for (const ModelProblem& problem : problems) {
        auto* item = new QListWidgetItem(QStringLiteral("%1: %2").arg(problem.path, problem.message));
        item->setForeground(Qt::darkRed);
        m_problemList->addItem(item);
    }
    for (const ModelProblem& warning : warnings) {
        auto* item = new QListWidgetItem(tr("warning: %1: %2").arg(warning.path, warning.message));
        item->setForeground(QColor(0xa0, 0x50, 0x00)); // dark orange: not an error
        item->setToolTip(item->text());
        m_problemList->addItem(item);
    }
    if (!problems.isEmpty()) {
        statusBar()->showMessage(tr("Problem: %1: %2").arg(problems.front().path, problems.front().message), 6000);
    } else if (!warnings.isEmpty()) {
        statusBar()->showMessage(tr("Warning: %1: %2").arg(warnings.front().path, warnings.front().message), 6000);
    }
}

void MainWindow::reportError(const QString& title, const QString& message) {
    statusBar()->showMessage(QStringLiteral("%1: %2").arg(title, message), 15000);
    Q_EMIT errorReported(message);
    if (m_interactive) {
        auto* box = new QMessageBox(QMessageBox::Warning, title, message, QMessageBox::Ok, this);
        box->setAttribute(Qt::WA_DeleteOnClose);
        box->open(); // not nested: the event loop (and running jobs) go on
    }
}

bool MainWindow::maybeSave() {
    if (!m_document->isModified()) {
        return true;
    }
    if (!m_interactive) {
        return true;
    }
    const auto answer = QMessageBox::warning(this, tr("Unsaved changes"),
                                             tr("The model has unsaved changes. Save them?"),
                                             QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
    if (answer == QMessageBox::Save) {
        return save();
    }
    return answer == QMessageBox::Discard;
}

void MainWindow::newModel() {
    removeAutosave();
    forgetRuns();
    m_document->reset(newModelTemplate(), QString());
}

bool MainWindow::openFile(const QString& path) {
    if (QFileInfo(path).isDir()) {
        return openResultsFolder(path);
    }
    try {
        const Model model = loadModel(path.toStdString());
        removeAutosave();
        forgetRuns();
        m_document->reset(model, QFileInfo(path).absoluteFilePath());
        addRecentFile(QFileInfo(path).absoluteFilePath());
        statusBar()->showMessage(tr("Opened %1").arg(path), 5000);
        return true;
    } catch (const std::exception& e) {
        reportError(tr("Cannot open model"), QString::fromUtf8(e.what()));
        return false;
    }
}

void MainWindow::open() {
    if (!maybeSave()) {
        return;
    }
    const QString dir = m_document->filePath().isEmpty() ? samplesDirectory()
                                                         : QFileInfo(m_document->filePath()).absolutePath();
    // A results folder opens through its summary.json (or File > Open results folder…).
    const QString path = QFileDialog::getOpenFileName(this, tr("Open model or results"), dir,
                                                      tr("Models and results summaries (*.json)"));
    if (!path.isEmpty()) {
        openFile(QFileInfo(path).fileName() == QLatin1String("summary.json") ? QFileInfo(path).absolutePath() : path);
    }
}

bool MainWindow::saveFile(const QString& path) {
    try {
        m_document->save(path);
        addRecentFile(QFileInfo(path).absoluteFilePath());
        removeAutosave();
        statusBar()->showMessage(tr("Saved %1").arg(path), 5000);
        return true;
    } catch (const std::exception& e) {
        reportError(tr("Cannot save model"), QString::fromUtf8(e.what()));
        return false;
    }
}

bool MainWindow::save() {
    if (m_document->filePath().isEmpty()) {
        return saveAs();
    }
    return saveFile(m_document->filePath());
}

bool MainWindow::saveAs() {
    QString path = QFileDialog::getSaveFileName(this, tr("Save model"), m_document->filePath(), tr("Models (*.json)"));
    if (path.isEmpty()) {
        return false;
    }
    if (QFileInfo(path).suffix().isEmpty()) {
        path += QStringLiteral(".json");
    }
    return saveFile(path);
}

void MainWindow::saveResults() {
    const std::shared_ptr<const JobResult> results = m_document->results();
    if (!results) {
        return;
    }
    const QString dir = QFileDialog::getExistingDirectory(this, tr("Save results to directory"));
    if (dir.isEmpty()) {
        return;
    }
    try {
        writeResults(m_document->model(), *results, dir.toStdString());
        statusBar()->showMessage(tr("Results written to %1").arg(dir), 5000);
    } catch (const std::exception& e) {
        reportError(tr("Cannot save results"), QString::fromUtf8(e.what()));
    }
}

void MainWindow::addRecentFile(const QString& path) {
    if (!m_persistent) {
        return; // an unattended run leaves the user's list alone
    }
    QSettings settings;
    QStringList files = settings.value(QStringLiteral("recentFiles")).toStringList();
    files.removeAll(path);
    files.prepend(path);
    while (files.size() > kMaxRecentFiles) {
        files.removeLast();
    }
    settings.setValue(QStringLiteral("recentFiles"), files);
    updateRecentMenu();
}

void MainWindow::updateRecentMenu() {
    m_recentMenu->clear();
    const QStringList files = QSettings().value(QStringLiteral("recentFiles")).toStringList();
    for (const QString& file : files) {
        m_recentMenu->addAction(QFileInfo(file).fileName() + QStringLiteral("  (") + file + ')', this, [this, file] {
            if (maybeSave()) {
                openFile(file);
            }
        });
    }
    m_recentMenu->setEnabled(!files.isEmpty());
}

bool MainWindow::startRun(bool withDynamics) {
    if (m_runner->isRunning()) {
        return false;
    }
    const QList<ModelProblem>& problems = m_document->problems();
    if (!problems.isEmpty()) {
        QStringList lines;
        for (const ModelProblem& problem : problems) {
            lines << QStringLiteral("%1: %2").arg(problem.path, problem.message);
        }
        reportError(tr("Cannot run"), tr("The model has problems:\n") + lines.join('\n'));
        return false;
    }
    Model model = m_document->model();
    if (withDynamics) {
        model.dynamics.enabled = true;
    }
    m_runGeneration = m_generation;
    return m_runner->start(model, withDynamics, withDynamics && m_errorEstimateAction->isChecked());
}

void MainWindow::setErrorEstimate(bool on) { m_errorEstimateAction->setChecked(on); }

bool MainWindow::errorEstimate() const { return m_errorEstimateAction->isChecked(); }

void MainWindow::cancelRun() {
    if (m_runner->isRunning()) {
        m_progress->setFormat(tr("cancelling…"));
        m_runner->cancel();
    }
}

bool MainWindow::saveScreenshot(const QString& path, QString* error) {
    return writePngFile(grab().toImage(), path, error);
}

bool MainWindow::exportReport(const QString& pdfPath) {
    const std::shared_ptr<const JobResult> results = m_document->results();
    if (!results) {
        reportError(tr("Cannot export the report"), tr("There are no results: run the model first."));
        return false;
    }
    ReportOptions options;
    options.modelFile = m_document->filePath();
    options.rangesFile = m_results->assessment()->rangesFile();
    const std::string caseName = m_results->assessment()->currentCase().toStdString();
    options.caseName = QString::fromStdString(caseName);
    if (m_results->assessment()->showsDesignCriteria()) { // the design judged as the Assessment tab shows it
        options.design = m_results->assessment()->designCriteria()->assessment();
    }
    if (m_view->isVisible() && m_view->view()->hasScene()) { // the user's view, at the largest uplift
        LineView3D* view = m_view->view();
        const int shown = view->frame();
        view->setFrame(maxUpliftFrame(*results).frame);
        options.view3D = view->renderImage();
        view->setFrame(shown);
    } else if (canRender3D()) {
        options.view3D = render3DPicture(m_document->model(), results, QSize(1200, 700));
    }
    if (options.view3D.isNull()) {
        options.view3DNote = tr("No picture of the 3D view: OpenGL rendering is not available.");
    }
    QString error;
    if (!writeReport(pdfPath, m_document->model(), *results, options, &error)) {
        reportError(tr("Cannot export the report"), error);
        return false;
    }
    statusBar()->showMessage(tr("Report written to %1").arg(pdfPath), 5000);
    return true;
}

bool MainWindow::exportDxf(const QString& dxfPath) {
    QString error;
    DxfSummary summary;
    if (!writeDxf(dxfPath, m_document->model(), m_document->results().get(), DxfOptions{}, &summary, &error)) {
        reportError(tr("Cannot export the drawing"), error);
        return false;
    }
    statusBar()->showMessage(tr("Drawing written to %1 (%2 polylines, %3 lines)%4")
                                 .arg(dxfPath).arg(summary.polylines).arg(summary.lines)
                                 .arg(m_document->results() ? QString() : tr(", design geometry: run the statics "
                                                                             "for the dropper lengths")),
                             8000);
    return true;
}

void MainWindow::exportReportInteractive() {
    QString path = QFileDialog::getSaveFileName(this, tr("Export report"), QString(), tr("PDF files (*.pdf)"));
    if (path.isEmpty()) {
        return;
    }
    if (QFileInfo(path).suffix().isEmpty()) {
        path += QStringLiteral(".pdf");
    }
    QApplication::setOverrideCursor(Qt::WaitCursor);
    exportReport(path);
    QApplication::restoreOverrideCursor();
}

void MainWindow::exportDxfInteractive() {
    QString path = QFileDialog::getSaveFileName(this, tr("Export DXF drawing"), QString(), tr("DXF drawings (*.dxf)"));
    if (path.isEmpty()) {
        return;
    }
    if (QFileInfo(path).suffix().isEmpty()) {
        path += QStringLiteral(".dxf");
    }
    exportDxf(path);
}

QStringList MainWindow::tabNames() {
    return {QStringLiteral("3d"), QStringLiteral("results"), QStringLiteral("assessment"), QStringLiteral("problems"),
            QStringLiteral("displacement"), QStringLiteral("velocity"), QStringLiteral("heights"),
            QStringLiteral("lengths"), QStringLiteral("forces"), QStringLiteral("elasticity"), QStringLiteral("contact"),
            QStringLiteral("histogram"), QStringLiteral("spectrum"), QStringLiteral("uplift"),
            QStringLiteral("statistics"), QStringLiteral("compare"), QStringLiteral("compare-statistics"),
            QStringLiteral("compare-uplift"), QStringLiteral("compare-envelope"),
            QStringLiteral("elevation"), QStringLiteral("study"), QStringLiteral("design")};
}

bool MainWindow::showTab(const QString& name) {
    const QString key = name.toLower();
    if (showCompareTab(key)) {
        return true;
    }
    if (key == QLatin1String("3d") || key == QLatin1String("elevation")) {
        m_tabs->setCurrentWidget(m_view);
        m_view->setElevationLarge(key == QLatin1String("elevation"));
        return true;
    }
    if (key == QLatin1String("problems")) {
        m_tabs->setCurrentWidget(m_problemsPage);
        return true;
    }
    if (key == QLatin1String("results")) {
        m_tabs->setCurrentWidget(m_results);
        return true;
    }
    if (key == QLatin1String("assessment") || key == QLatin1String("design")) {
        m_tabs->setCurrentWidget(m_results);
        m_results->showAssessment();
        if (key == QLatin1String("design")) { // "assessment" keeps the page the panel chose
            m_results->assessment()->showDesignCriteria(true);
        }
        return true;
    }
    if (key == QLatin1String("study")) {
        m_tabs->setCurrentWidget(m_studyPanel);
        return true;
    }
    if (key == QLatin1String("statistics")) {
        m_tabs->setCurrentWidget(m_results);
        m_results->showStatistics();
        return true;
    }
    const int chart = static_cast<int>(tabNames().indexOf(key)) - 4;
    if (chart >= 0 && chart < ResultsPanel::ChartCount) {
        m_tabs->setCurrentWidget(m_results);
        m_results->showChart(static_cast<ResultsPanel::Chart>(chart));
        return true;
    }
    return false;
}

void MainWindow::closeEvent(QCloseEvent* event) {
    if (!maybeSave()) {
        event->ignore();
        return;
    }
    if (m_runner->isRunning()) {
        m_runner->cancel();
    }
    removeAutosave();
    event->accept();
}

} // namespace catenary::ui
