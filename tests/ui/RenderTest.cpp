// Tests that render OpenGL: the 3D view and the command line's --screenshot (run under xvfb-run).
#include "LineView3D.h"
#include "MainWindow.h"
#include "ModelDocument.h"
#include "UiTestSupport.h"
#include "ViewPanel.h"

#include "fem/Mesh.h"
#include "io/ModelIO.h"
#include "run/Job.h"

#include <QLineF>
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

TEST(View3DTest, PantographMovesWithTheFrames) {
    MainWindow window;
    window.setInteractive(false);
    catenary::Model model = catenary::loadModel(samplePath("en50318-2002-250.json").toStdString());
    model.dynamics.duration = 0.6;
    model.dynamics.timeStep = 1e-3;
    model.discretization.maxElementLength = 0.5;
    model.analysis.from.reset();
    model.analysis.to.reset();
    window.document()->reset(model, QString());
    window.resize(1200, 800);
    window.show();
    bool finished = false;
    QObject::connect(&window, &MainWindow::runFinished, [&](bool) { finished = true; });
    ASSERT_TRUE(window.startRun(true));
    ASSERT_TRUE(waitFor([&] { return finished; }, 60000));
    LineView3D* view = window.viewPanel()->view();
    ASSERT_GT(view->frameCount(), 5);
    ASSERT_EQ(view->pantographCount(), 1);
    double x0 = 0.0, z0 = 0.0, x1 = 0.0, z1 = 0.0;
    view->setFrame(0);
    ASSERT_TRUE(view->pantographHead(0, x0, z0));
    view->setFrame(view->frameCount() - 1);
    ASSERT_TRUE(view->pantographHead(0, x1, z1));
    // 250 km/h for about 0.6 s
    EXPECT_NEAR(x1 - x0, 250.0 / 3.6 * view->frameTime(view->frameCount() - 1), 1.0);
    EXPECT_GT(z0, 4.0);
    EXPECT_LT(z0, 7.0);
    window.viewPanel()->setFollowLeadingPantograph(true);
    EXPECT_TRUE(view->followsLeadingPantograph());
    settle(200);
    const QImage image = view->renderImage();
    EXPECT_GT(distinctColours(image), 40);
    // red pixels of the collector strip are in the picture
    int red = 0;
    const QImage rgb = image.convertToFormat(QImage::Format_RGB32);
    for (int y = 0; y < rgb.height(); ++y) {
        for (int x = 0; x < rgb.width(); ++x) {
            const QRgb p = rgb.pixel(x, y);
            red += (qRed(p) > 120 && qGreen(p) < 60 && qBlue(p) < 60) ? 1 : 0;
        }
    }
    EXPECT_GT(red, 50);
    image.save(QStringLiteral("view3d-pantograph-test.png"));
}

namespace {

// The static position of the first wire of `role` at x (linear between its nodes).
bool wirePointAt(const catenary::JobResult& result, catenary::WireRole role, double x, Eigen::Vector3d& point) {
    const catenary::Mesh& mesh = result.mesh;
    for (int w = 0; w < static_cast<int>(mesh.wires.size()); ++w) {
        int segment = 0;
        double weight = 0.0;
        if (mesh.wires[w].role == role && mesh.locate(w, x, segment, weight)) {
            const std::vector<int>& nodes = mesh.wires[w].nodes;
            point = (1.0 - weight) * result.statics.positions[nodes[segment]] +
                    weight * result.statics.positions[nodes[segment + 1]];
            return true;
        }
    }
    return false;
}

} // namespace

TEST(View3DTest, DefaultCameraFramesThePantographWithTheWiresApart) {
    MainWindow window;
    window.setInteractive(false);
    catenary::Model model = catenary::loadModel(samplePath("en50318-2002-250.json").toStdString());
    model.dynamics.duration = 0.6;
    model.dynamics.timeStep = 1e-3;
    model.discretization.maxElementLength = 0.5;
    model.analysis.from.reset();
    model.analysis.to.reset();
    window.document()->reset(model, QString());
    window.resize(1280, 720);
    window.show();
    window.centralTabs()->setCurrentWidget(window.viewPanel());
    bool finished = false;
    QObject::connect(&window, &MainWindow::runFinished, [&](bool) { finished = true; });
    ASSERT_TRUE(window.startRun(true));
    ASSERT_TRUE(waitFor([&] { return finished; }, 60000));
    LineView3D* view = window.viewPanel()->view();
    EXPECT_TRUE(view->followsLeadingPantograph()); // the default with a train
    window.viewPanel()->setFrame(view->frameCount() - 1);
    settle(200);
    double x = 0.0, z = 0.0;
    ASSERT_TRUE(view->pantographHead(0, x, z));
    const QSize size = view->pixelSize();
    const QPointF head = view->projectToPixel(x, 0.0, z);
    EXPECT_GT(head.x(), 0.1 * size.width());
    EXPECT_LT(head.x(), 0.9 * size.width());
    EXPECT_GT(head.y(), 0.0);
    EXPECT_LT(head.y(), size.height());
    // messenger and contact wire well apart on the picture at the pantograph
    const auto result = window.document()->results();
    ASSERT_TRUE(result);
    Eigen::Vector3d messenger, contact;
    ASSERT_TRUE(wirePointAt(*result, catenary::WireRole::Messenger, x, messenger));
    ASSERT_TRUE(wirePointAt(*result, catenary::WireRole::Contact, x, contact));
    const QPointF m = view->projectToPixel(messenger.x(), messenger.y(), messenger.z());
    const QPointF c = view->projectToPixel(contact.x(), contact.y(), contact.z());
    const double apart = QLineF(m, c).length();
    EXPECT_GT(apart, 20.0);
    // the whole line is there too, then Reset view comes back
    view->showWholeLine();
    settle(100);
    EXPECT_LT(QLineF(view->projectToPixel(messenger.x(), messenger.y(), messenger.z()),
                     view->projectToPixel(contact.x(), contact.y(), contact.z()))
                  .length(),
              apart);
    view->resetView();
    settle(100);
    EXPECT_NEAR(view->projectToPixel(x, 0.0, z).x(), head.x(), 5.0);
    // an export of another aspect is fitted again: the pantograph (red strip and name) in it
    const QImage tall = view->renderFrame(view->frameCount() - 1, QSize(360, 640));
    ASSERT_FALSE(tall.isNull());
    int red = 0;
    for (int py = 0; py < tall.height(); ++py) {
        for (int px = 0; px < tall.width(); ++px) {
            const QRgb p = tall.pixel(px, py);
            red += (qRed(p) > 120 && qGreen(p) < 60 && qBlue(p) < 60) ? 1 : 0;
        }
    }
    EXPECT_GT(red, 30);
    tall.save(QStringLiteral("view3d-export-test.png"));
    EXPECT_NEAR(view->projectToPixel(x, 0.0, z).x(), head.x(), 5.0); // the view's camera is back
}
