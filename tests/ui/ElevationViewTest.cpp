// The elevation view of the uplift inspection (ui/ElevationView): the arrangement of the wires
// at the default exaggeration on every sample, the slack droppers, the envelope and the
// rendering of a frame off screen.
#include "ElevationView.h"
#include "UiTestSupport.h"

#include "io/ModelIO.h"
#include "run/Job.h"

#include <QDir>

#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <set>

using namespace catenary::ui;
using namespace catenary::ui::test;

namespace {

// A coarse, short copy of a sample: 0.5 m elements, 1 ms steps, at most 1.5 s.
catenary::Model coarseCopy(const QString& file) {
    catenary::Model model = catenary::loadModel(file.toStdString());
    model.discretization.maxElementLength = std::max(model.discretization.maxElementLength, 0.5);
    model.dynamics.timeStep = std::max(model.dynamics.timeStep.value_or(1e-3), 1e-3);
    model.dynamics.courant.reset();
    model.dynamics.duration = std::min(model.dynamics.duration, 1.5);
    model.dynamics.frameRate = 25.0;
    model.snapshots.times.clear();
    model.analysis.from.reset(); // the whole (short) run
    model.analysis.to.reset();
    return model;
}

bool hasMessengerAndContact(const catenary::Model& model) {
    std::set<catenary::WireRole> roles;
    for (const catenary::SectionSpec& s : model.sections) {
        for (const catenary::WireSpec& w : s.wires) {
            roles.insert(w.role);
        }
    }
    return roles.count(catenary::WireRole::Messenger) > 0 && roles.count(catenary::WireRole::Contact) > 0;
}

int countPixels(const QImage& image, const std::function<bool(QRgb)>& match) {
    const QImage rgb = image.convertToFormat(QImage::Format_RGB32);
    int n = 0;
    for (int y = 0; y < rgb.height(); ++y) {
        for (int x = 0; x < rgb.width(); ++x) {
            n += match(rgb.pixel(x, y)) ? 1 : 0;
        }
    }
    return n;
}

} // namespace

TEST(ElevationViewTest, ContactWireIsNeverDrawnAboveTheMessengerAtTheDefaultOnEverySample) {
    const QStringList files = QDir(samplePath("")).entryList({QStringLiteral("*.json")}, QDir::Files, QDir::Name);
    int checked = 0;
    for (const QString& name : files) {
        const catenary::Model model = coarseCopy(samplePath("") + name);
        if (!hasMessengerAndContact(model)) {
            continue;
        }
        SCOPED_TRACE(name.toStdString());
        auto result = std::make_shared<const catenary::JobResult>(catenary::runJob(model, true));
        ElevationView view;
        view.resize(1280, 400);
        view.setScene(model, result);
        ASSERT_GT(view.frameCount(), 10);
        EXPECT_GE(view.exaggeration(), 1.0);
        EXPECT_EQ(view.exaggeration(), ElevationView::defaultExaggeration(*result));
        const QSize size(1280, 400);
        int worstFrame = -1;
        double smallestGapPx = 1e300;
        for (int f = 0; f < view.frameCount(); ++f) {
            for (const catenary::MeshDropper& d : result->mesh.droppers) {
                const double x = result->statics.positions[static_cast<std::size_t>(d.upperNode)].x();
                const double yUpper = view.toPixel(x, view.drawnZ(d.upperNode, f), size).y();
                const double yLower = view.toPixel(x, view.drawnZ(d.lowerNode, f), size).y();
                if (yLower - yUpper < smallestGapPx) { // pixel y grows downwards
                    smallestGapPx = yLower - yUpper;
                    worstFrame = f;
                }
            }
        }
        EXPECT_GT(smallestGapPx, 0.0) << "contact wire above its messenger in frame " << worstFrame;
        // the displacements are visible at all: the largest uplift is drawn over a pixel or more
        double largestUz = 0.0;
        for (const catenary::WireEnvelope& e : result->dynamics->envelopes) {
            largestUz = std::max(largestUz, *std::max_element(e.maxUz.begin(), e.maxUz.end()));
        }
        const double px = view.toPixel(0.0, 0.0, size).y() - view.toPixel(0.0, view.exaggeration() * largestUz, size).y();
        EXPECT_GT(px, 1.0);
        ++checked;
    }
    EXPECT_GE(checked, 9); // every sample of a catenary (not the single-wire model problems)
}

