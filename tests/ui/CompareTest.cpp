// Reopening results folders and comparing runs: the Compare tab shows one contact-force series
// per run with the runs named in the legend, the statistics with a column per run and the
// differences to the first, the uplift of each run; a results folder opens its model and run; the
// previous run of the document is compared in one click; the command line --compare switch.
#include "../TestModels.h"

#include "ChartView.h"
#include "ComparePanel.h"
#include "MainWindow.h"
#include "ModelDocument.h"
#include "ResultsPanel.h"
#include "UiTestSupport.h"

#include "io/ModelIO.h"
#include "run/Job.h"

#include <QDir>
#include <QFileInfo>
#include <QImage>
#include <QLineSeries>
#include <QProcess>
#include <QTableWidget>
#include <QTemporaryDir>

#include <gtest/gtest.h>

using namespace catenary;
using namespace catenary::ui;
using namespace catenary::ui::test;

namespace {

Model shortTrainModel(double speedMs) {
    Model model = catenary::test::simpleCatenary(4, 50.0);
    model.name = "compare test";
    model.dynamics.plane = Plane::Vertical;
    model.dynamics.duration = 2.0;
    catenary::test::addTrain(model, catenary::test::twoMassPantograph(120.0), speedMs, 20.0);
    return model;
}

// Two runs at different speeds written as result folders "slow" and "fast", once per process.
struct TwoFolders {
    QTemporaryDir dir;
    QString slow, fast;
    JobResult slowJob, fastJob;
};

const TwoFolders& twoFolders() {
    static TwoFolders* f = [] {
        auto* t = new TwoFolders;
        t->slow = t->dir.filePath(QStringLiteral("slow"));
        t->fast = t->dir.filePath(QStringLiteral("fast"));
        const Model slow = shortTrainModel(40.0), fast = shortTrainModel(70.0);
        t->slowJob = runJob(slow, true);
        t->fastJob = runJob(fast, true);
        writeResults(slow, t->slowJob, t->slow.toStdString());
        writeResults(fast, t->fastJob, t->fast.toStdString());
        return t;
    }();
    return *f;
}

QStringList lineSeriesNames(ChartView* chart) {
    QStringList names;
    for (QAbstractSeries* s : chart->chart()->series()) {
        // the data, not the marks of the line (supports, droppers)
        if (qobject_cast<QLineSeries*>(s) && s->type() == QAbstractSeries::SeriesTypeLine &&
            !s->property("overlay").toBool()) {
            names << s->name();
        }
    }
    return names;
}

} // namespace

TEST(Compare, TwoResultFoldersGiveASeriesAndAColumnPerRunAndTheDifferences) {
    const TwoFolders& f = twoFolders();
    ComparePanel panel;
    panel.resize(1200, 700);
    ASSERT_TRUE(panel.addFolder(f.slow));
    ASSERT_TRUE(panel.addFolder(f.fast));
    ASSERT_EQ(panel.runCount(), 2);
    EXPECT_EQ(panel.run(0).name, "compare test (slow)");
    // each run named by its folder and the input that changed
    const QString slowName = QStringLiteral("1. slow · train speed 144 km/h");
    const QString fastName = QStringLiteral("2. fast · train speed 252 km/h");
    EXPECT_EQ(panel.runName(0), slowName);
    EXPECT_EQ(panel.runName(1), fastName);

    const QStringList force = lineSeriesNames(panel.chart(ComparePanel::ContactForce));
    EXPECT_TRUE(force.contains(slowName)) << force.join(QLatin1Char('|')).toStdString();
    EXPECT_TRUE(force.contains(fastName));
    EXPECT_EQ(force.count(slowName) + force.count(fastName), 2);
    EXPECT_GT(panel.chart(ComparePanel::ContactForce)->pointCount(), 200);

    QTableWidget* table = panel.table();
    ASSERT_EQ(table->columnCount(), 4); // run 1, run 2, difference, difference in %
    EXPECT_TRUE(table->horizontalHeaderItem(0)->text().contains(slowName));
    EXPECT_TRUE(table->horizontalHeaderItem(1)->text().contains(fastName));
    ASSERT_GT(table->rowCount(), 7);
    EXPECT_TRUE(table->verticalHeaderItem(0)->text().startsWith(QStringLiteral("P1 Fm")));
    const double m1 = f.slowJob.contact->pantographs[0].statistics.mean;
    const double m2 = f.fastJob.contact->pantographs[0].statistics.mean;
    EXPECT_NEAR(table->item(0, 0)->text().toDouble(), m1, 0.051);
    EXPECT_NEAR(table->item(0, 1)->text().toDouble(), m2, 0.051);
    EXPECT_NEAR(table->item(0, 2)->text().toDouble(), m2 - m1, 0.11);
    EXPECT_NEAR(table->item(0, 3)->text().toDouble(), 100.0 * (m2 - m1) / m1, 0.11);
    const double s1 = f.slowJob.contact->pantographs[0].statistics.std;
    const double s2 = f.fastJob.contact->pantographs[0].statistics.std;
    EXPECT_NEAR(table->item(1, 2)->text().toDouble(), s2 - s1, 0.11);

    const QStringList uplift = lineSeriesNames(panel.chart(ComparePanel::Uplift));
    EXPECT_TRUE(uplift.contains(slowName) && uplift.contains(fastName)) << uplift.join(QLatin1Char('|')).toStdString();
    const QStringList envelope = lineSeriesNames(panel.chart(ComparePanel::Envelope));
    EXPECT_TRUE(envelope.contains(slowName + QStringLiteral(" max")) && envelope.contains(fastName + QStringLiteral(" min")))
        << envelope.join(QLatin1Char('|')).toStdString();
    EXPECT_FALSE(panel.chart(ComparePanel::Envelope)->note().contains(QStringLiteral("no envelope in this result")));

    // a third run adds a series and three columns; removing the first makes the next the reference
    ASSERT_TRUE(panel.addFolder(f.slow));
    EXPECT_EQ(table->columnCount(), 7);
    EXPECT_EQ(lineSeriesNames(panel.chart(ComparePanel::ContactForce)).size(), 3);
    panel.removeRun(0);
    EXPECT_EQ(table->columnCount(), 4);
    EXPECT_EQ(table->horizontalHeaderItem(0)->text(), QStringLiteral("1. fast · train speed 252 km/h"));
    EXPECT_NEAR(table->item(0, 2)->text().toDouble(), m1 - m2, 0.11);
}

