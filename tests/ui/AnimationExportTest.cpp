// Animation export: the GIF encoder against Qt's GIF reader (offscreen), and the 3D view's
// animation written as GIF, MP4, WebM and Ogg Theora, decoded with Qt and FFmpeg (under xvfb-run).
#include "AnimationExport.h"
#include "ElevationView.h"
#include "FrameCaption.h"
#include "PantographTrack.h"
#include "GifEncoder.h"
#include "LineView3D.h"
#include "MainWindow.h"
#include "ModelDocument.h"
#include "UiTestSupport.h"
#include "ViewPanel.h"

#include "io/ModelIO.h"
#include "run/Job.h"

#include <QBuffer>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QAction>
#include <QImageReader>
#include <QProgressDialog>
#include <QProcess>
#include <QRandomGenerator>
#include <QSlider>
#include <QTabWidget>
#include <QTemporaryDir>

#include <gtest/gtest.h>

using namespace catenary;
using namespace catenary::ui;
using namespace catenary::ui::test;

namespace {

QList<QImage> readGifFrames(const QByteArray& data) {
    QBuffer buffer;
    buffer.setData(data);
    buffer.open(QIODevice::ReadOnly);
    QImageReader reader(&buffer, "gif");
    QList<QImage> frames;
    for (QImage image = reader.read(); !image.isNull(); image = reader.read()) {
        frames.push_back(image.convertToFormat(QImage::Format_RGB32));
    }
    return frames;
}

QByteArray readAll(const QString& path) {
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

// Output of a program (stdout), or an empty string when it fails.
QString output(const QString& program, const QStringList& arguments) {
    QProcess process;
    process.start(program, arguments);
    if (!process.waitForFinished(120000) || process.exitStatus() != QProcess::NormalExit || process.exitCode() != 0) {
        return QString();
    }
    return QString::fromUtf8(process.readAllStandardOutput());
}

// Frames decoded by FFmpeg (ffprobe -count_frames); -1 when it cannot decode the file.
int ffprobeFrames(const QString& path) {
    const QString text = output(QStringLiteral("ffprobe"),
                                {QStringLiteral("-v"), QStringLiteral("error"), QStringLiteral("-count_frames"),
                                 QStringLiteral("-select_streams"), QStringLiteral("v:0"), QStringLiteral("-show_entries"),
                                 QStringLiteral("stream=nb_read_frames"), QStringLiteral("-of"),
                                 QStringLiteral("default=nokey=1:noprint_wrappers=1"), path});
    bool ok = false;
    const int frames = text.trimmed().toInt(&ok);
    return ok ? frames : -1;
}

// The MD5 of every decoded frame (ffmpeg -f framemd5, every frame as it is stored), in order.
QStringList frameHashes(const QString& path) {
    const QString text = output(QStringLiteral("ffmpeg"),
                                {QStringLiteral("-v"), QStringLiteral("error"), QStringLiteral("-i"), path,
                                 QStringLiteral("-vsync"), QStringLiteral("0"), QStringLiteral("-f"),
                                 QStringLiteral("framemd5"), QStringLiteral("-")});
    QStringList hashes;
    for (const QString& line : text.split(QLatin1Char('\n'), Qt::SkipEmptyParts)) {
        if (!line.startsWith(QLatin1Char('#'))) {
            hashes.push_back(line.section(QLatin1Char(','), -1).trimmed());
        }
    }
    return hashes;
}

// The 250 km/h reference model cut to half a second, coarse, 20 animation frames a second.
Model shortAnimatedModel() {
    Model model = loadModel(samplePath("en50318-2002-250.json").toStdString());
    model.dynamics.duration = 0.5;
    model.dynamics.timeStep = 1e-3;
    model.dynamics.frameRate = 20.0;
    model.discretization.maxElementLength = 1.0;
    model.analysis.from = 15.0;
    model.analysis.to = 60.0;
    model.snapshots.times.clear();
    return model;
}

// A window that has run the short model and shows its 3D view.
void runShortModel(MainWindow& window, const QTemporaryDir& dir) {
    const QString path = dir.filePath(QStringLiteral("short.json"));
    saveModel(shortAnimatedModel(), path.toStdString());
    window.setInteractive(false);
    ASSERT_TRUE(window.openFile(path));
    window.resize(900, 600);
    window.show();
    window.centralTabs()->setCurrentWidget(window.viewPanel());
    bool finished = false, succeeded = false;
    QObject::connect(&window, &MainWindow::runFinished, [&](bool ok) {
        finished = true;
        succeeded = ok;
    });
    ASSERT_TRUE(window.startRun(true));
    ASSERT_TRUE(waitFor([&] { return finished; }, 90000));
    ASSERT_TRUE(succeeded);
    ASSERT_TRUE(waitFor([&] { return window.viewPanel()->view()->isValid(); }, 5000));
    settle(200);
}

int differentPixels(const QImage& a, const QImage& b) {
    int count = 0;
    for (int y = 0; y < std::min(a.height(), b.height()); ++y) {
        for (int x = 0; x < std::min(a.width(), b.width()); ++x) {
            count += a.pixel(x, y) != b.pixel(x, y) ? 1 : 0;
        }
    }
    return count;
}

} // namespace

TEST(GifEncoderTest, NoiseAndGradientsDecodeToTheirPaletteIndices) {
    // noise fills the LZW table many times over (code size 9 to 12 and clear codes)
    QImage noise(301, 203, QImage::Format_RGB32);
    QRandomGenerator random(7);
    for (int y = 0; y < noise.height(); ++y) {
        for (int x = 0; x < noise.width(); ++x) {
            noise.setPixel(x, y, qRgb(random.bounded(256), random.bounded(256), random.bounded(256)));
        }
    }
    QImage gradient(301, 203, QImage::Format_RGB32);
    for (int y = 0; y < gradient.height(); ++y) {
        for (int x = 0; x < gradient.width(); ++x) {
            gradient.setPixel(x, y, qRgb(x * 255 / 300, y * 255 / 202, 128));
        }
    }
    const GifEncoder encoder({noise, gradient});
    EXPECT_EQ(encoder.palette().size(), 256);
    const QByteArray gif = encoder.header() + encoder.frame(noise, 5) + encoder.frame(gradient, 7) + GifEncoder::trailer();
    const QList<QImage> frames = readGifFrames(gif);
    ASSERT_EQ(frames.size(), 2);
    for (int f = 0; f < 2; ++f) {
        const QImage& source = f == 0 ? noise : gradient;
        const GifEncoder single({source});
        ASSERT_EQ(frames[f].size(), source.size());
        // every decoded pixel is a palette colour, and the same one the encoder picked
        const QByteArray alone = encoder.header() + encoder.frame(source, 5) + GifEncoder::trailer();
        const QImage decoded = readGifFrames(alone).value(0);
        EXPECT_EQ(differentPixels(decoded, frames[f]), 0);
        int offPalette = 0;
        for (int y = 0; y < decoded.height(); y += 3) {
            for (int x = 0; x < decoded.width(); x += 3) {
                offPalette += encoder.palette().contains(decoded.pixel(x, y) | 0xFF000000u) ? 0 : 1;
            }
        }
        EXPECT_EQ(offPalette, 0);
    }
    // the gradient's colours stay close to the original (median cut palette)
    double error = 0.0;
    for (int y = 0; y < gradient.height(); ++y) {
        for (int x = 0; x < gradient.width(); ++x) {
            const QRgb a = gradient.pixel(x, y), b = frames[1].pixel(x, y);
            error += std::abs(qRed(a) - qRed(b)) + std::abs(qGreen(a) - qGreen(b)) + std::abs(qBlue(a) - qBlue(b));
        }
    }
    EXPECT_LT(error / (3.0 * gradient.width() * gradient.height()), 12.0);
}

TEST(GifEncoderTest, EmptyAndUniformImagesAreValid) {
    QImage white(17, 9, QImage::Format_RGB32);
    white.fill(Qt::white);
    const GifEncoder encoder({white});
    const QList<QImage> frames = readGifFrames(encoder.header() + encoder.frame(white, 10) + GifEncoder::trailer());
    ASSERT_EQ(frames.size(), 1);
    EXPECT_EQ(frames[0].pixel(8, 4), qRgb(255, 255, 255));
    EXPECT_FALSE(GifEncoder::compress({}).isEmpty());
}

TEST(View3DAnimationTest, GifAndVideosHoldEveryFrame) {
    QTemporaryDir dir;
    MainWindow window;
    runShortModel(window, dir);
    LineView3D* view = window.viewPanel()->view();
    const int frames = view->frameCount();
    ASSERT_GE(frames, 10); // 0.5 s at 20 Hz
    EXPECT_NEAR(animationFrameRate(*view), 20.0, 1e-6);
    const int shown = view->frame();
    // The short run moves the wires by millimetres: drawn in true proportions, consecutive frames
    // hardly differ (and Ogg Theora stores an unchanged frame as an empty packet that decodes to
    // nothing). Stretched and exaggerated, every frame differs, so every frame can be counted.
    view->setAxisScales(20.0, 5.0);
    view->setExaggeration(500.0);

    const QString gif = dir.filePath(QStringLiteral("run.gif"));
    const AnimationExportResult g = window.exportAnimation(gif, QSize(480, 270));
    ASSERT_EQ(g.status, AnimationExportResult::Written) << g.error.toStdString();
    EXPECT_EQ(g.frames, frames);
    EXPECT_EQ(g.bytes, QFileInfo(gif).size());
    const QList<QImage> decoded = readGifFrames(readAll(gif));
    ASSERT_EQ(decoded.size(), frames);
    EXPECT_EQ(decoded[0].size(), QSize(480, 270));
    EXPECT_GT(distinctColours(decoded[0]), 20);
    EXPECT_GT(differentPixels(decoded[0], decoded[frames / 2]), 50); // the pantograph has moved
    EXPECT_EQ(ffprobeFrames(gif), frames);
    EXPECT_EQ(view->frame(), shown); // the view keeps its frame

    for (const QString& extension : {QStringLiteral("mp4"), QStringLiteral("webm"), QStringLiteral("ogv")}) {
        const QString video = dir.filePath(QStringLiteral("run.") + extension);
        const AnimationExportResult v = window.exportAnimation(video, QSize(481, 271)); // odd: rounded to even
        ASSERT_EQ(v.status, AnimationExportResult::Written) << extension.toStdString() << ": " << v.error.toStdString();
        EXPECT_EQ(v.size, QSize(480, 270));
        EXPECT_EQ(v.frames, frames);
        EXPECT_EQ(ffprobeFrames(video), frames) << extension.toStdString();
        const QStringList hashes = frameHashes(video);
        ASSERT_EQ(hashes.size(), frames) << extension.toStdString();
        EXPECT_NE(hashes.front(), hashes[frames / 2]) << extension.toStdString();
        EXPECT_TRUE(QFileInfo(video).permissions() & QFileDevice::ReadOther); // not the temporary file's 0600
    }

    EXPECT_EQ(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden).size(), 5); // model, gif, 3 videos: no leftovers
}

