// Warnings in the desktop application: the model's while editing and the run's after it, in the
// problems list (the same core functions as the command line), in the editor and in the report.
#include "MainWindow.h"
#include "ModelDocument.h"
#include "ReportWriter.h"
#include "UiTestSupport.h"

#include <QListWidget>
#include <QTextDocument>
#include <QUndoStack>
#include <gtest/gtest.h>

using namespace catenary;
using namespace catenary::ui;
using namespace catenary::ui::test;

namespace {

QStringList listTexts(const MainWindow& window) {
    QStringList texts;
    const auto* list = window.findChild<QListWidget*>(QStringLiteral("problemList"));
    if (list) {
        for (int i = 0; i < list->count(); ++i) {
            texts << list->item(i)->text();
        }
    }
    return texts;
}

int countStarting(const QStringList& texts, const QString& start) {
    int n = 0;
    for (const QString& t : texts) {
        n += t.startsWith(start) ? 1 : 0;
    }
    return n;
}

} // namespace

TEST(WarningsUiTest, TooHighSpeedShowsInProblemsListBeforeAndAfterTheRun) {
    MainWindow window;
    window.setInteractive(false);
    bool finished = false, succeeded = false;
    QObject::connect(&window, &MainWindow::runFinished, [&](bool ok) {
        finished = true;
        succeeded = ok;
    });
    ASSERT_TRUE(window.openFile(samplePath("en50318-2002-250.json")));
    EXPECT_EQ(listTexts(window), QStringList{QStringLiteral("No problems: the model can be saved and run.")});

    ModelDocument* document = window.document();
    document->edit(QStringLiteral("faster"), [](Model& m) {
        m.train.speed = 320.0 / 3.6; // 73 % of the contact wire's 438 km/h
        m.dynamics.duration = 0.4;
        m.analysis.from.reset();
        m.analysis.to.reset();
    });
    const QString speed =
        QStringLiteral("warning: /train/speed_km_h: the train speed 320 km/h is 73 % of the wave "
                       "speed sqrt(T/m) = 438 km/h of wire CW");
    QStringList texts = listTexts(window);
    EXPECT_TRUE(document->isValid()); // a warning does not stop saving or running
    EXPECT_EQ(texts.front(), QStringLiteral("No problems: the model can be saved and run, but:"));
    EXPECT_EQ(countStarting(texts, speed), 1) << texts.join('\n').toStdString();

    ASSERT_TRUE(window.startRun(true));
    ASSERT_TRUE(waitFor([&] { return finished; }, 120000));
    ASSERT_TRUE(succeeded);
    const auto results = document->results();
    ASSERT_NE(results, nullptr);
    ASSERT_FALSE(results->warnings.empty());
    EXPECT_EQ(results->warnings.front().key, "/train/speed_km_h");
    texts = listTexts(window);
    EXPECT_EQ(countStarting(texts, speed), 1) << texts.join('\n').toStdString();
    EXPECT_EQ(countStarting(texts, QStringLiteral("warning: ")), static_cast<int>(results->warnings.size()));

    // The report lists the same warnings.
    QTextDocument report;
    buildReportDocument(report, document->model(), *results, ReportOptions{});
    const QString plain = report.toPlainText();
    EXPECT_TRUE(plain.contains(QStringLiteral("Warnings"))) << plain.left(400).toStdString();
    EXPECT_TRUE(plain.contains(QStringLiteral("/train/speed_km_h"))) << plain.left(400).toStdString();
    EXPECT_TRUE(plain.contains(QStringLiteral("is 73 % of the wave speed"))) << plain.left(400).toStdString();

    // Back to 250 km/h (undo): the warning goes with the results.
    document->undoStack()->undo();
    EXPECT_EQ(listTexts(window), QStringList{QStringLiteral("No problems: the model can be saved and run.")});
}

TEST(WarningsUiTest, TrainOffTheLineIsAProblem) {
    MainWindow window;
    window.setInteractive(false);
    ASSERT_TRUE(window.openFile(samplePath("en50318-2002-250.json")));
    window.document()->edit(QStringLiteral("away"), [](Model& m) { m.train.start = -5000.0; });
    ASSERT_FALSE(window.document()->isValid());
    EXPECT_EQ(window.document()->problems().front().path, QStringLiteral("/train/start_m"));
    EXPECT_FALSE(window.startRun(true));
}
