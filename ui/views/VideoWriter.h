#pragma once
// A video file written frame by frame with FFmpeg's libraries (libavformat, libavcodec,
// libswscale): the container is guessed from the name of the target file (.mp4: H.264,
// .webm: VP9, .ogv: Theora), 4:2:0 colour, constant frame rate. FFmpeg stays out of this header.

#include <QImage>
#include <QString>

#include <memory>

namespace catenary::ui {

class VideoWriter {
public:
    VideoWriter();
    ~VideoWriter();
    VideoWriter(const VideoWriter&) = delete;
    VideoWriter& operator=(const VideoWriter&) = delete;

    // True when FFmpeg knows a container and an encoder for the extension of `fileName`.
    static bool supports(const QString& fileName);
    // Writes to `file` in the format that `formatOf` names by its extension (they differ when
    // writing under a temporary name); `size` must be even.
    bool open(const QString& file, const QString& formatOf, const QSize& size, double framesPerSecond,
              QString* error);
    bool addFrame(const QImage& image, QString* error); // image of the opened size
    bool finish(QString* error);                        // flushes the encoder, writes the trailer
    QString codecName() const;

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

} // namespace catenary::ui