TEST(View3DAnimationTest, UnknownExtensionAndCancelLeaveNoFile) {
    QTemporaryDir dir;
    MainWindow window;
    runShortModel(window, dir);
    LineView3D* view = window.viewPanel()->view();
    const AnimationExportResult bad = exportAnimation(*view, dir.filePath(QStringLiteral("run.avi")), QSize(320, 200));
    EXPECT_EQ(bad.status, AnimationExportResult::Failed);
    EXPECT_TRUE(bad.error.contains(QStringLiteral("one of .gif, .mp4, .webm, .ogv"))) << bad.error.toStdString();
    EXPECT_FALSE(bad.error.contains(QLatin1Char('\n')));
    for (const QString& name : {QStringLiteral("cut.gif"), QStringLiteral("cut.mp4"), QStringLiteral("cut.webm")}) {
        int calls = 0;
        const AnimationExportResult cut = exportAnimation(*view, dir.filePath(name), QSize(320, 200),
                                                          [&calls](int, int) { return ++calls < 3; });
        EXPECT_EQ(cut.status, AnimationExportResult::Cancelled) << name.toStdString();
        EXPECT_EQ(calls, 3);
    }
    // an existing file stays as it was when the export is cancelled
    const QString kept = dir.filePath(QStringLiteral("kept.gif"));
    QFile file(kept);
    ASSERT_TRUE(file.open(QIODevice::WriteOnly));
    file.write("old");
    file.close();
    exportAnimation(*view, kept, QSize(320, 200), [](int, int) { return false; });
    EXPECT_EQ(readAll(kept), QByteArray("old"));
    EXPECT_EQ(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden),
              QStringList({QStringLiteral("kept.gif"), QStringLiteral("short.json")}));
}

