// The run seen while it goes and run again: the contact-force chart that grows during a dynamic
// run, statics reused by a re-run after a dynamic edit, the accuracy choice of the editor and
// the error estimate in the statistics.

#include "ChartView.h"
#include "EditorPanel.h"
#include "MainWindow.h"
#include "ModelDocument.h"
#include "ModelTree.h"
#include "ResultsPanel.h"
#include "RunController.h"
#include "UiTestSupport.h"

#include <QChart>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QStatusBar>
#include <QTableWidget>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <memory>
#include <string>

using namespace catenary;
using namespace catenary::ui;
using namespace catenary::ui::test;

namespace {

class LiveRunTest : public ::testing::Test {
protected:
    void SetUp() override {
        m_window = std::make_unique<MainWindow>();
        m_window->setInteractive(false);
        QObject::connect(m_window.get(), &MainWindow::runFinished, [this](bool ok) {
            m_finished = true;
            m_succeeded = ok;
        });
        // what a failed run reported, for the message of a failing check
        QObject::connect(m_window.get(), &MainWindow::errorReported,
                         [this](const QString& message) { m_error = message.toStdString(); });
        // two pantographs; a short run
        ASSERT_TRUE(m_window->openFile(samplePath("dc-two-contact-wires.json")));
        m_window->document()->edit(QStringLiteral("short"), [](Model& m) {
            m.dynamics.duration = 1.5;
            m.analysis.from.reset(); // the whole run: the train does not reach the sample's section
            m.analysis.to.reset();
            m.dynamics.frameRate = 0.0;
            m.snapshots.times.clear();
        });
        ASSERT_TRUE(m_window->document()->problems().isEmpty());
    }
    void TearDown() override {
        if (m_window->runner()->isRunning()) {
            m_window->cancelRun();
            waitFor([this] { return !m_window->runner()->isRunning(); }, 5000);
        }
        m_window.reset();
    }
    // True when the run started, ended within the time and succeeded; else m_why says which not.
    bool runAndWait(int timeoutMs) {
        m_finished = false;
        m_error.clear();
        if (!m_window->startRun(true)) {
            m_why = "the run did not start (running: " + std::to_string(m_window->runner()->isRunning()) +
                    ", problems: " + std::to_string(m_window->document()->problems().size()) + ")";
            return false;
        }
        if (!waitFor([this] { return m_finished; }, timeoutMs)) {
            m_why = "the run did not end within " + std::to_string(timeoutMs) + " ms";
            return false;
        }
        m_why = m_succeeded ? std::string() : "the run failed or was cancelled: '" + m_error + "', status bar '" +
                                                  m_window->statusBar()->currentMessage().toStdString() + "'";
        return m_succeeded;
    }

    std::unique_ptr<MainWindow> m_window;
    bool m_finished = false;
    bool m_succeeded = false;
    std::string m_error;
    std::string m_why;
};

} // namespace

TEST_F(LiveRunTest, ContactChartGrowsDuringTheRunThenTheFinalChartReplacesIt) {
    ChartView* chart = m_window->results()->chart(ResultsPanel::ContactForce);
    m_finished = false;
    ASSERT_TRUE(m_window->startRun(true));
    qsizetype seenWhileRunning = 0;
    int seriesWhileRunning = 0;
    bool live = false;
    ASSERT_TRUE(waitFor(
        [&] {
            if (m_window->runner()->isRunning() && m_window->results()->isLive()) {
                live = true;
                seenWhileRunning = std::max(seenWhileRunning, chart->pointCount());
                seriesWhileRunning = chart->seriesCount();
            }
            return m_finished;
        },
        120000));
    ASSERT_TRUE(m_succeeded);
    EXPECT_TRUE(live);
    EXPECT_GT(seenWhileRunning, 10); // points before the run ended
    EXPECT_EQ(seriesWhileRunning, 2); // both pantographs
    // the final chart (filtered force, line marks) replaces the live one
    EXPECT_FALSE(m_window->results()->isLive());
    EXPECT_FALSE(chart->chart()->title().contains(QStringLiteral("running")));
    // one panel per pantograph: the panels together hold the force of both
    qsizetype finalPoints = 0;
    for (ChartView* panel : m_window->results()->contactPanels()) {
        finalPoints += panel->pointCount();
    }
    EXPECT_EQ(m_window->results()->contactPanels().size(), 2u);
    EXPECT_GT(finalPoints, seenWhileRunning / 2);
}

