// Tests that render OpenGL: the 3D view and the command line's --screenshot (run under xvfb-run).
#include "LineView3D.h"
#include "MainWindow.h"
#include "ModelDocument.h"
#include "UiTestSupport.h"
#include "ViewPanel.h"

#include <QProcess>
#include <QTabWidget>
#include <QTemporaryDir>

#include <gtest/gtest.h>

using namespace catenary::ui;
using namespace catenary::ui::test;

TEST(View3DTest, RendersTheLine) {
    MainWindow window;
    window.setInteractive(false);
    ASSERT_TRUE(window.openFile(samplePath("simple-catenary.json")));
    window.resize(1200, 800);
    window.show();
    window.centralTabs()->setCurrentWidget(window.viewPanel());
    settle(300);
    LineView3D* view = window.viewPanel()->view();
    ASSERT_TRUE(view->hasScene());
    const QImage image = view->renderImage();
    ASSERT_FALSE(image.isNull());
    EXPECT_GT(image.width(), 100);
    // the gradient background alone has a few dozen colours; the line adds many more
    const int colours = distinctColours(image);
    EXPECT_GT(colours, 40);
    // dark pixels of the wires must be there (the background is light)
    int dark = 0;
    const QImage rgb = image.convertToFormat(QImage::Format_RGB32);
    for (int y = 0; y < rgb.height(); ++y) {
        for (int x = 0; x < rgb.width(); ++x) {
            dark += qGray(rgb.pixel(x, y)) < 110 ? 1 : 0;
        }
    }
    EXPECT_GT(dark, 200);
    image.save(QStringLiteral("view3d-test.png"));
}

TEST(View3DTest, AnimatesDynamicFrames) {
    MainWindow window;
    window.setInteractive(false);
    ASSERT_TRUE(window.openFile(samplePath("simple-catenary.json")));
    window.document()->edit(QStringLiteral("short"), [](catenary::Model& m) { m.dynamics.duration = 0.3;
        m.snapshots.times.clear();
    });
    window.show();
    bool finished = false;
    QObject::connect(&window, &MainWindow::runFinished, [&](bool) { finished = true; });
    ASSERT_TRUE(window.startRun(true));
    ASSERT_TRUE(waitFor([&] { return finished; }, 60000));
    LineView3D* view = window.viewPanel()->view();
    ASSERT_GT(view->frameCount(), 5);
    view->setFrame(view->frameCount() - 1);
    settle(100);
    const QImage last = view->renderImage();
    EXPECT_GT(distinctColours(last), 40);
    window.viewPanel()->play(true);
    EXPECT_TRUE(window.viewPanel()->isPlaying());
    window.viewPanel()->play(false);
}

TEST(CommandLineTest, ScreenshotWritesNonBlankPng) {
    QTemporaryDir dir;
    const QString png = dir.filePath(QStringLiteral("shot.png"));
    QProcess process;
    process.setProcessChannelMode(QProcess::ForwardedErrorChannel);
    process.start(QStringLiteral(CATENARY_STUDIO_PATH),
                  {samplePath("simple-catenary.json"), QStringLiteral("--run"), QStringLiteral("--screenshot"), png});
    ASSERT_TRUE(process.waitForFinished(60000));
    EXPECT_EQ(process.exitCode(), 0);
    const QImage image(png);
    ASSERT_FALSE(image.isNull());
    EXPECT_GT(image.width(), 400);
    EXPECT_GT(distinctColours(image), 100);
}
