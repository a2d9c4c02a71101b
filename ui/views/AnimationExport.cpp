#include "AnimationExport.h"

#include "AnimationSource.h"
#include "GifEncoder.h"
#include "VideoWriter.h"

#include "util/AtomicFile.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QSaveFile>
#include <QTemporaryFile>

#include <algorithm>
#include <cmath>
#include <exception>
#include <filesystem>
#include <system_error>

#include <sys/stat.h>

namespace catenary::ui {

QStringList animationExtensions() {
    return {QStringLiteral("gif"), QStringLiteral("mp4"), QStringLiteral("webm"), QStringLiteral("ogv")};
}

bool animationFormatFor(const QString& path, AnimationFormat& format) {
    const QString suffix = QFileInfo(path).suffix().toLower();
    if (suffix == QLatin1String("gif")) {
        format = AnimationFormat::Gif;
        return true;
    }
    if (animationExtensions().contains(suffix)) {
        format = AnimationFormat::Video;
        return true;
    }
    return false;
}

QString unsupportedAnimationFormatMessage(const QString& path) {
    QStringList names;
    for (const QString& extension : animationExtensions()) {
        names << QLatin1Char('.') + extension;
    }
    return QStringLiteral("cannot save the animation as '%1': the extension chooses the format, one of %2")
        .arg(QFileInfo(path).fileName(), names.join(QStringLiteral(", ")));
}

double animationFrameRate(const AnimationSource& source) {
    const int n = source.frameCount();
    if (n < 2) {
        return 10.0;
    }
    const double span = source.frameTime(n - 1) - source.frameTime(0);
    return span > 0.0 ? (n - 1) / span : 10.0;
}

QSize animationFrameSize(AnimationFormat format, const QSize& requested) {
    int w = std::clamp(requested.width(), 16, 8192), h = std::clamp(requested.height(), 16, 8192);
    if (format == AnimationFormat::Video) {
        w -= w % 2;
        h -= h % 2;
    }
    return {w, h};
}

namespace {

// Renders frame `frame` at exactly `size` (a source may round): the picture scaled if needed.
QImage frameImage(AnimationSource& source, int frame, const QSize& size) {
    QImage image = source.renderFrame(frame, size);
    if (image.isNull()) {
        return image;
    }
    if (image.size() != size) {
        image = image.scaled(size, Qt::IgnoreAspectRatio, Qt::SmoothTransformation);
    }
    return image.convertToFormat(QImage::Format_RGB32);
}

// GIF delays are whole centiseconds: each frame ends at the rounded time of the next one, so the
// total length stays right; at least 2 cs (viewers slow shorter delays down to 10 cs).
int gifDelay(const AnimationSource& source, int frame, double rate) {
    const int n = source.frameCount();
    const double t0 = source.frameTime(0);
    const auto at = [&](int i) {
        const double t = i < n ? source.frameTime(i) - t0 : (n > 1 ? source.frameTime(n - 1) - t0 : 0.0) + 1.0 / rate;
        return static_cast<int>(std::lround(100.0 * t));
    };
    return std::max(2, at(frame + 1) - at(frame));
}

AnimationExportResult writeGif(AnimationSource& source, const QString& path, const QSize& size,
                               const AnimationProgress& progress) {
    AnimationExportResult result;
    const int n = source.frameCount();
    const double rate = animationFrameRate(source);
    const QImage first = frameImage(source, 0, size);
    if (first.isNull()) {
        result.error = QStringLiteral("the view cannot be drawn off screen (no OpenGL)");
        return result;
    }
    // the palette: from the first, a middle and the last frame
    QList<QImage> samples{first};
    for (int i : {n / 2, n - 1}) {
        if (i > 0) {
            samples.push_back(frameImage(source, i, size));
        }
    }
    const GifEncoder encoder(samples);
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly) || file.write(encoder.header()) < 0) {
        result.error = QStringLiteral("cannot write %1: %2").arg(path, file.errorString());
        return result;
    }
    for (int i = 0; i < n; ++i) {
        const QImage image = i == 0 ? first : frameImage(source, i, size);
        if (image.isNull() || file.write(encoder.frame(image, gifDelay(source, i, rate))) < 0) {
            result.error = QStringLiteral("cannot write %1: %2").arg(path, file.errorString());
            return result; // QSaveFile discards the temporary file
        }
        result.frames = i + 1;
        if (progress && !progress(i + 1, n)) {
            file.cancelWriting();
            result.status = AnimationExportResult::Cancelled;
            return result;
        }
    }
    if (file.write(GifEncoder::trailer()) < 0 || !file.commit()) {
        result.error = QStringLiteral("cannot write %1: %2").arg(path, file.errorString());
        return result;
    }
    result.status = AnimationExportResult::Written;
    return result;
}