TEST(Compare, AFolderThatIsNotResultsIsRefusedNamingTheMissingFile) {
    QTemporaryDir empty;
    ComparePanel panel;
    QString error;
    EXPECT_FALSE(panel.addFolder(empty.path(), &error));
    EXPECT_TRUE(error.contains(QStringLiteral("has no summary.json"))) << error.toStdString();
    EXPECT_EQ(panel.runCount(), 0);
}

TEST(Compare, OpeningAResultsFolderRestoresItsModelAndShowsItsRunThenComparesTheNextRunInOneClick) {
    const TwoFolders& f = twoFolders();
    MainWindow window;
    window.setInteractive(false);
    ASSERT_TRUE(window.openFile(f.slow)); // a folder: the results and their model
    EXPECT_EQ(window.document()->canonicalText(), serializeModel(shortTrainModel(40.0)));
    EXPECT_TRUE(window.document()->filePath().isEmpty()); // Save asks where: the folder is left alone
    EXPECT_EQ(window.centralTabs()->currentWidget(), window.results()); // the run as it was shown
    ASSERT_EQ(window.comparePanel()->runCount(), 1);
    EXPECT_FALSE(window.hasPreviousRun());

    bool finished = false, succeeded = false;
    QObject::connect(&window, &MainWindow::runFinished, [&](bool ok) {
        finished = true;
        succeeded = ok;
    });
    window.document()->edit(QStringLiteral("speed"), [](Model& m) { m.train.speed = 70.0; });
    ASSERT_TRUE(window.startRun(true));
    ASSERT_TRUE(waitFor([&] { return finished; }, 60000) && succeeded);
    ASSERT_TRUE(window.hasPreviousRun()); // the folder opened is the previous run
    ASSERT_TRUE(window.compareWithPreviousRun());
    ComparePanel* panel = window.comparePanel();
    ASSERT_EQ(panel->runCount(), 2);
    EXPECT_EQ(panel->run(0).name, "compare test (slow)");
    EXPECT_EQ(panel->table()->columnCount(), 4);
    const double fastMean = f.fastJob.contact->pantographs[0].statistics.mean;
    EXPECT_NEAR(panel->table()->item(0, 1)->text().toDouble(), fastMean, 0.051); // the same model, run again

    EXPECT_FALSE(window.openFile(QDir::tempPath() + QStringLiteral("/catenary-no-such-results")));
    EXPECT_EQ(panel->runCount(), 2); // a failed open leaves the comparison
}

TEST(CommandLineCompare, ResultsFolderWithCompareSwitchWritesTheScreenshotAndBadFolderExits2) {
    const TwoFolders& f = twoFolders();
    QTemporaryDir out;
    const QString png = out.filePath(QStringLiteral("compare.png"));
    QProcess process;
    process.start(QStringLiteral(CATENARY_STUDIO_PATH),
                  {f.slow, QStringLiteral("--compare"), f.fast, QStringLiteral("--tab"), QStringLiteral("compare"),
                   QStringLiteral("--size"), QStringLiteral("1280x720"), QStringLiteral("--screenshot"), png});
    ASSERT_TRUE(process.waitForFinished(60000));
    EXPECT_EQ(process.exitCode(), 0) << process.readAllStandardError().toStdString();
    const QImage image(png);
    ASSERT_FALSE(image.isNull());
    EXPECT_EQ(image.size(), QSize(1280, 720));
    EXPECT_GT(distinctColours(image), 20);

    QTemporaryDir empty;
    process.start(QStringLiteral(CATENARY_STUDIO_PATH),
                  {f.slow, QStringLiteral("--compare"), empty.path(), QStringLiteral("--screenshot"), png});
    ASSERT_TRUE(process.waitForFinished(60000));
    EXPECT_EQ(process.exitCode(), 2);
    const QString errors = QString::fromUtf8(process.readAllStandardError()).trimmed();
    EXPECT_EQ(errors.count(QStringLiteral("catenary-studio:")), 1) << errors.toStdString(); // one line
    EXPECT_TRUE(errors.contains(QStringLiteral("has no summary.json"))) << errors.toStdString();
}
