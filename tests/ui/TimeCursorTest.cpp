// One time for the 3D view, the elevation view and the contact-force chart (ui/TimeCursor):
// moving the slider moves the others, clicking the chart or the elevation moves the slider.
// Shows the main window with the 3D view: runs under xvfb (suite name View3D*).
#include "ChartView.h"
#include "ElevationView.h"
#include "LineView3D.h"
#include "MainWindow.h"
#include "ModelDocument.h"
#include "PantographTrack.h"
#include "ResultsPanel.h"
#include "UiTestSupport.h"
#include "ViewPanel.h"

#include "io/ModelIO.h"
#include "run/Job.h"

#include <QMouseEvent>
#include <QSlider>

#include <gtest/gtest.h>

using namespace catenary::ui;
using namespace catenary::ui::test;

namespace {

void click(QWidget* widget, const QPointF& at) {
    QMouseEvent press(QEvent::MouseButtonPress, at, widget->mapToGlobal(at), Qt::LeftButton, Qt::LeftButton,
                      Qt::NoModifier);
    QCoreApplication::sendEvent(widget, &press);
    QMouseEvent release(QEvent::MouseButtonRelease, at, widget->mapToGlobal(at), Qt::LeftButton, Qt::NoButton,
                        Qt::NoModifier);
    QCoreApplication::sendEvent(widget, &release);
}

} // namespace

TEST(View3DTimeCursor, OneSliderDrivesTheViewsAndTheContactChartCursor) {
    MainWindow window;
    window.setInteractive(false);
    catenary::Model model = catenary::loadModel(samplePath("en50318-2002-250.json").toStdString());
    model.dynamics.duration = 1.2;
    model.dynamics.timeStep = 1e-3;
    model.discretization.maxElementLength = 0.5;
    model.analysis.from.reset();
    model.analysis.to.reset();
    window.document()->reset(model, QString());
    window.resize(1280, 720);
    window.show();
    bool finished = false;
    QObject::connect(&window, &MainWindow::runFinished, [&](bool) { finished = true; });
    ASSERT_TRUE(window.startRun(true));
    ASSERT_TRUE(waitFor([&] { return finished; }, 90000));
    ViewPanel* panel = window.viewPanel();
    ElevationView* elevation = panel->elevation();
    ChartView* contact = window.results()->chart(ResultsPanel::ContactForce);
    const catenary::DynamicResult& d = *window.document()->results()->dynamics;
    ASSERT_GT(elevation->frameCount(), 10);
    ASSERT_EQ(elevation->frameCount(), panel->view()->frameCount());
    // the same default exaggeration in both views
    EXPECT_EQ(panel->view()->exaggeration(), elevation->exaggeration());

    // slider -> 3D view, elevation view, chart cursor at the leading pantograph
    const int k = elevation->frameCount() / 2;
    panel->timeSlider()->setValue(k);
    EXPECT_EQ(panel->view()->frame(), k);
    EXPECT_EQ(elevation->frame(), k);
    ASSERT_TRUE(contact->cursorX().has_value());
    const double xk = pantographAt(d, leadingPantograph(d), elevation->frameTime(k)).x;
    EXPECT_NEAR(*contact->cursorX(), xk, 1e-9);
    double headX = 0.0, headZ = 0.0;
    ASSERT_TRUE(elevation->pantographHead(0, k, headX, headZ));
    EXPECT_NEAR(headX, xk, 1e-9);

    // chart click -> slider (the frame where the leading pantograph is at the clicked x)
    const int j = elevation->frameCount() / 4;
    const double xj = pantographAt(d, leadingPantograph(d), elevation->frameTime(j)).x;
    Q_EMIT contact->clicked(xj);
    EXPECT_EQ(panel->timeSlider()->value(), j);
    EXPECT_EQ(elevation->frame(), j);
    EXPECT_NEAR(*contact->cursorX(), xj, 1e-9);

    // a click on the elevation view -> slider
    settle(100);
    const int m = 3 * elevation->frameCount() / 4;
    const double xm = pantographAt(d, leadingPantograph(d), elevation->frameTime(m)).x;
    click(elevation, elevation->toPixel(xm, elevation->drawnZ(0, m), elevation->size()));
    EXPECT_EQ(panel->timeSlider()->value(), m);
    EXPECT_EQ(panel->view()->frame(), m);
    EXPECT_NEAR(*contact->cursorX(), xm, 1e-9);

    // the elevation is drawn in the window, with the scale stated
    ASSERT_TRUE(window.showTab(QStringLiteral("elevation")));
    settle(200);
    EXPECT_GT(elevation->height(), panel->view()->height()); // the larger part of the panel
    EXPECT_GT(distinctColours(elevation->grab().toImage()), 20);
}
