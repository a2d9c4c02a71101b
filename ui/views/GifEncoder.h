#pragma once
// Animated GIF (GIF89a) encoder: one global 256-colour palette made by median cut from sample
// frames, LZW-compressed frames with their delays, looping forever.

#include <QByteArray>
#include <QImage>
#include <QList>
#include <QRgb>

#include <array>
#include <vector>

namespace catenary::ui {

class GifEncoder {
public:
    // The palette is made from `samples` (e.g. the first, a middle and the last frame); every frame
    // added later must have the size of the first sample.
    explicit GifEncoder(const QList<QImage>& samples);

    QSize size() const { return m_size; }
    const QList<QRgb>& palette() const { return m_palette; }
    // The file up to the first frame: header, screen descriptor, palette, loop extension.
    QByteArray header() const;
    // One frame shown for `delayCentiseconds` (graphic control extension, image, LZW data).
    QByteArray frame(const QImage& image, int delayCentiseconds) const;
    static QByteArray trailer() { return QByteArray(1, '\x3B'); }

    // The LZW code stream of the GIF image data (minimum code size 8) in 255-byte sub-blocks.
    static QByteArray compress(const std::vector<unsigned char>& indices);

private:
    int paletteIndex(QRgb colour) const;

    QSize m_size;
    QList<QRgb> m_palette;                    // 256 entries
    std::vector<unsigned char> m_lookup;      // palette index of every 15-bit colour (5 bits a channel)
};

} // namespace catenary::ui
