// What a designer reads off the results, the comparison and the editor: one contact-force panel
// per pantograph with the x axis fitted to the line and each pantograph's uplift at the supports;
// a comparison that lists exactly the inputs that changed and names the runs by them; the results
// tabs fit a 1280 px window; the dropper editor counts spans from 1 as the charts do.
#include "../TestModels.h"

#include "ChartView.h"
#include "CompareInputs.h"
#include "ComparePanel.h"
#include "EditorPanel.h"
#include "MainWindow.h"
#include "ModelDocument.h"
#include "ModelTree.h"
#include "ResultCharts.h"
#include "ResultsPanel.h"
#include "StudyPanel.h"
#include "UiTestSupport.h"

#include "io/ModelIO.h"
#include "run/Job.h"
#include "run/ResultReader.h"

#include <QAbstractAxis>
#include <QPlainTextEdit>
#include <QTabBar>
#include <QTabWidget>
#include <QTableWidget>
#include <QValueAxis>

#include <gtest/gtest.h>

#include <filesystem>
#include <memory>

using namespace catenary;
using namespace catenary::ui;
using namespace catenary::ui::test;

namespace {

// Four 50 m spans (x = 0 ... 200 m), a train of two pantographs 20 m apart.
Model twoPantographModel(double speedMs = 40.0) {
    Model model = catenary::test::simpleCatenary(4, 50.0);
    model.name = "readability test";
    model.dynamics.plane = Plane::Vertical;
    model.dynamics.duration = 2.0;
    catenary::test::addTrain(model, catenary::test::twoMassPantograph(120.0), speedMs, 40.0, {0.0, -20.0});
    return model;
}

struct SampleRun {
    Model model;
    std::shared_ptr<const JobResult> result;
};

const SampleRun& twoPantographRun() {
    static const SampleRun run = [] {
        SampleRun r;
        r.model = twoPantographModel();
        r.result = std::make_shared<JobResult>(runJob(r.model, true));
        return r;
    }();
    return run;
}

QValueAxis* xAxis(ChartView* chart) {
    for (QAbstractAxis* a : chart->chart()->axes(Qt::Horizontal)) {
        if (auto* value = qobject_cast<QValueAxis*>(a)) {
            return value;
        }
    }
    return nullptr;
}

} // namespace

TEST(Readability, TwoPantographsGiveOnePanelEachWithTheXAxisOfTheLine) {
    const SampleRun& run = twoPantographRun();
    ASSERT_TRUE(run.result->contact.has_value());
    ASSERT_EQ(run.result->contact->pantographs.size(), 2u);
    ModelDocument document;
    document.reset(run.model, QString());
    document.setResults(run.result);
    ResultsPanel panel(&document);
    panel.resize(1200, 800);
    const std::vector<ChartView*> panels = panel.contactPanels();
    ASSERT_EQ(panels.size(), 2u);
    for (std::size_t k = 0; k < panels.size(); ++k) {
        QValueAxis* x = xAxis(panels[k]);
        ASSERT_NE(x, nullptr);
        // the line runs from 0 to 200 m: the axis too, not widened to round numbers
        EXPECT_NEAR(x->min(), 0.0, 1e-9);
        EXPECT_NEAR(x->max(), 200.0, 1e-9);
        EXPECT_TRUE(panels[k]->chart()->title().contains(QStringLiteral("P%1").arg(k + 1)))
            << panels[k]->chart()->title().toStdString();
        EXPECT_GT(panels[k]->pointCount(), 100);
    }
    // a zoom in one panel is followed by the other
    panels[0]->setXRange(60.0, 110.0);
    EXPECT_NEAR(xAxis(panels[1])->min(), 60.0, 1e-9);
    EXPECT_NEAR(xAxis(panels[1])->max(), 110.0, 1e-9);
    // all in one chart again
    panel.setContactOptions(false, -2);
    EXPECT_EQ(panel.contactPanels().size(), 1u);
    panel.setContactOptions(false, -1);
    EXPECT_EQ(panel.contactPanels().size(), 2u);

    // each pantograph's uplift as it passes a support: at most the line's largest there (the
    // largest over the whole run and both pantographs; 0.5 mm for the sampling of the head)
    const std::vector<PantographSupportUplift> each = supportUpliftPerPantograph(run.model, *run.result);
    ASSERT_EQ(each.size(), 2u);
    for (const PantographSupportUplift& p : each) {
        ASSERT_FALSE(p.supports.empty()) << p.pantograph;
        for (const SupportPassUplift& u : p.supports) {
            double lineMax = -1.0;
            for (const SupportUplift& s : run.result->contact->supportUplift) {
                if (s.wire == u.wire && std::abs(s.x - u.x) < 1e-9) {
                    lineMax = s.maxUplift;
                }
            }
            ASSERT_GE(lineMax, 0.0);
            EXPECT_LE(u.uplift, lineMax + 5e-4) << p.pantograph << " at " << u.x << " m";
        }
    }
    // the uplift chart shows both pantographs and names them in its note
    ChartView* uplift = panel.chart(ResultsPanel::SupportUplift);
    EXPECT_TRUE(uplift->note().contains(QStringLiteral("P1:")) && uplift->note().contains(QStringLiteral("P2:")))
        << uplift->note().toStdString();
}