TEST_F(LiveRunTest, RerunAfterADynamicEditReusesTheStatics) {
    ASSERT_TRUE(runAndWait(120000)) << m_why;
    EXPECT_FALSE(m_window->document()->results()->staticsReused);
    m_window->document()->edit(QStringLiteral("shorter"), [](Model& m) { m.dynamics.duration = 1.0; });
    ASSERT_TRUE(runAndWait(120000)) << m_why;
    EXPECT_TRUE(m_window->document()->results()->staticsReused);
    EXPECT_TRUE(m_window->statusBar()->currentMessage().contains(QStringLiteral("reused from the previous run")));
    // a static edit: the statics are solved again
    m_window->document()->edit(QStringLiteral("tension"), [](Model& m) { m.sections[0].wires[0].tension *= 1.05; });
    ASSERT_TRUE(runAndWait(120000)) << m_why;
    EXPECT_FALSE(m_window->document()->results()->staticsReused);
}

TEST_F(LiveRunTest, AccuracyChoiceInTheEditorSurvivesSaveAndReload) {
    ModelDocument* document = m_window->document();
    ASSERT_TRUE(m_window->tree()->select({ItemRef::Discretization}));
    EditorPanel* editor = m_window->editor();
    auto* mode = editor->findChild<QComboBox*>(QStringLiteral("discretization.mode"));
    auto* accuracy = editor->findChild<QDoubleSpinBox*>(QStringLiteral("discretization.accuracy"));
    ASSERT_NE(mode, nullptr);
    ASSERT_NE(accuracy, nullptr);
    EXPECT_EQ(mode->currentIndex(), 0);
    EXPECT_FALSE(accuracy->isEnabled());
    mode->setCurrentIndex(1);
    ASSERT_TRUE(waitFor([&] { return document->model().discretization.accuracy.has_value(); }, 2000));
    accuracy = editor->findChild<QDoubleSpinBox*>(QStringLiteral("discretization.accuracy"));
    ASSERT_NE(accuracy, nullptr);
    EXPECT_TRUE(accuracy->isEnabled());
    EXPECT_EQ(accuracy->suffix(), QStringLiteral(" %"));
    accuracy->setValue(2.0); // percent
    ASSERT_TRUE(waitFor([&] { return document->model().discretization.accuracy == 0.02; }, 2000));
    auto* element = editor->findChild<QDoubleSpinBox*>(QStringLiteral("discretization.maxElementLength"));
    ASSERT_NE(element, nullptr);
    EXPECT_FALSE(element->isEnabled());
    auto* chosen = editor->findChild<QLabel*>(QStringLiteral("discretization.chosen"));
    ASSERT_NE(chosen, nullptr);
    EXPECT_TRUE(chosen->text().contains(QStringLiteral(" ms"))) << chosen->text().toStdString();
    EXPECT_TRUE(chosen->text().contains(QStringLiteral("DOFs"))) << chosen->text().toStdString();

    // the dynamics page: time step and Courant number are not used
    ASSERT_TRUE(m_window->tree()->select({ItemRef::Dynamics}));
    auto* step = m_window->editor()->findChild<QDoubleSpinBox*>(QStringLiteral("dynamics.timeStep"));
    ASSERT_NE(step, nullptr);
    EXPECT_FALSE(step->isEnabled());

    QTemporaryDir dir;
    const QString file = dir.filePath(QStringLiteral("accuracy.json"));
    ASSERT_TRUE(m_window->saveFile(file));
    ASSERT_TRUE(m_window->openFile(file));
    EXPECT_EQ(m_window->document()->model().discretization.accuracy, 0.02);
    ASSERT_TRUE(m_window->tree()->select({ItemRef::Discretization}));
    mode = m_window->editor()->findChild<QComboBox*>(QStringLiteral("discretization.mode"));
    ASSERT_NE(mode, nullptr);
    EXPECT_EQ(mode->currentIndex(), 1);
}

TEST_F(LiveRunTest, ErrorEstimateInTheStatistics) {
    m_window->setErrorEstimate(true);
    ASSERT_TRUE(runAndWait(240000));
    const auto result = m_window->document()->results();
    ASSERT_TRUE(result->errorEstimate.has_value());
    EXPECT_EQ(result->errorEstimate->pantographs.size(), 2u);
    QTableWidget* table = m_window->results()->statistics();
    ASSERT_GT(table->rowCount(), 0);
    ASSERT_NE(table->item(0, 3), nullptr);
    EXPECT_TRUE(table->item(0, 3)->text().contains(QStringLiteral("±"))) << table->item(0, 3)->text().toStdString();
    EXPECT_TRUE(m_window->statusBar()->currentMessage().contains(QStringLiteral("estimated error")));
}
