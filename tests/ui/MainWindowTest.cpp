// Widget and chart tests on the offscreen platform: editing with undo, validation, runs on the
// worker thread, cancellation, result charts and their export, autosave, model problems.
#include "ChartView.h"
#include "EditorPanel.h"
#include "MainWindow.h"
#include "ModelDocument.h"
#include "ModelProblemPage.h"
#include "ModelTree.h"
#include "ResultsPanel.h"
#include "RunController.h"
#include "UiTestSupport.h"

#include "io/FieldInfo.h"
#include "io/ModelIO.h"
#include "run/Job.h"

#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>
#include <QUndoStack>

#include <gtest/gtest.h>

#include <memory>

using namespace catenary;
using namespace catenary::ui;
using namespace catenary::ui::test;

namespace {

class MainWindowTest : public ::testing::Test {
protected:
    void SetUp() override {
        m_window = std::make_unique<MainWindow>();
        m_window->setInteractive(false);
        connect();
        ASSERT_TRUE(m_window->openFile(samplePath("simple-catenary.json")));
        m_original = m_window->document()->canonicalText();
    }
    void TearDown() override {
        if (m_window->runner()->isRunning()) {
            m_window->cancelRun();
            waitFor([this] { return !m_window->runner()->isRunning(); }, 5000);
        }
        m_window.reset();
    }
    void connect() {
        QObject::connect(m_window.get(), &MainWindow::runFinished, [this](bool ok) {
            m_finished = true;
            m_succeeded = ok;
        });
    }
    bool runAndWait(bool dynamics, int timeoutMs) {
        m_finished = false;
        if (!m_window->startRun(dynamics)) {
            return false;
        }
        return waitFor([this] { return m_finished; }, timeoutMs) && m_succeeded;
    }
    QDoubleSpinBox* spin(const char* name) {
        return m_window->editor()->findChild<QDoubleSpinBox*>(QLatin1String(name));
    }

    std::unique_ptr<MainWindow> m_window;
    std::string m_original;
    bool m_finished = false;
    bool m_succeeded = false;
};

} // namespace

// The editor's number fields stop at the file validator's limits (io/FieldInfo.h) and show the
// key's unit; before, they accepted -1e12..1e12 and the file refused the value afterwards.
TEST_F(MainWindowTest, EditorLimitsAreTheFormatLimits) {
    ASSERT_TRUE(m_window->tree()->select({ItemRef::Wire, 0, 1}));
    QDoubleSpinBox* tension = spin("wire.tension");
    ASSERT_NE(tension, nullptr);
    const FieldInfo* info = fieldInfo("/sections/0/wires/1/tension_N");
    ASSERT_NE(info, nullptr);
    EXPECT_DOUBLE_EQ(tension->minimum(), info->minimum);
    EXPECT_DOUBLE_EQ(tension->maximum(), info->maximum);
    EXPECT_EQ(tension->suffix(), QStringLiteral(" N"));
    tension->setValue(-5.0); // clamped to the minimum, not passed on as an invalid tension
    EXPECT_DOUBLE_EQ(tension->value(), info->minimum);
    QDoubleSpinBox* presag = spin("wire.presag");
    ASSERT_NE(presag, nullptr);
    EXPECT_DOUBLE_EQ(presag->maximum(), 5.0);
    EXPECT_EQ(presag->suffix(), QStringLiteral(" m"));

    ASSERT_TRUE(m_window->tree()->select({ItemRef::Train}));
    QDoubleSpinBox* speed = spin("train.speed");
    ASSERT_NE(speed, nullptr);
    EXPECT_DOUBLE_EQ(speed->maximum(), 1000.0);
    EXPECT_EQ(speed->suffix(), QStringLiteral(" km/h"));
}

TEST_F(MainWindowTest, EditThroughEditorAndUndo) {
    ModelDocument* document = m_window->document();
    ASSERT_TRUE(m_window->tree()->select({ItemRef::Wire, 0, 1}));
    QDoubleSpinBox* tension = spin("wire.tension");
    ASSERT_NE(tension, nullptr);
    EXPECT_DOUBLE_EQ(tension->value(), 20000.0);
    tension->setValue(21500.0);
    ASSERT_TRUE(waitFor([&] { return document->model().sections[0].wires[1].tension == 21500.0; }, 2000));
    EXPECT_TRUE(document->isModified());
    EXPECT_TRUE(m_window->isWindowModified());
    EXPECT_NE(document->canonicalText(), m_original);

    document->undoStack()->undo();
    EXPECT_EQ(document->canonicalText(), m_original);
    EXPECT_FALSE(document->isModified());
    EXPECT_DOUBLE_EQ(spin("wire.tension")->value(), 20000.0); // the form follows the undo
    document->undoStack()->redo();
    EXPECT_DOUBLE_EQ(document->model().sections[0].wires[1].tension, 21500.0);
}