TEST(Readability, ComparisonListsExactlyTheChangedInputsAndEachVerdict) {
    Model slow = twoPantographModel(40.0);
    Model fast = twoPantographModel(70.0);
    slow.train.pantographs.pop_back(); // one pantograph: a shorter run
    fast.train.pantographs.pop_back();
    fast.sections[0].droppers[0].axialStiffness = 1.0e4;
    const JobResult slowJob = runJob(slow, true);
    const JobResult fastJob = runJob(fast, true);
    ComparePanel panel;
    panel.resize(1200, 700);
    panel.addRun(std::make_shared<RunRecord>(makeRunRecord(slow, slowJob, "run at 10:00:00")));
    panel.addRun(std::make_shared<RunRecord>(makeRunRecord(fast, fastJob, "run at 10:05:00")));
    QTableWidget* inputs = panel.inputsTable();
    ASSERT_EQ(inputs->columnCount(), 2);
    ASSERT_EQ(inputs->rowCount(), 3); // dropper EA, train speed, verdict
    EXPECT_EQ(inputs->verticalHeaderItem(0)->text(), QStringLiteral("dropper EA [N]"));
    EXPECT_EQ(inputs->item(0, 0)->text(), QStringLiteral("200000"));
    EXPECT_EQ(inputs->item(0, 1)->text(), QStringLiteral("10000"));
    EXPECT_EQ(inputs->verticalHeaderItem(1)->text(), QStringLiteral("train speed [km/h]"));
    EXPECT_NEAR(inputs->item(1, 0)->text().toDouble(), 144.0, 1e-6);
    EXPECT_NEAR(inputs->item(1, 1)->text().toDouble(), 252.0, 1e-6);
    EXPECT_TRUE(inputs->verticalHeaderItem(2)->text().startsWith(QStringLiteral("verdict")));
    // 144 and 252 km/h: the bundled ranges have no case for them, and say so
    EXPECT_EQ(inputs->item(2, 0)->text(), QStringLiteral("not assessed: no case for 144 km/h"));
    // the runs are named by their model and what changed, not by the time they ran
    EXPECT_EQ(panel.runName(0), QStringLiteral("1. readability test · dropper EA 200000 N (+1 more)"));
    EXPECT_EQ(panel.runName(1), QStringLiteral("2. readability test · dropper EA 10000 N (+1 more)"));
    // the envelope in mm, as the uplift at supports
    EXPECT_TRUE(panel.chart(ComparePanel::Envelope)->chart()->axes(Qt::Vertical).front()->titleText().contains(
        QStringLiteral("[mm]")));
}

TEST(Readability, ModelDifferencesOfTwoRunsOfTheSameModelAreNone) {
    const Model model = twoPantographModel();
    const RunList runs{std::make_shared<RunRecord>(makeRunRecord(model, *twoPantographRun().result, "a")),
                       std::make_shared<RunRecord>(makeRunRecord(model, *twoPantographRun().result, "b"))};
    EXPECT_TRUE(runDifferences(runs).empty());
    const QStringList names = runNames(runs, runDifferences(runs));
    EXPECT_EQ(names, (QStringList{QStringLiteral("1. readability test"), QStringLiteral("2. readability test")}));
}

TEST(LayoutResults, TabsFitA1280PixelWindow) {
    MainWindow window;
    window.resize(1280, 720);
    window.show();
    ASSERT_TRUE(waitFor([&] { return window.isVisible(); }, 2000));
    window.document()->reset(twoPantographRun().model, QString());
    window.document()->setResults(twoPantographRun().result);
    ASSERT_TRUE(window.showTab(QStringLiteral("results")));
    QCoreApplication::processEvents();
    ResultsPanel* results = window.results();
    std::vector<QTabWidget*> tabs{results->tabs()};
    for (int g = 0; g < ResultsPanel::GroupCount; ++g) {
        tabs.push_back(results->groupTabs(static_cast<ResultsPanel::Group>(g)));
    }
    for (QTabWidget* t : tabs) {
        results->tabs()->setCurrentWidget(t == results->tabs() ? results->tabs()->currentWidget() : t);
        QCoreApplication::processEvents();
        EXPECT_LE(t->tabBar()->sizeHint().width(), results->width())
            << t->objectName().toStdString() << ": " << t->tabBar()->sizeHint().width() << " px of tabs in "
            << results->width() << " px";
    }
}

