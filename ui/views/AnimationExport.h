#pragma once
// Saving an animation (any AnimationSource: the 3D view, ...) as an animated GIF or a video (MP4,
// WebM or Ogg Theora through FFmpeg's libraries). The file's extension chooses the format; the file
// is written next to the target under a temporary name and renamed when complete, so a cancelled
// or failed export leaves no file.

#include <QSize>
#include <QString>
#include <QStringList>

#include <functional>

namespace catenary::ui {

class AnimationSource;

enum class AnimationFormat { Gif, Video };

// The view whose frames are saved: the 3D view or the elevation (File > Export animation…,
// catenary-studio --animation-view). Each writes the time and the leading pantograph's position
// and span on every frame (FrameCaption).
enum class AnimationView { View3D, Elevation };
inline QStringList animationViewNames() { return {QStringLiteral("3d"), QStringLiteral("elevation")}; }
// "3d" or "elevation" (case-insensitive); false for any other name.
inline bool animationViewFor(const QString& name, AnimationView& view) {
    const qsizetype index = animationViewNames().indexOf(name.toLower());
    if (index >= 0) {
        view = index == 0 ? AnimationView::View3D : AnimationView::Elevation;
    }
    return index >= 0;
}

// The supported extensions, lower case without the dot: "gif", "mp4", "webm", "ogv".
QStringList animationExtensions();
// The format of `path` by its extension (case-insensitive); false for any other extension.
bool animationFormatFor(const QString& path, AnimationFormat& format);
// One line for an unsupported extension, naming the supported ones.
QString unsupportedAnimationFormatMessage(const QString& path);
// Frames per second of the source (from its first and last frame time; 10 for one frame).
double animationFrameRate(const AnimationSource& source);
// The size a format can take: videos need even dimensions (rounded down), at least 16x16.
QSize animationFrameSize(AnimationFormat format, const QSize& requested);

// Called after each frame written: (frames done, frame count); returning false cancels.
using AnimationProgress = std::function<bool(int done, int total)>;

struct AnimationExportResult {
    enum Status { Written, Cancelled, Failed };
    Status status = Failed;
    QString error;       // one line when Failed
    int frames = 0;      // frames written
    QSize size;          // of the frames
    qint64 bytes = 0;    // file size
    double seconds = 0;  // wall-clock time of the export
};

// Renders every frame of `source` at `size` (adjusted by animationFrameSize) and writes `path`.
AnimationExportResult exportAnimation(AnimationSource& source, const QString& path, const QSize& size,
                                      const AnimationProgress& progress = {});

} // namespace catenary::ui
