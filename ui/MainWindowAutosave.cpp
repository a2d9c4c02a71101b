// The main window's protection of unsaved edits: a periodic autosave of a modified model beside
// the settings, and the offer to recover it after a crash or a kill.
#include "MainWindow.h"
#include "ModelDocument.h"

#include "io/ModelIO.h"

#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QMessageBox>
#include <QSettings>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTimer>

namespace catenary::ui {

QString MainWindow::autosavePath() {
    const QString dir = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
    return QDir(dir).filePath(QStringLiteral("autosave.json"));
}

void MainWindow::setAutosaveInterval(int milliseconds) { m_autosave->setInterval(milliseconds); }

void MainWindow::autosaveNow() {
    if (!m_document->isModified() || !m_document->isValid()) {
        return; // nothing unsaved, or not writable as a model file yet
    }
    const QString path = autosavePath();
    QDir().mkpath(QFileInfo(path).absolutePath());
    try {
        saveModel(m_document->model(), path.toStdString());
        QSettings settings;
        settings.setValue(QStringLiteral("autosave/original"), m_document->filePath());
        settings.setValue(QStringLiteral("autosave/time"), QDateTime::currentDateTimeUtc());
    } catch (const std::exception& e) {
        statusBar()->showMessage(tr("Autosave failed: %1").arg(QString::fromUtf8(e.what())), 8000);
    }
}

void MainWindow::removeAutosave() {
    QFile::remove(autosavePath());
    QSettings settings;
    settings.remove(QStringLiteral("autosave"));
}

void MainWindow::offerRecovery() {
    const QString path = autosavePath();
    const QFileInfo autosave(path);
    if (!autosave.exists()) {
        return;
    }
    const QString original = QSettings().value(QStringLiteral("autosave/original")).toString();
    const QFileInfo originalInfo(original);
    if (!original.isEmpty() && originalInfo.exists() && originalInfo.lastModified() >= autosave.lastModified()) {
        removeAutosave(); // the file is newer: nothing to recover
        return;
    }
    const QString what = original.isEmpty() ? tr("an unsaved new model") : original;
    const auto answer = m_interactive
        ? QMessageBox::question(this, tr("Recover unsaved work"),
                                tr("Catenary Studio found unsaved changes of %1 from %2.\nRecover them?")
                                    .arg(what, autosave.lastModified().toString()),
                                QMessageBox::Yes | QMessageBox::No, QMessageBox::Yes)
        : QMessageBox::No;
    if (answer != QMessageBox::Yes) {
        removeAutosave();
        return;
    }
    try {
        const Model model = loadModel(path.toStdString());
        const bool haveOriginal = !original.isEmpty() && originalInfo.exists();
        m_document->reset(haveOriginal ? loadModel(original.toStdString()) : newModelTemplate(), original);
        // recovered content as one undoable edit, so the window shows it as modified
        m_document->edit(tr("Recover autosave"), [model](Model& m) { m = model; });
        statusBar()->showMessage(tr("Recovered unsaved changes."), 8000);
    } catch (const std::exception& e) {
        reportError(tr("Cannot recover"), QString::fromUtf8(e.what()));
    }
}

} // namespace catenary::ui