TEST_F(MainWindowTest, ValidationNamesFieldAndRefusesRun) {
    ModelDocument* document = m_window->document();
    document->edit(QStringLiteral("bad tension"), [](Model& m) { m.sections[0].wires[1].tension = -5.0; });
    ASSERT_FALSE(document->problems().isEmpty());
    EXPECT_EQ(document->problems().front().path, QStringLiteral("/sections/0/wires/1/tension_N"));
    EXPECT_FALSE(m_window->startRun(false));
    document->undoStack()->undo();
    EXPECT_TRUE(document->problems().isEmpty());
}

TEST_F(MainWindowTest, StaticRunFillsCharts) {
    ASSERT_TRUE(runAndWait(false, 60000));
    ASSERT_NE(m_window->document()->results(), nullptr);
    ResultsPanel* results = m_window->results();
    EXPECT_EQ(results->chart(ResultsPanel::WireHeights)->seriesCount(), 2);
    EXPECT_GT(results->chart(ResultsPanel::WireHeights)->pointCount(), 100);
    EXPECT_GT(results->chart(ResultsPanel::DropperLengths)->pointCount(), 20);
    EXPECT_GT(results->chart(ResultsPanel::DropperForces)->pointCount(), 20);

    QTemporaryDir dir;
    const QString png = dir.filePath(QStringLiteral("heights.png"));
    ASSERT_TRUE(results->chart(ResultsPanel::WireHeights)->exportPng(png, QSize(900, 600)));
    const QImage image(png);
    ASSERT_FALSE(image.isNull());
    EXPECT_EQ(image.size(), QSize(900, 600));
    EXPECT_GT(distinctColours(image), 20);
    image.save(QStringLiteral("chart-test.png")); // kept in the test directory for a look

    const QString csv = dir.filePath(QStringLiteral("heights.csv"));
    ASSERT_TRUE(results->chart(ResultsPanel::WireHeights)->exportCsv(csv));
    QFile file(csv);
    ASSERT_TRUE(file.open(QIODevice::ReadOnly));
    const QList<QByteArray> lines = file.readAll().split('\n');
    EXPECT_GT(lines.size(), 100);
    EXPECT_TRUE(lines.front().startsWith("series,"));
}

TEST_F(MainWindowTest, ShortDynamicRun) {
    m_window->document()->edit(QStringLiteral("short"), [](Model& m) {
        m.dynamics.duration = 0.05;
        m.snapshots.times.clear();
    });
    ASSERT_TRUE(runAndWait(true, 60000));
    const auto results = m_window->document()->results();
    ASSERT_NE(results, nullptr);
    ASSERT_TRUE(results->dynamics.has_value());
    ChartView* chart = m_window->results()->chart(ResultsPanel::ProbeDisplacement);
    EXPECT_EQ(chart->seriesCount(), 2);
    EXPECT_GT(chart->pointCount(), 10);
    EXPECT_GT(m_window->results()->chart(ResultsPanel::ProbeVelocity)->pointCount(), 10);
}

TEST_F(MainWindowTest, CancelLongRunLeavesWindowUsable) {
    m_window->document()->edit(QStringLiteral("long"), [](Model& m) { m.dynamics.duration = 500.0; });
    m_finished = false;
    ASSERT_TRUE(m_window->startRun(true));
    settle(1500); // statics, then into the dynamics
    ASSERT_TRUE(m_window->runner()->isRunning());
    QElapsedTimer clock;
    clock.start();
    m_window->cancelRun();
    ASSERT_TRUE(waitFor([this] { return m_finished; }, 5000));
    EXPECT_LT(clock.elapsed(), 1000);
    EXPECT_FALSE(m_succeeded);
    EXPECT_FALSE(m_window->runner()->isRunning());
    // usable afterwards: edit, undo and a new run
    m_window->document()->undoStack()->undo();
    EXPECT_EQ(m_window->document()->canonicalText(), m_original);
    ASSERT_TRUE(runAndWait(false, 60000));
}

TEST_F(MainWindowTest, RunFailureIsReportedNotFatal) {
    QString reported;
    QObject::connect(m_window.get(), &MainWindow::errorReported, [&](const QString& m) { reported = m; });
    m_window->document()->edit(QStringLiteral("no iterations"), [](Model& m) {
        m.statics.maxIterations = 1;
        m.statics.maxFormIterations = 1;
    });
    m_finished = false;
    ASSERT_TRUE(m_window->startRun(false));
    ASSERT_TRUE(waitFor([this] { return m_finished; }, 60000));
    // either a converged=false result or a reported error; never a crash
    EXPECT_TRUE(!m_succeeded ? !reported.isEmpty() : m_window->document()->results() != nullptr);
}

