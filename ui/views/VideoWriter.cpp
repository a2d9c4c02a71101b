#include "VideoWriter.h"

#include <QFile>
#include <QFileInfo>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include <algorithm>
#include <cmath>

namespace catenary::ui {

namespace {

QString avError(int code) {
    char text[AV_ERROR_MAX_STRING_SIZE] = {};
    av_strerror(code, text, sizeof(text));
    return QString::fromUtf8(text);
}

// The encoder of a container: the one FFmpeg prefers for it, or the usual free alternatives.
const AVCodec* encoderFor(const AVOutputFormat* format) {
    if (format == nullptr) {
        return nullptr;
    }
    const QString name = QString::fromUtf8(format->name);
    QStringList names;
    if (name.contains(QLatin1String("mp4"))) {
        names = {QStringLiteral("libx264"), QStringLiteral("mpeg4")};
    } else if (name.contains(QLatin1String("webm"))) {
        names = {QStringLiteral("libvpx-vp9"), QStringLiteral("libvpx")};
    } else if (name == QLatin1String("ogg") || name == QLatin1String("ogv")) {
        names = {QStringLiteral("libtheora")};
    }
    for (const QString& encoder : names) {
        if (const AVCodec* codec = avcodec_find_encoder_by_name(encoder.toLatin1().constData())) {
            return codec;
        }
    }
    return format->video_codec != AV_CODEC_ID_NONE && names.isEmpty() ? nullptr
                                                                       : avcodec_find_encoder(format->video_codec);
}

const AVOutputFormat* formatFor(const QString& fileName) {
    const QString suffix = QFileInfo(fileName).suffix().toLower();
    if (suffix != QLatin1String("mp4") && suffix != QLatin1String("webm") && suffix != QLatin1String("ogv")) {
        return nullptr;
    }
    return av_guess_format(nullptr, QFile::encodeName(fileName).constData(), nullptr);
}

} // namespace

struct VideoWriter::Impl {
    AVFormatContext* format = nullptr;
    AVCodecContext* codec = nullptr;
    AVStream* stream = nullptr;
    AVFrame* frame = nullptr;
    AVPacket* packet = nullptr;
    SwsContext* scaler = nullptr;
    std::int64_t nextPts = 0;
    bool fileOpen = false;

    ~Impl() {
        avcodec_free_context(&codec);
        av_frame_free(&frame);
        av_packet_free(&packet);
        sws_freeContext(scaler);
        if (format != nullptr) {
            if (fileOpen) {
                avio_closep(&format->pb);
            }
            avformat_free_context(format);
        }
    }

