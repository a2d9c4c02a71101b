// An edit is never lost (docs/user-guide.md, "Autosave and recovery"): a model with unsaved
// changes is autosaved valid or not; an unattended window leaves the autosave and the recent
// files alone, so a crashed session's edit is still offered at the next interactive start; a
// recovery of the file named on the command line is not read over by that file.
#include "MainWindow.h"
#include "ModelDocument.h"
#include "UiTestSupport.h"

#include "io/InputFile.h"
#include "io/ModelIO.h"

#include <QAbstractButton>
#include <QApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QMessageBox>
#include <QPointer>
#include <QProcess>
#include <QProcessEnvironment>
#include <QSettings>
#include <QTemporaryDir>
#include <QTimer>
#include <QUndoStack>

#include <gtest/gtest.h>

#include <csignal>
#include <sys/stat.h>
#include <memory>

using namespace catenary;
using namespace catenary::ui;
using namespace catenary::ui::test;

namespace {

QByteArray readAll(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

// Answers the next message box with `button` and records its text (the recovery question; any
// other dialog is answered the same way, so a test never blocks).
class Answerer {
public:
    explicit Answerer(QMessageBox::StandardButton button) {
        QObject::connect(&m_timer, &QTimer::timeout, [this, button] {
            if (auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget())) {
                m_texts << box->text();
                if (QAbstractButton* b = box->button(button)) {
                    b->click();
                } else {
                    box->reject();
                }
            }
        });
        m_timer.start(20);
    }
    const QStringList& texts() const { return m_texts; }

private:
    QTimer m_timer;
    QStringList m_texts;
};

class SessionFiles : public ::testing::Test {
protected:
    void SetUp() override {
        QFile::remove(MainWindow::autosavePath());
        QSettings().remove(QStringLiteral("autosave"));
        QSettings().setValue(QStringLiteral("recentFiles"), QStringList{QStringLiteral("/some/earlier.json")});
        m_model = m_dir.filePath(QStringLiteral("line.json"));
        ASSERT_TRUE(QFile::copy(samplePath("simple-catenary.json"), m_model));
    }
    void TearDown() override {
        QFile::remove(MainWindow::autosavePath());
        QSettings().remove(QStringLiteral("autosave"));
        QSettings().remove(QStringLiteral("recentFiles"));
    }
    // A session that opens the model, edits it, autosaves and is killed (never closed).
    void crashAfterAnEdit(const std::string& name) {
        auto window = std::make_unique<MainWindow>();
        window->setInteractive(false);
        ASSERT_TRUE(window->openFile(m_model));
        window->document()->edit(QStringLiteral("rename"), [name](Model& m) { m.name = name; });
        settle(1100); // the autosave is newer than the file by more than the clock's resolution
        window->autosaveNow();
        ASSERT_TRUE(QFileInfo::exists(MainWindow::autosavePath()));
        window.release()->deleteLater(); // as a kill: no close event, the autosave stays
        settle();
    }
    QTemporaryDir m_dir;
    QString m_model;
};

} // namespace

TEST_F(SessionFiles, AModelWithProblemsIsAutosavedAndRecovered) {
    crashAfterAnEdit(""); // an empty name is a problem of the model
    const Model saved = parseModelUnvalidated(readInputFile(MainWindow::autosavePath().toStdString(), "autosave"), {});
    EXPECT_EQ(saved.name, "");
    MainWindow window;
    Answerer yes(QMessageBox::Yes);
    ASSERT_TRUE(window.offerRecovery());
    EXPECT_EQ(window.document()->model().name, "");
    EXPECT_FALSE(window.document()->isValid()); // shown with its problem, as it was left
    EXPECT_TRUE(window.document()->isModified());
    window.setInteractive(false);
}