TEST(View3DAnimationTest, ProgressDialogCancelsTheExport) {
    QTemporaryDir dir;
    {
        MainWindow empty;
        auto* action = empty.findChild<QAction*>(QStringLiteral("exportAnimationAction"));
        ASSERT_NE(action, nullptr);
        EXPECT_FALSE(action->isEnabled()); // no frames before a run
    }
    MainWindow window;
    runShortModel(window, dir);
    EXPECT_TRUE(window.findChild<QAction*>(QStringLiteral("exportAnimationAction"))->isEnabled());
    const QString path = dir.filePath(QStringLiteral("cancelled.mp4"));
    int shownAt = -1;
    QTimer clicker;
    clicker.setInterval(5);
    QObject::connect(&clicker, &QTimer::timeout, [&] {
        auto* dialog = window.findChild<QProgressDialog*>(QStringLiteral("animationProgress"));
        if (dialog != nullptr && dialog->isVisible() && dialog->value() >= 2 && shownAt < 0) {
            shownAt = dialog->value();
            dialog->cancel(); // what its Cancel button does
        }
    });
    clicker.start();
    const AnimationExportResult result = window.exportAnimation(path, QSize(320, 180), true);
    clicker.stop();
    EXPECT_GE(shownAt, 2);
    EXPECT_EQ(result.status, AnimationExportResult::Cancelled);
    EXPECT_LT(result.frames, window.viewPanel()->view()->frameCount());
    EXPECT_FALSE(QFileInfo::exists(path));
    EXPECT_EQ(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden), QStringList({QStringLiteral("short.json")}));
}