// A video through FFmpeg, written under a temporary name in the target's folder and renamed.
AnimationExportResult writeVideo(AnimationSource& source, const QString& path, const QSize& size,
                                 const AnimationProgress& progress) {
    AnimationExportResult result;
    const int n = source.frameCount();
    const QFileInfo target(path);
    QTemporaryFile temporary(target.absoluteDir().filePath(
        QStringLiteral(".%1.XXXXXX.%2").arg(target.completeBaseName(), target.suffix())));
    if (!temporary.open()) {
        result.error = QStringLiteral("cannot write %1: %2").arg(path, temporary.errorString());
        return result;
    }
    temporary.close(); // FFmpeg opens it by name; the QTemporaryFile removes it unless renamed
    {
        VideoWriter writer;
        if (!writer.open(temporary.fileName(), path, size, animationFrameRate(source), &result.error)) {
            return result;
        }
        for (int i = 0; i < n; ++i) {
            const QImage image = frameImage(source, i, size);
            if (image.isNull()) {
                result.error = QStringLiteral("the view cannot be drawn off screen (no OpenGL)");
                return result;
            }
            if (!writer.addFrame(image, &result.error)) {
                return result;
            }
            result.frames = i + 1;
            if (progress && !progress(i + 1, n)) {
                result.status = AnimationExportResult::Cancelled;
                return result;
            }
        }
        if (!writer.finish(&result.error)) {
            return result;
        }
    }
    std::error_code error;
    std::filesystem::rename(QFile::encodeName(temporary.fileName()).toStdString(),
                            QFile::encodeName(target.absoluteFilePath()).toStdString(), error);
    if (error) {
        result.error = QStringLiteral("cannot write %1: %2").arg(path, QString::fromStdString(error.message()));
        return result;
    }
    temporary.setAutoRemove(false);
    // a temporary file is private (0600): give the video the permissions of a new file (umask)
    const mode_t mask = umask(0);
    umask(mask);
    chmod(QFile::encodeName(target.absoluteFilePath()).constData(), 0666 & ~mask);
    result.status = AnimationExportResult::Written;
    return result;
}

} // namespace

AnimationExportResult exportAnimation(AnimationSource& source, const QString& path, const QSize& size,
                                      const AnimationProgress& progress) {
    QElapsedTimer clock;
    clock.start();
    AnimationExportResult result;
    AnimationFormat format = AnimationFormat::Gif;
    if (!animationFormatFor(path, format)) {
        result.error = unsupportedAnimationFormatMessage(path);
        return result;
    }
    if (source.frameCount() <= 0) {
        result.error = QStringLiteral("there are no animation frames: make a dynamic run first");
        return result;
    }
    QString target; // a symbolic link is written through; a device or FIFO is refused untouched
    try {
        target = QFile::decodeName(writableTarget(QFile::encodeName(path).toStdString()).c_str());
    } catch (const std::exception& e) {
        result.error = QString::fromUtf8(e.what());
        return result;
    }
    result.size = animationFrameSize(format, size);
    const AnimationExportResult written = format == AnimationFormat::Gif
                                              ? writeGif(source, target, result.size, progress)
                                              : writeVideo(source, target, result.size, progress);
    result.status = written.status;
    result.error = written.error;
    result.frames = written.frames;
    result.bytes = result.status == AnimationExportResult::Written ? QFileInfo(target).size() : 0;
    result.seconds = static_cast<double>(clock.elapsed()) / 1000.0;
    return result;
}

} // namespace catenary::ui