TEST_F(SessionFiles, AnUnattendedRunLeavesTheAutosaveAndTheRecentFiles) {
    crashAfterAnEdit("edited before the crash");
    const QByteArray autosave = readAll(MainWindow::autosavePath());
    const QStringList recent = QSettings().value(QStringLiteral("recentFiles")).toStringList();
    {
        // as catenary-studio MODEL --dxf x.dxf sets it up (app/gui/main.cpp)
        MainWindow batch;
        batch.setInteractive(false);
        batch.setPersistent(false);
        EXPECT_FALSE(batch.offerRecovery());
        ASSERT_TRUE(batch.openAtStart(m_model));
        batch.document()->edit(QStringLiteral("batch edit"), [](Model& m) { m.name = "batch"; });
        batch.autosaveNow();
        ASSERT_TRUE(batch.exportDxf(m_dir.filePath(QStringLiteral("x.dxf"))));
        EXPECT_TRUE(batch.close());
    }
    EXPECT_EQ(readAll(MainWindow::autosavePath()), autosave);
    EXPECT_EQ(QSettings().value(QStringLiteral("recentFiles")).toStringList(), recent);
    EXPECT_EQ(QSettings().value(QStringLiteral("autosave/original")).toString(), QFileInfo(m_model).absoluteFilePath());
    // the next interactive start offers the edit
    MainWindow window;
    Answerer yes(QMessageBox::Yes);
    ASSERT_TRUE(window.offerRecovery());
    ASSERT_EQ(yes.texts().size(), 1);
    EXPECT_TRUE(yes.texts().front().contains(QFileInfo(m_model).fileName())) << yes.texts().front().toStdString();
    EXPECT_EQ(window.document()->model().name, "edited before the crash");
    window.setInteractive(false);
}

TEST_F(SessionFiles, RecoveryOfTheFileOnTheCommandLineKeepsTheEdit) {
    crashAfterAnEdit("recovered edit");
    MainWindow window;
    Answerer yes(QMessageBox::Yes);
    ASSERT_TRUE(window.offerRecovery());
    ASSERT_TRUE(window.openAtStart(m_model)); // catenary-studio line.json after the crash
    EXPECT_EQ(yes.texts().size(), 1);          // the recovery question only
    EXPECT_EQ(window.document()->model().name, "recovered edit");
    EXPECT_TRUE(window.document()->isModified()); // Quit asks before dropping it
    EXPECT_EQ(window.document()->filePath(), QFileInfo(m_model).absoluteFilePath());
    EXPECT_TRUE(QFileInfo::exists(MainWindow::autosavePath()));
    // undo goes back to the file's content: the recovery is one edit
    window.document()->undoStack()->undo();
    EXPECT_EQ(window.document()->model().name, loadModel(m_model.toStdString()).name);
    window.setInteractive(false);
}

TEST_F(SessionFiles, AnotherFileOnTheCommandLineAsksBeforeDroppingTheRecovery) {
    crashAfterAnEdit("recovered edit");
    MainWindow window;
    {
        Answerer yes(QMessageBox::Yes);
        ASSERT_TRUE(window.offerRecovery());
    }
    Answerer cancel(QMessageBox::Cancel);
    ASSERT_TRUE(window.openAtStart(samplePath("model-problem-1.json")));
    ASSERT_EQ(cancel.texts().size(), 1);
    EXPECT_TRUE(cancel.texts().front().contains(QStringLiteral("unsaved changes")));
    EXPECT_EQ(window.document()->model().name, "recovered edit"); // cancelled: kept
    EXPECT_TRUE(QFileInfo::exists(MainWindow::autosavePath()));
    window.setInteractive(false);
}