TEST(ElevationViewTest, RendersFramesWithTheEnvelopePantographAndSlackDroppers) {
    const catenary::Model model = coarseCopy(samplePath("en50318-2002-250-soft-droppers.json"));
    auto result = std::make_shared<const catenary::JobResult>(catenary::runJob(model, true));
    ElevationView view;
    view.setScene(model, result);
    ASSERT_GT(view.frameCount(), 10);
    ASSERT_EQ(view.pantographCount(), 1);
    // the frame with the most slack droppers
    int slackFrame = -1;
    std::size_t most = 0;
    for (int f = 0; f < view.frameCount(); ++f) {
        if (view.slackDroppers(f).size() > most) {
            most = view.slackDroppers(f).size();
            slackFrame = f;
        }
    }
    ASSERT_GE(slackFrame, 0) << "soft droppers go slack under the pantograph";
    // slack droppers agree with the solver's state at the frame
    const catenary::DynamicResult& d = *result->dynamics;
    const std::size_t droppers = result->mesh.droppers.size();
    EXPECT_EQ(static_cast<std::size_t>(std::count(d.frameSlack.begin() + static_cast<std::ptrdiff_t>(slackFrame * droppers),
                                                  d.frameSlack.begin() + static_cast<std::ptrdiff_t>((slackFrame + 1) * droppers), 1)),
              most);
    double x = 0.0, z = 0.0;
    ASSERT_TRUE(view.pantographHead(0, slackFrame, x, z));
    view.setFollowPantograph(true, 60.0);
    const QImage image = view.renderFrame(slackFrame, QSize(1280, 360));
    ASSERT_EQ(image.size(), QSize(1280, 360));
    image.save(QStringLiteral("elevation-test.png"));
    const auto orange = [](QRgb p) { return qRed(p) > 200 && qGreen(p) > 100 && qGreen(p) < 160 && qBlue(p) < 60; };
    const auto green = [](QRgb p) { return qRed(p) < 60 && qGreen(p) > 120 && qBlue(p) > 60 && qBlue(p) < 120; };
    const auto red = [](QRgb p) { return qRed(p) > 170 && qGreen(p) < 40 && qBlue(p) < 40; };
    EXPECT_GT(countPixels(image, orange), 20) << "slack droppers highlighted";
    EXPECT_GT(countPixels(image, green), 50) << "the envelope";
    EXPECT_GT(countPixels(image, red), 20) << "the pantograph head";
    // a frame without slack droppers has no highlighted dropper
    const QImage first = view.renderFrame(0, QSize(1280, 360));
    ASSERT_TRUE(view.slackDroppers(0).empty());
    EXPECT_LT(countPixels(first, orange), countPixels(image, orange));
    // following the pantograph: the window moves with the frame
    view.setFrame(slackFrame);
    const auto [x0, x1] = view.xRange();
    EXPECT_NEAR(0.5 * (x0 + x1), x, 1e-9);
    EXPECT_NEAR(x1 - x0, 60.0, 1e-9);
}

TEST(ElevationViewTest, ShowsTheDesignGeometryWithoutResults) {
    const catenary::Model model = catenary::loadModel(samplePath("simple-catenary.json").toStdString());
    ElevationView view;
    view.setScene(model, nullptr);
    EXPECT_TRUE(view.hasScene());
    EXPECT_EQ(view.frameCount(), 0);
    EXPECT_EQ(view.exaggeration(), 1.0);
    const QImage image = view.renderFrame(-1, QSize(800, 300));
    EXPECT_GT(distinctColours(image), 10);
}