TEST(CommandLineAnimationTest, StudioSavesTheAnimationUnattended) {
    QTemporaryDir dir;
    const QString model = dir.filePath(QStringLiteral("short.json"));
    saveModel(shortAnimatedModel(), model.toStdString());
    const QString gif = dir.filePath(QStringLiteral("a.gif"));
    QProcess process;
    process.start(QStringLiteral(CATENARY_STUDIO_PATH), {model, QStringLiteral("--run"), QStringLiteral("--size"),
                                                         QStringLiteral("640x360"), QStringLiteral("--animation"), gif});
    ASSERT_TRUE(process.waitForFinished(120000));
    EXPECT_EQ(process.exitCode(), 0) << process.readAllStandardError().toStdString();
    EXPECT_TRUE(QString::fromUtf8(process.readAllStandardOutput()).contains(QStringLiteral("frames/s")));
    const QList<QImage> frames = readGifFrames(readAll(gif));
    EXPECT_EQ(frames.size(), 11); // t = 0, 0.05, ..., 0.5 s
    EXPECT_EQ(frames.value(0).size(), QSize(640, 360));
    EXPECT_EQ(ffprobeFrames(gif), 11);

    // an unknown extension: one line naming the formats, before the run
    QProcess bad;
    bad.start(QStringLiteral(CATENARY_STUDIO_PATH), {model, QStringLiteral("--run"), QStringLiteral("--animation"),
                                                     dir.filePath(QStringLiteral("a.mkv"))});
    ASSERT_TRUE(bad.waitForFinished(60000));
    EXPECT_EQ(bad.exitCode(), 2);
    // the last line (Qt may note a missing XDG_RUNTIME_DIR before it)
    const QString error = QString::fromUtf8(bad.readAllStandardError()).trimmed().section(QLatin1Char('\n'), -1);
    EXPECT_TRUE(error.startsWith(QStringLiteral("catenary-studio: cannot save the animation as 'a.mkv'")))
        << error.toStdString();
    EXPECT_TRUE(error.contains(QStringLiteral("one of .gif, .mp4, .webm, .ogv"))) << error.toStdString();

    // no run, no frames
    QProcess none;
    none.start(QStringLiteral(CATENARY_STUDIO_PATH), {model, QStringLiteral("--animation"), gif + QStringLiteral(".gif")});
    ASSERT_TRUE(none.waitForFinished(60000));
    EXPECT_EQ(none.exitCode(), 2);
    EXPECT_TRUE(QString::fromUtf8(none.readAllStandardError()).contains(QStringLiteral("add --run")));
    EXPECT_FALSE(QFileInfo::exists(gif + QStringLiteral(".gif")));
}

