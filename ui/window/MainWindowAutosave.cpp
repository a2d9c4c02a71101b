// The main window's protection of unsaved edits: a periodic autosave of a modified model beside
// the settings (valid or not: an edit in progress often is not), and the offer to recover it
// after a crash or a kill. Unattended runs (setPersistent(false)) leave the autosave alone.
#include "MainWindow.h"
#include "ModelDocument.h"

#include "io/InputFile.h"
#include "io/ModelIO.h"
#include "util/AtomicFile.h"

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

namespace {

// The same file, links and relative names resolved (absolute names when a file is missing).
bool sameFile(const QString& a, const QString& b) {
    const QFileInfo fa(a), fb(b);
    if (fa.exists() && fb.exists()) {
        return fa.canonicalFilePath() == fb.canonicalFilePath();
    }
    return fa.absoluteFilePath() == fb.absoluteFilePath();
}

} // namespace

QString MainWindow::autosavePath() {
    const QString dir = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
    return QDir(dir).filePath(QStringLiteral("autosave.json"));
}

void MainWindow::setAutosaveInterval(int milliseconds) { m_autosave->setInterval(milliseconds); }

void MainWindow::autosaveNow() {
    if (!m_persistent || !m_document->isModified()) {
        return; // an unattended run, or nothing unsaved
    }
    const QString path = autosavePath();
    QDir().mkpath(QFileInfo(path).absolutePath());
    try {
        // without validation: a model with problems (an empty name) is an edit to keep all the same
        writeFileAtomically(QFile::encodeName(path).toStdString(), serializeModelUnvalidated(m_document->model()));
        QSettings settings;
        settings.setValue(QStringLiteral("autosave/original"), m_document->filePath());
        settings.setValue(QStringLiteral("autosave/time"), QDateTime::currentDateTimeUtc());
    } catch (const std::exception& e) {
        statusBar()->showMessage(tr("Autosave failed: %1").arg(QString::fromUtf8(e.what())), 8000);
    }
}

void MainWindow::removeAutosave() {
    if (!m_persistent) {
        return; // the autosave may be a crashed session's: only an interactive session settles it
    }
    QFile::remove(autosavePath());
    QSettings settings;
    settings.remove(QStringLiteral("autosave"));
    m_recovered = false;
}

bool MainWindow::offerRecovery() {
    const QString path = autosavePath();
    const QFileInfo autosave(path);
    if (!m_persistent || !autosave.exists()) {
        return false;
    }
    const QString original = QSettings().value(QStringLiteral("autosave/original")).toString();
    const QFileInfo originalInfo(original);
    if (!original.isEmpty() && originalInfo.exists() && originalInfo.lastModified() >= autosave.lastModified()) {
        removeAutosave(); // the file is newer: nothing to recover
        return false;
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
        return false;
    }
    try {
        // a survey file named relative to the model is found beside the model, not the autosave
        const std::filesystem::path base = QFile::encodeName(
            original.isEmpty() ? QDir::currentPath() : originalInfo.absolutePath()).toStdString();
        const Model model =
            parseModelUnvalidated(readInputFile(QFile::encodeName(path).toStdString(), "autosave file"), base);
        Model start = newModelTemplate();
        if (!original.isEmpty() && originalInfo.exists()) {
            try {
                start = loadModel(QFile::encodeName(original).toStdString());
            } catch (const std::exception&) {
                // the file on disk no longer loads: the recovered content is what counts
            }
        }
        m_document->reset(start, original);
        // recovered content as one undoable edit, so the window shows it as modified
        m_document->edit(tr("Recover autosave"), [model](Model& m) { m = model; });
        m_recovered = true;
        m_recoveredFrom = original;
        statusBar()->showMessage(tr("Recovered unsaved changes."), 8000);
        return true;
    } catch (const std::exception& e) {
        // kept aside, never deleted: the edits may still be taken from it by hand
        const QString aside = QFileInfo(path).absoluteDir().filePath(
            QStringLiteral("autosave-unreadable-%1.json")
                .arg(QDateTime::currentDateTimeUtc().toString(QStringLiteral("yyyyMMdd-HHmmss"))));
        QFile::rename(path, aside);
        QSettings().remove(QStringLiteral("autosave"));
        reportError(tr("Cannot recover"),
                    tr("%1\nThe autosave is kept as %2.").arg(QString::fromUtf8(e.what()), aside));
        return false;
    }
}

bool MainWindow::openAtStart(const QString& path) {
    if (m_recovered && !m_recoveredFrom.isEmpty() && !QFileInfo(path).isDir() && sameFile(path, m_recoveredFrom)) {
        // reading the file would put its older content over the recovered edits
        statusBar()->showMessage(tr("Kept the recovered changes of %1 (the file on disk is older).").arg(path), 10000);
        return true;
    }
    if (!maybeSave()) {
        return true; // cancelled: the recovered edits stay in the window
    }
    return openFile(path);
}

} // namespace catenary::ui