    // Sends a frame (null: the end) and writes every packet the encoder gives back.
    int encode(const AVFrame* input) {
        int status = avcodec_send_frame(codec, input);
        while (status >= 0) {
            status = avcodec_receive_packet(codec, packet);
            if (status == AVERROR(EAGAIN) || status == AVERROR_EOF) {
                return 0;
            }
            if (status < 0) {
                break;
            }
            if (packet->duration <= 0) {
                packet->duration = 1; // one frame: without it MP4's edit list ends before the last frame
            }
            av_packet_rescale_ts(packet, codec->time_base, stream->time_base);
            packet->stream_index = stream->index;
            status = av_interleaved_write_frame(format, packet); // takes the packet's data
        }
        return status;
    }
};

VideoWriter::VideoWriter() : m_impl(std::make_unique<Impl>()) {}

VideoWriter::~VideoWriter() = default;

bool VideoWriter::supports(const QString& fileName) { return encoderFor(formatFor(fileName)) != nullptr; }

QString VideoWriter::codecName() const {
    return m_impl->codec != nullptr && m_impl->codec->codec != nullptr ? QString::fromUtf8(m_impl->codec->codec->name)
                                                                        : QString();
}

bool VideoWriter::open(const QString& file, const QString& formatOf, const QSize& size, double framesPerSecond,
                       QString* error) {
    Impl& d = *m_impl;
    av_log_set_level(AV_LOG_ERROR);
    const AVOutputFormat* container = formatFor(formatOf);
    const AVCodec* encoder = encoderFor(container);
    const auto fail = [error](const QString& message) {
        if (error != nullptr) {
            *error = message;
        }
        return false;
    };
    if (encoder == nullptr) {
        return fail(QStringLiteral("no video encoder for %1").arg(QFileInfo(formatOf).fileName()));
    }
    const QByteArray name = QFile::encodeName(file);
    if (avformat_alloc_output_context2(&d.format, container, nullptr, name.constData()) < 0 || d.format == nullptr) {
        return fail(QStringLiteral("cannot make a %1 file").arg(QString::fromUtf8(container->name)));
    }
    d.stream = avformat_new_stream(d.format, nullptr);
    d.codec = avcodec_alloc_context3(encoder);
    d.frame = av_frame_alloc();
    d.packet = av_packet_alloc();
    if (d.stream == nullptr || d.codec == nullptr || d.frame == nullptr || d.packet == nullptr) {
        return fail(QStringLiteral("out of memory"));
    }
    const AVRational rate = av_d2q(std::clamp(framesPerSecond, 1.0, 1000.0), 100000);
    d.codec->width = size.width();
    d.codec->height = size.height();
    d.codec->time_base = av_inv_q(rate);
    d.codec->framerate = rate;
    d.codec->pix_fmt = AV_PIX_FMT_YUV420P;
    d.codec->gop_size = std::max(1, static_cast<int>(std::lround(framesPerSecond)));
    // about 0.2 bit a pixel: sharp lines on a smooth background
    d.codec->bit_rate = std::max<std::int64_t>(
        200000, static_cast<std::int64_t>(0.2 * size.width() * size.height() * std::clamp(framesPerSecond, 1.0, 1000.0)));
    if (QString::fromUtf8(encoder->name) == QLatin1String("libx264")) {
        d.codec->bit_rate = 0; // constant quality instead
        av_opt_set(d.codec->priv_data, "crf", "20", 0);
        av_opt_set(d.codec->priv_data, "preset", "fast", 0);
    }
    d.codec->max_b_frames = 0; // every frame decodes in order, also with an MP4 edit list
    if ((d.format->oformat->flags & AVFMT_GLOBALHEADER) != 0) {
        d.codec->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
    }
    d.stream->time_base = d.codec->time_base;
    int status = avcodec_open2(d.codec, encoder, nullptr);
    if (status < 0) {
        return fail(QStringLiteral("cannot start the %1 encoder: %2").arg(QString::fromUtf8(encoder->name), avError(status)));
    }
    avcodec_parameters_from_context(d.stream->codecpar, d.codec);
    status = avio_open(&d.format->pb, name.constData(), AVIO_FLAG_WRITE);
    if (status < 0) {
        return fail(QStringLiteral("cannot write %1: %2").arg(file, avError(status)));
    }
    d.fileOpen = true;
    status = avformat_write_header(d.format, nullptr);
    if (status < 0) {
        return fail(QStringLiteral("cannot write %1: %2").arg(file, avError(status)));
    }
    d.frame->format = d.codec->pix_fmt;
    d.frame->width = size.width();
    d.frame->height = size.height();
    d.scaler = sws_getContext(size.width(), size.height(), AV_PIX_FMT_BGRA, size.width(), size.height(),
                              AV_PIX_FMT_YUV420P, SWS_BICUBIC, nullptr, nullptr, nullptr);
    if (av_frame_get_buffer(d.frame, 0) < 0 || d.scaler == nullptr) {
        return fail(QStringLiteral("out of memory"));
    }
    return true;
}

bool VideoWriter::addFrame(const QImage& image, QString* error) {
    Impl& d = *m_impl;
    const QImage bgra = image.convertToFormat(QImage::Format_RGB32); // B, G, R, 255 in memory
    if (d.scaler == nullptr || bgra.width() != d.codec->width || bgra.height() != d.codec->height ||
        av_frame_make_writable(d.frame) < 0) {
        if (error != nullptr) {
            *error = QStringLiteral("the video frame has the wrong size");
        }
        return false;
    }
    const uint8_t* source[1] = {bgra.constBits()};
    const int stride[1] = {static_cast<int>(bgra.bytesPerLine())};
    sws_scale(d.scaler, source, stride, 0, bgra.height(), d.frame->data, d.frame->linesize);
    d.frame->pts = d.nextPts++;
    const int status = d.encode(d.frame);
    if (status < 0 && error != nullptr) {
        *error = QStringLiteral("the video encoder failed: %1").arg(avError(status));
    }
    return status >= 0;
}

bool VideoWriter::finish(QString* error) {
    Impl& d = *m_impl;
    int status = d.encode(nullptr);
    if (status >= 0) {
        status = av_write_trailer(d.format);
    }
    if (d.fileOpen) {
        const int closed = avio_closep(&d.format->pb);
        d.fileOpen = false;
        status = status < 0 ? status : closed;
    }
    if (status < 0 && error != nullptr) {
        *error = QStringLiteral("cannot finish the video: %1").arg(avError(status));
    }
    return status >= 0;
}

} // namespace catenary::ui