// catenary-studio itself, with its settings and data folders in a temporary home: a crashed
// session's autosave and recent files survive unattended runs byte for byte (needs a display).
TEST(CommandLineSession, UnattendedRunsLeaveACrashedSessionsAutosave) {
    QTemporaryDir home;
    const QString data = home.filePath(QStringLiteral("data/CatenaryStudio/catenary-studio"));
    const QString config = home.filePath(QStringLiteral("config/CatenaryStudio"));
    ASSERT_TRUE(QDir().mkpath(data) && QDir().mkpath(config));
    const QString model = home.filePath(QStringLiteral("line.json"));
    ASSERT_TRUE(QFile::copy(samplePath("simple-catenary.json"), model));
    // what a killed session leaves: the autosave of its edit and the settings naming its file
    Model edited = loadModel(model.toStdString());
    edited.name = "unsaved edit";
    const QString autosave = data + QStringLiteral("/autosave.json");
    saveModel(edited, autosave.toStdString());
    const QString conf = config + QStringLiteral("/catenary-studio.conf");
    {
        QFile f(conf);
        ASSERT_TRUE(f.open(QIODevice::WriteOnly));
        f.write(QStringLiteral("[General]\nrecentFiles=/some/earlier.json\n\n[autosave]\noriginal=%1\n")
                    .arg(model).toUtf8());
    }
    const QByteArray autosaveBytes = readAll(autosave), confBytes = readAll(conf);
    const QList<QStringList> runs{
        {model, QStringLiteral("--dxf"), home.filePath(QStringLiteral("x.dxf"))},
        {model, QStringLiteral("--size"), QStringLiteral("800x600"), QStringLiteral("--screenshot"),
         home.filePath(QStringLiteral("x.png"))}};
    for (const QStringList& arguments : runs) {
        QProcess process;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert(QStringLiteral("HOME"), home.path());
        env.insert(QStringLiteral("XDG_CONFIG_HOME"), home.filePath(QStringLiteral("config")));
        env.insert(QStringLiteral("XDG_DATA_HOME"), home.filePath(QStringLiteral("data")));
        process.setProcessEnvironment(env);
        process.start(QStringLiteral(CATENARY_STUDIO_PATH), arguments);
        ASSERT_TRUE(process.waitForFinished(120000)) << arguments.join(' ').toStdString();
        EXPECT_EQ(process.exitCode(), 0) << process.readAllStandardError().toStdString();
        EXPECT_EQ(readAll(autosave), autosaveBytes) << arguments.join(' ').toStdString();
        EXPECT_EQ(readAll(conf), confBytes) << arguments.join(' ').toStdString();
    }
    EXPECT_TRUE(QFileInfo::exists(home.filePath(QStringLiteral("x.dxf"))));
    EXPECT_TRUE(QFileInfo::exists(home.filePath(QStringLiteral("x.png"))));
}

// The unattended exports write only regular files: a FIFO or a device is refused before the
// run with one line naming it and left as it was (util/AtomicFile); a link is written through.
TEST(CommandLineSession, ExportsRefuseAFifoOrADeviceAndWriteThroughALink) {
    QTemporaryDir dir;
    const QString fifo = dir.filePath(QStringLiteral("drawing.dxf"));
    ASSERT_EQ(::mkfifo(QFile::encodeName(fifo).constData(), 0644), 0);
    const QString gifFifo = dir.filePath(QStringLiteral("run.gif"));
    ASSERT_EQ(::mkfifo(QFile::encodeName(gifFifo).constData(), 0644), 0);
    const QString real = dir.filePath(QStringLiteral("real.dxf")), link = dir.filePath(QStringLiteral("link.dxf"));
    ASSERT_TRUE(QFile(real).open(QIODevice::WriteOnly));
    ASSERT_TRUE(QFile::link(real, link));
    struct Case {
        QStringList arguments;
        QString named;
    };
    const QString model = samplePath("simple-catenary.json");
    for (const Case& c : {Case{{model, QStringLiteral("--dxf"), fifo}, QStringLiteral("it is a FIFO, not a regular file")},
                          Case{{model, QStringLiteral("--screenshot"), QStringLiteral("/dev/null")},
                               QStringLiteral("cannot write /dev/null: it is a character device")},
                          Case{{model, QStringLiteral("--run"), QStringLiteral("--animation"), gifFifo},
                               QStringLiteral("it is a FIFO")}}) {
        QProcess process;
        process.start(QStringLiteral(CATENARY_STUDIO_PATH), c.arguments);
        ASSERT_TRUE(process.waitForFinished(60000));
        const QString errors = QString::fromUtf8(process.readAllStandardError());
        EXPECT_EQ(process.exitCode(), 2) << errors.toStdString();
        EXPECT_TRUE(errors.contains(c.named)) << errors.toStdString();
        EXPECT_EQ(errors.count(QStringLiteral("catenary-studio:")), 1) << errors.toStdString();
    }
    struct stat st {};
    ASSERT_EQ(::lstat(QFile::encodeName(fifo).constData(), &st), 0);
    EXPECT_TRUE(S_ISFIFO(st.st_mode));
    QProcess process;
    process.start(QStringLiteral(CATENARY_STUDIO_PATH), {model, QStringLiteral("--dxf"), link});
    ASSERT_TRUE(process.waitForFinished(60000));
    EXPECT_EQ(process.exitCode(), 0) << process.readAllStandardError().toStdString();
    EXPECT_TRUE(QFileInfo(link).isSymLink());
    EXPECT_GT(QFileInfo(real).size(), 1000); // the drawing went to the link's file
}