TEST_F(MainWindowTest, AutosaveAndRecovery) {
    m_window->document()->edit(QStringLiteral("rename"), [](Model& m) { m.name = "autosaved"; });
    m_window->autosaveNow();
    ASSERT_TRUE(QFileInfo::exists(MainWindow::autosavePath()));
    EXPECT_EQ(loadModel(MainWindow::autosavePath().toStdString()).name, "autosaved");
    // a clean save removes it
    QTemporaryDir dir;
    ASSERT_TRUE(m_window->saveFile(dir.filePath(QStringLiteral("saved.json"))));
    EXPECT_FALSE(QFileInfo::exists(MainWindow::autosavePath()));
    EXPECT_FALSE(m_window->document()->isModified());
    EXPECT_EQ(loadModel(dir.filePath(QStringLiteral("saved.json")).toStdString()).name, "autosaved");
}

TEST_F(MainWindowTest, TreeAddRemoveUndo) {
    ModelDocument* document = m_window->document();
    ASSERT_TRUE(m_window->tree()->select({ItemRef::Probes}));
    m_window->tree()->addItem();
    EXPECT_EQ(document->model().probes.size(), 3u);
    EXPECT_EQ(m_window->tree()->currentRef().kind, ItemRef::Probe);
    m_window->tree()->removeItem();
    EXPECT_EQ(document->model().probes.size(), 2u);
    document->undoStack()->undo();
    document->undoStack()->undo();
    EXPECT_EQ(document->canonicalText(), m_original);
}

// Edit > Add or remove stitch wire: one click stitches the selected section (the messenger's
// droppers on the stitch wires move to them), the model stays valid and solves; the next click
// takes it away again; undo restores the line as it was.
TEST_F(MainWindowTest, StitchWireInOneClick) {
    ModelDocument* document = m_window->document();
    ASSERT_TRUE(m_window->tree()->select({ItemRef::Section, 0}));
    QString reason;
    ASSERT_TRUE(m_window->tree()->toggleStitchWire(&reason)) << reason.toStdString();
    const SectionSpec& section = document->model().sections[0];
    ASSERT_EQ(section.wires.back().role, WireRole::Stitch);
    EXPECT_EQ(section.wires.back().stitchLength.value_or(0.0), 14.0); // spans of 50 m
    EXPECT_EQ(m_window->tree()->currentRef().kind, ItemRef::Wire);   // the new wire in the editor
    EXPECT_NO_THROW(validateModel(document->model()));
    EXPECT_TRUE(runAndWait(false, 60000));
    ASSERT_TRUE(document->results());
    int stitches = 0;
    for (const MeshWire& w : document->results()->mesh.wires) {
        stitches += w.stitchSupport >= 0 ? 1 : 0;
    }
    EXPECT_EQ(stitches, 3); // the intermediate supports of four spans
    ASSERT_TRUE(m_window->tree()->toggleStitchWire(&reason));
    for (const WireSpec& w : document->model().sections[0].wires) {
        EXPECT_NE(w.role, WireRole::Stitch);
    }
    document->undoStack()->undo();
    document->undoStack()->undo();
    EXPECT_EQ(document->canonicalText(), m_original);
    // a section without a messenger cannot take one, and says why
    ASSERT_TRUE(m_window->openFile(samplePath("model-problem-1.json")));
    ASSERT_TRUE(m_window->tree()->select({ItemRef::Section, 0}));
    EXPECT_FALSE(m_window->tree()->toggleStitchWire(&reason));
    EXPECT_TRUE(reason.contains(QStringLiteral("no messenger"))) << reason.toStdString();
}

TEST(ModelProblemPageTest, RunsProblemOneAgainstExact) {
    ModelProblemPage page;
    page.setProblem(1);
    page.setIntegrators(false, false, true);
    bool done = false;
    QObject::connect(&page, &ModelProblemPage::finished, [&] { done = true; });
    QObject::connect(&page, &ModelProblemPage::failed, [&](const QString& m) { ADD_FAILURE() << m.toStdString(); done = true; });
    page.run();
    ASSERT_TRUE(waitFor([&] { return done; }, 60000));
    EXPECT_EQ(page.displacementChart()->seriesCount(), 2); // exact + one scheme
    EXPECT_GT(page.displacementChart()->pointCount(), 100);
    EXPECT_TRUE(page.errorText().contains(QStringLiteral("displacement error")));
}

TEST(RunControllerTest, RemainingTimeEstimate) {
    EXPECT_LT(RunController::remainingSeconds(0.1, 0.5), 0.0);
    EXPECT_NEAR(RunController::remainingSeconds(10.0, 0.25), 30.0, 1e-12);
}

TEST(EditorPanelTest, NumberLists) {
    std::vector<double> values;
    ASSERT_TRUE(parseNumberList(QStringLiteral("4, 11;18  25"), values));
    EXPECT_EQ(values, (std::vector<double>{4, 11, 18, 25}));
    EXPECT_FALSE(parseNumberList(QStringLiteral("4, x"), values));
    EXPECT_EQ(formatNumberList({50, 52.5}), QStringLiteral("50, 52.5"));
}