TEST(Readability, DropperEditorCountsSpansFromOne) {
    Model model = catenary::test::simpleCatenary(4, 50.0);
    model.sections[0].droppers[0].spans = {0, 2};
    ModelDocument document;
    document.reset(model, QString());
    EditorPanel editor(&document);
    editor.showItem(ItemRef{ItemRef::Dropper, 0, 0});
    auto* spans = editor.findChild<QPlainTextEdit*>(QStringLiteral("dropper.spans"));
    ASSERT_NE(spans, nullptr);
    EXPECT_EQ(spans->toPlainText(), QStringLiteral("1, 3"));
    // typed spans 2 and 4 are stored as the file's indices 1 and 3
    spans->setFocus();
    spans->setPlainText(QStringLiteral("2, 4"));
    QFocusEvent out(QEvent::FocusOut);
    QCoreApplication::sendEvent(spans, &out);
    EXPECT_TRUE(waitFor([&] { return document.model().sections[0].droppers[0].spans == std::vector<int>{1, 3}; }, 2000));
    // the positions show every value
    auto* positions = editor.findChild<QPlainTextEdit*>(QStringLiteral("dropper.positions"));
    ASSERT_NE(positions, nullptr);
    EXPECT_EQ(positions->toPlainText(), QStringLiteral("5, 12.5, 20, 25, 30, 37.5, 45"));
}

TEST(Readability, BothBundledMonteCarloStudiesLoadAndPlot) {
    ModelDocument document;
    document.reset(loadModel(std::filesystem::path(CATENARY_SOURCE_DIR) / "tests" / "sweep" / "tiny-model.json"),
                   QString());
    StudyPanel panel(&document);
    panel.resize(1280, 700);
    // three keys, all numbers of the open model: the study runs on it
    ASSERT_TRUE(panel.loadStudyFile(samplePath("studies/monte-carlo-250.json"))) << panel.lastError().toStdString();
    EXPECT_TRUE(panel.lastError().isEmpty());
    EXPECT_EQ(panel.keyCount(), 3);
    EXPECT_FALSE(panel.usesStudyModel());
    panel.setRandom(2, 1); // two of its eight samples: the test checks the page, not the statistics
    panel.setThreads(2);
    bool done = false;
    QObject::connect(&panel, &StudyPanel::finished, &panel, [&](bool) { done = true; });
    ASSERT_TRUE(panel.run()) << panel.lastError().toStdString();
    ASSERT_TRUE(waitFor([&] { return done; }, 120000));
    ASSERT_EQ(panel.results().size(), 2u);
    EXPECT_EQ(panel.table()->rowCount(), 2);
    EXPECT_GT(panel.chart()->pointCount(), 0) << "the histogram of Fm";
    // the chart against the second key, the contact-wire tension, one point per case
    panel.setPlotKey(1);
    EXPECT_TRUE(panel.chart()->chart()->axes(Qt::Horizontal).front()->titleText().contains(QStringLiteral("tension")));
    EXPECT_EQ(panel.chart()->pointCount(), 2);
    // the tension shown to 0.1 N, not 20479.7107
    const QString tension = panel.table()->item(0, 2)->text();
    EXPECT_EQ(tension.section(QLatin1Char('.'), 1).size(), 1) << tension.toStdString();

    // the seed of the geometry deviations: the open model has none, the study's own model does
    ASSERT_TRUE(panel.loadStudyFile(samplePath("studies/en50318-2002-300-deviations-64.json")))
        << panel.lastError().toStdString();
    EXPECT_TRUE(panel.usesStudyModel());
    EXPECT_EQ(panel.keyCount(), 1);
    panel.setRandom(2, 2026);
    done = false;
    ASSERT_TRUE(panel.run()) << panel.lastError().toStdString();
    ASSERT_TRUE(waitFor([&] { return done; }, 300000));
    ASSERT_EQ(panel.results().size(), 2u);
    EXPECT_TRUE(panel.results()[0].ok && panel.results()[1].ok);
    EXPECT_GT(panel.chart()->pointCount(), 0);
    EXPECT_EQ(panel.table()->item(0, 1)->text().contains(QLatin1Char('.')), false) << "a seed has no decimals";
}