TEST(ElevationViewTest, ScaleBarInMmAndTheLargestUpliftFrameOfTheAnalysisSection) {
    catenary::Model model = coarseCopy(samplePath("en50318-2002-250.json"));
    model.analysis.from = 30.0; // m, a part of the line the pantograph crosses in the run
    model.analysis.to = 80.0;
    auto result = std::make_shared<const catenary::JobResult>(catenary::runJob(model, true));
    ElevationView view;
    view.setScene(model, result);
    ASSERT_GT(view.frameCount(), 10);
    // the axis is in true static heights, the displacement has its own scale in mm
    EXPECT_TRUE(ElevationView::heightAxisTitle().startsWith(QStringLiteral("static height"))) ;
    const QSize size(1280, 720);
    const double perMm = view.pixelsPerMm(size);
    const double z0 = result->statics.positions[0].z();
    // 1 mm of displacement, exaggerated, on the pixels of the plot (toPixel is linear in z)
    EXPECT_NEAR(view.toPixel(0.0, z0, size).y() - view.toPixel(0.0, z0 + view.exaggeration() * 1e-3, size).y(), perMm,
                1e-9);
    const double mm = view.scaleBarMm(size);
    ASSERT_GT(mm, 0.0);
    EXPECT_LE(mm * perMm, 0.25 * (720 - 30 - 34) + 1e-9); // at most a quarter of the plot's height
    EXPECT_GT(mm * perMm, 0.25 * (720 - 30 - 34) / 2.5 - 1e-9); // the longest 1-2-5 value that fits
    // the largest uplift frame: a brute-force search over the contact-wire nodes in [30, 80] m
    double best = -1.0;
    int bestFrame = -1;
    const catenary::DynamicResult& d = *result->dynamics;
    const std::size_t nodes = result->statics.positions.size();
    for (const catenary::MeshWire& wire : result->mesh.wires) {
        if (wire.role != catenary::WireRole::Contact) {
            continue;
        }
        for (int node : wire.nodes) {
            const double x = result->statics.positions[static_cast<std::size_t>(node)].x();
            for (std::size_t f = 0; x >= 30.0 && x <= 80.0 && f < d.frameTimes.size(); ++f) {
                const double uz = d.frameUz[f * nodes + static_cast<std::size_t>(node)];
                if (uz > best) {
                    best = uz;
                    bestFrame = static_cast<int>(f);
                }
            }
        }
    }
    double uplift = 0.0;
    EXPECT_EQ(view.largestUpliftFrame(&uplift), bestFrame);
    EXPECT_NEAR(uplift, best, 1e-12);
    EXPECT_GT(uplift, 0.005); // m: the pantograph lifts the wire by millimetres
    EXPECT_GT(bestFrame, 0);
}

TEST(ElevationViewTest, TwoContactWiresAreTwoSeriesWithTheirOwnLegendEntries) {
    const catenary::Model model = catenary::loadModel(samplePath("dc-two-contact-wires.json").toStdString());
    ElevationView view;
    view.setScene(model, nullptr);
    ASSERT_TRUE(view.hasScene());
    std::vector<ElevationView::Key> contact;
    for (const ElevationView::Key& key : view.legendKeys()) {
        if (key.name.startsWith(QStringLiteral("contact wire"))) {
            contact.push_back(key);
        }
    }
    ASSERT_EQ(contact.size(), 2u);
    EXPECT_EQ(contact[0].name, QStringLiteral("contact wire CW1"));
    EXPECT_EQ(contact[1].name, QStringLiteral("contact wire CW2"));
    EXPECT_NE(contact[0].colour, contact[1].colour);
    EXPECT_NE(contact[0].style, contact[1].style);
    // both drawn: the second wire's colour is on the picture along the line
    const QColor second = contact[1].colour;
    const QImage image = view.renderFrame(-1, QSize(1280, 720));
    const int pixels = countPixels(image, [&second](QRgb p) {
        return std::abs(qRed(p) - second.red()) < 30 && std::abs(qGreen(p) - second.green()) < 30 &&
               std::abs(qBlue(p) - second.blue()) < 30;
    });
    EXPECT_GT(pixels, 300); // dashes along 1,2 km of line at 1280 px, beside the legend's 18 px
    // one contact wire: one plain entry
    ElevationView single;
    single.setScene(catenary::loadModel(samplePath("simple-catenary.json").toStdString()), nullptr);
    int entries = 0;
    for (const ElevationView::Key& key : single.legendKeys()) {
        entries += key.name == QStringLiteral("contact wire") ? 1 : 0;
    }
    EXPECT_EQ(entries, 1);
}