// Dark pixels (text) in the top right strip of a picture, where the 3D view writes the caption.
static int darkPixelsTopRight(const QImage& image) {
    int count = 0;
    for (int y = 0; y < 26; ++y) {
        for (int x = image.width() * 3 / 5; x < image.width(); ++x) {
            const QRgb p = image.pixel(x, y);
            count += qRed(p) + qGreen(p) + qBlue(p) < 200 ? 1 : 0;
        }
    }
    return count;
}

TEST(View3DAnimationTest, FramesCarryTheTimeAndTheLeadingPantographsPlace) {
    QTemporaryDir dir;
    MainWindow window;
    runShortModel(window, dir);
    ViewPanel* panel = window.viewPanel();
    LineView3D* view = panel->view();
    ElevationView* elevation = panel->elevation();
    const auto result = window.document()->results();
    ASSERT_TRUE(result && result->dynamics);
    // after the run the slider shows the frame of the largest uplift in the analysis section
    EXPECT_EQ(panel->timeSlider()->value(), elevation->largestUpliftFrame());
    EXPECT_EQ(view->frame(), elevation->largestUpliftFrame());
    const int k = view->frameCount() / 2;
    panel->setFrame(k);
    // the caption: the time of the frame and where the leading pantograph is, with its span
    const catenary::DynamicResult& d = *result->dynamics;
    const double t = d.frameTimes[static_cast<std::size_t>(k)];
    const double x = pantographAt(d, leadingPantograph(d), t).x;
    int span = 0; // supports every 65 m from x = 0 m in the reference model's only section
    const std::vector<double>& supports = result->mesh.sectionSupportX.front();
    for (std::size_t i = 0; i + 1 < supports.size(); ++i) {
        span = x >= supports[i] && x <= supports[i + 1] && span == 0 ? static_cast<int>(i) + 1 : span;
    }
    ASSERT_GT(span, 0);
    const QString expected = QStringLiteral("t = %1 s   leading pantograph at x = %2 m, span %3")
                                 .arg(t, 0, 'f', 3)
                                 .arg(x, 0, 'f', 1)
                                 .arg(span);
    EXPECT_EQ(frameCaption(*result, k), expected);
    EXPECT_EQ(view->frameCaption(), expected);
    // drawn on the exported frame: text in the top right strip, none there in the static state
    const QImage withCaption = view->renderFrame(k, QSize(640, 360));
    const QImage staticState = view->renderFrame(-1, QSize(640, 360));
    ASSERT_FALSE(withCaption.isNull());
    const int text = darkPixelsTopRight(withCaption);
    EXPECT_GT(text, 150) << "caption pixels";
    EXPECT_LT(darkPixelsTopRight(staticState), text / 4);
    EXPECT_EQ(view->frameCaption(), expected); // the view keeps its own frame

    // the elevation as an animation: every frame, each with the caption in its title line
    const QString gif = dir.filePath(QStringLiteral("elevation.gif"));
    const AnimationExportResult g = window.exportAnimation(gif, QSize(800, 450), false, AnimationView::Elevation);
    ASSERT_EQ(g.status, AnimationExportResult::Written) << g.error.toStdString();
    EXPECT_EQ(g.frames, elevation->frameCount());
    const QList<QImage> frames = readGifFrames(readAll(gif));
    ASSERT_EQ(frames.size(), elevation->frameCount());
    EXPECT_EQ(frames[0].size(), QSize(800, 450));
    // the title line (y < 16 px) changes from frame to frame: the time is written on every frame
    const auto titleDiffers = [](const QImage& a, const QImage& b) {
        int n = 0;
        for (int y = 0; y < 16; ++y) {
            for (int px = 0; px < a.width(); ++px) {
                n += a.pixel(px, y) != b.pixel(px, y) ? 1 : 0;
            }
        }
        return n;
    };
    EXPECT_GT(titleDiffers(frames[1], frames[2]), 10);
    EXPECT_GT(titleDiffers(frames[0], frames[frames.size() - 1]), 10);
}
