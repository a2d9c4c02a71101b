// The work estimate next to the Run actions: follows every change of the model, turns red when
// the run would exceed the memory limit, and the run is then refused with the key named.
#include "MainWindow.h"
#include "ModelDocument.h"
#include "RunController.h"
#include "UiTestSupport.h"
#include "WorkEstimateLabel.h"

#include "model/Model.h"

#include <gtest/gtest.h>

#include <QToolBar>

#include <memory>

using namespace catenary;
using namespace catenary::ui;
using namespace catenary::ui::test;

TEST(WorkEstimateLabelTest, FollowsTheModelAndWarnsBeyondTheLimit) {
    MainWindow window;
    window.setInteractive(false);
    ASSERT_TRUE(window.openFile(samplePath("simple-catenary.json")));
    WorkEstimateLabel* label = window.workEstimate();
    ASSERT_NE(label, nullptr);
    // in the main toolbar, beside Run
    auto* toolbar = window.findChild<QToolBar*>(QStringLiteral("mainToolbar"));
    ASSERT_NE(toolbar, nullptr);
    EXPECT_EQ(label->parentWidget(), toolbar);

    const QString first = label->text();
    EXPECT_TRUE(first.startsWith(QStringLiteral("Estimate: "))) << first.toStdString();
    EXPECT_TRUE(first.contains(QStringLiteral(" DOFs, "))) << first.toStdString();
    EXPECT_TRUE(first.contains(QStringLiteral(" steps, about "))) << first.toStdString();
    EXPECT_FALSE(label->exceedsLimit());
    EXPECT_TRUE(label->toolTip().contains(QStringLiteral("/discretization/max_element_length_m")));

    ModelDocument* document = window.document();
    document->edit(QStringLiteral("finer"), [](Model& m) { m.discretization.maxElementLength /= 4.0; });
    EXPECT_NE(label->text(), first);

    // 5e7 probe samples: about 5 GB, above the limit of one run
    document->edit(QStringLiteral("huge output"), [](Model& m) {
        m.dynamics.courant.reset();
        m.dynamics.timeStep = 1e-6;
        m.dynamics.outputRate = 1e6;
        m.dynamics.duration = 50.0;
        m.dynamics.frameRate = 0.0;
        m.snapshots.times.clear();
    });
    ASSERT_TRUE(document->problems().isEmpty()) << document->problems().front().message.toStdString();
    EXPECT_TRUE(label->exceedsLimit());
    EXPECT_TRUE(label->text().endsWith(QStringLiteral("(above the limit)"))) << label->text().toStdString();
    EXPECT_TRUE(label->toolTip().startsWith(QStringLiteral("/dynamics/output_rate_Hz: the job would need about ")))
        << label->toolTip().toStdString();

    // the run is refused by the same check, with the key named
    QString reported;
    QObject::connect(&window, &MainWindow::errorReported, [&](const QString& m) { reported = m; });
    bool finished = false;
    QObject::connect(&window, &MainWindow::runFinished, [&](bool) { finished = true; });
    ASSERT_TRUE(window.startRun(true));
    ASSERT_TRUE(waitFor([&] { return finished; }, 10000));
    EXPECT_TRUE(reported.contains(QStringLiteral("/dynamics/output_rate_Hz"))) << reported.toStdString();
    EXPECT_EQ(document->results(), nullptr);

    // an invalid model gets no estimate
    document->edit(QStringLiteral("bad"), [](Model& m) { m.sections[0].wires[0].tension = -1.0; });
    EXPECT_EQ(label->text(), QStringLiteral("Estimate: fix the problems first"));
    EXPECT_FALSE(label->exceedsLimit());
}
