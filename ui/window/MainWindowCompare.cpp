// The main window's part of the comparison of runs: the Compare tab, opening a results folder,
// adding folders to the comparison, and the previous run of the document kept for one click.
#include "ComparePanel.h"
#include "MainWindow.h"
#include "ModelDocument.h"

#include "run/Job.h"
#include "run/ResultReader.h"
#include "run/ResultReopen.h"

#include <QAction>
#include <QDateTime>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QGuiApplication>
#include <QMenu>
#include <QStatusBar>
#include <QTabWidget>

namespace catenary::ui {

void MainWindow::createCompare() {
    m_compare = new ComparePanel;
    m_tabs->addTab(m_compare, tr("Compare"));
    connect(m_compare, &ComparePanel::addFolderRequested, this, &MainWindow::addComparisonInteractive);
}

void MainWindow::addCompareFileActions(QMenu* file) {
    file->addSeparator();
    QAction* open = file->addAction(tr("Open results &folder…"), this, &MainWindow::openResultsFolderInteractive);
    open->setObjectName(QStringLiteral("openResultsFolderAction"));
    QAction* compare = file->addAction(tr("&Compare with results folder…"), this, &MainWindow::addComparisonInteractive);
    compare->setObjectName(QStringLiteral("compareFolderAction"));
}

void MainWindow::addCompareRunActions(QMenu* run) {
    run->addSeparator();
    m_comparePreviousAction = run->addAction(tr("Compare with the &previous run"), this,
                                             [this] { compareWithPreviousRun(); });
    m_comparePreviousAction->setObjectName(QStringLiteral("comparePreviousAction"));
    m_comparePreviousAction->setEnabled(false);
}

bool MainWindow::hasPreviousRun() const { return m_previousRun && m_lastRun; }

void MainWindow::keepRun(std::shared_ptr<const JobResult> result) {
    if (!result) {
        return;
    }
    const QString label = tr("run at %1").arg(QDateTime::currentDateTime().toString(QStringLiteral("HH:mm:ss")));
    auto record = std::make_shared<RunRecord>(makeRunRecord(m_document->model(), *result, label.toStdString()));
    m_previousRun = std::move(m_lastRun);
    m_lastRun = std::move(record);
    m_comparePreviousAction->setEnabled(hasPreviousRun());
}

void MainWindow::forgetRuns() {
    m_previousRun.reset();
    m_lastRun.reset();
    if (m_comparePreviousAction) {
        m_comparePreviousAction->setEnabled(false);
    }
}

bool MainWindow::compareWithPreviousRun() {
    if (!hasPreviousRun()) {
        reportError(tr("Compare"), tr("there is no previous run of this document to compare with: run it twice"));
        return false;
    }
    m_compare->clearRuns();
    m_compare->addRun(m_previousRun);
    m_compare->addRun(m_lastRun);
    showTab(QStringLiteral("compare"));
    return true;
}

bool MainWindow::openResultsFolder(const QString& folder) {
    ReopenedFolder reopened;
    try {
        QGuiApplication::setOverrideCursor(Qt::WaitCursor); // the statics are computed again (< 1 s for the samples)
        reopened = reopenResultFolder(folder.toStdString());
        QGuiApplication::restoreOverrideCursor();
    } catch (const std::exception& e) {
        QGuiApplication::restoreOverrideCursor();
        reportError(tr("Cannot open results"), QString::fromUtf8(e.what()));
        return false;
    }
    auto record = std::make_shared<RunRecord>(std::move(reopened.record));
    if (!record->model) {
        reportError(tr("Cannot open results"),
                    tr("%1 has no model.json (written by an earlier version): open its model and use "
                       "File > Compare with results folder").arg(folder));
        return false;
    }
    removeAutosave();
    // The model is not tied to a file: Save asks where, so that the results folder is left alone.
    m_document->reset(*record->model, QString());
    m_document->setResults(reopened.result); // every chart, table and view as the run showed them
    forgetRuns();
    m_lastRun = record; // the next run in the GUI is compared with it in one click
    m_compare->clearRuns();
    m_compare->addRun(record);
    addRecentFile(QFileInfo(folder).absoluteFilePath());
    showTab(reopened.result && reopened.result->dynamics ? QStringLiteral("results") : QStringLiteral("compare"));
    QStringList missing;
    for (const std::string& m : reopened.missing) {
        missing << QString::fromStdString(m);
    }
    if (missing.isEmpty()) {
        statusBar()->showMessage(tr("Opened the results in %1 (the model and its saved run)").arg(folder), 8000);
    } else {
        statusBar()->showMessage(tr("Opened the results in %1; missing: %2").arg(folder, missing.join(QStringLiteral("; "))));
    }
    return true;
}

bool MainWindow::addComparison(const QString& folder) {
    if (m_compare->runCount() == 0 && m_lastRun) {
        m_compare->addRun(m_lastRun); // the document's latest run (or the folder opened) is the reference
    }
    QString error;
    if (!m_compare->addFolder(folder, &error)) {
        reportError(tr("Cannot compare"), error);
        return false;
    }
    showTab(QStringLiteral("compare"));
    return true;
}

void MainWindow::openResultsFolderInteractive() {
    if (!maybeSave()) {
        return;
    }
    const QString folder = QFileDialog::getExistingDirectory(this, tr("Open results folder"), QDir::currentPath());
    if (!folder.isEmpty()) {
        openResultsFolder(folder);
    }
}

void MainWindow::addComparisonInteractive() {
    const QString folder = QFileDialog::getExistingDirectory(this, tr("Compare with results folder"), QDir::currentPath());
    if (folder.isEmpty()) {
        return;
    }
    addComparison(folder);
}

bool MainWindow::showCompareTab(const QString& key) {
    static const QStringList pages = {QStringLiteral("compare"), QStringLiteral("compare-statistics"),
                                      QStringLiteral("compare-uplift"), QStringLiteral("compare-envelope"),
                                      QStringLiteral("compare-inputs")};
    const qsizetype page = pages.indexOf(key);
    if (page < 0) {
        return false;
    }
    m_tabs->setCurrentWidget(m_compare);
    m_compare->showPage(static_cast<ComparePanel::Page>(page));
    return true;
}

} // namespace catenary::ui
