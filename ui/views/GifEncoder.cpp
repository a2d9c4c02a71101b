#include "GifEncoder.h"

#include <algorithm>
#include <cstdint>
#include <numeric>

namespace catenary::ui {

namespace {

int key15(QRgb c) { return ((qRed(c) >> 3) << 10) | ((qGreen(c) >> 3) << 5) | (qBlue(c) >> 3); }

int channel(int key, int which) { return (key >> (10 - 5 * which)) & 31; }

struct ColourCount {
    int key = 0;
    std::uint64_t count = 0;
};

// Median cut: the box with the widest channel range is split at the median of its pixels along
// that channel, until there are 256 boxes or no box has two colours.
QList<QRgb> medianCut(std::vector<ColourCount>& colours) {
    struct Box {
        size_t begin, end;
    };
    std::vector<Box> boxes;
    if (!colours.empty()) {
        boxes.push_back({0, colours.size()});
    }
    const auto widest = [&](const Box& box, int& axis) {
        int best = -1;
        for (int c = 0; c < 3; ++c) {
            int lo = 31, hi = 0;
            for (size_t i = box.begin; i < box.end; ++i) {
                lo = std::min(lo, channel(colours[i].key, c));
                hi = std::max(hi, channel(colours[i].key, c));
            }
            if (hi - lo > best) {
                best = hi - lo;
                axis = c;
            }
        }
        return best;
    };
    while (boxes.size() < 256) {
        int chosen = -1, chosenAxis = 0, chosenRange = 0;
        for (size_t b = 0; b < boxes.size(); ++b) {
            int axis = 0;
            const int range = boxes[b].end - boxes[b].begin > 1 ? widest(boxes[b], axis) : 0;
            if (range > chosenRange) {
                chosen = static_cast<int>(b);
                chosenAxis = axis;
                chosenRange = range;
            }
        }
        if (chosen < 0) {
            break;
        }
        Box box = boxes[static_cast<size_t>(chosen)];
        std::sort(colours.begin() + static_cast<std::ptrdiff_t>(box.begin),
                  colours.begin() + static_cast<std::ptrdiff_t>(box.end),
                  [&](const ColourCount& a, const ColourCount& b) {
                      return channel(a.key, chosenAxis) < channel(b.key, chosenAxis);
                  });
        std::uint64_t total = 0;
        for (size_t i = box.begin; i < box.end; ++i) {
            total += colours[i].count;
        }
        size_t split = box.begin + 1;
        for (std::uint64_t sum = colours[box.begin].count; split + 1 < box.end && 2 * sum < total; ++split) {
            sum += colours[split].count;
        }
        boxes[static_cast<size_t>(chosen)] = {box.begin, split};
        boxes.push_back({split, box.end});
    }
    QList<QRgb> palette;
    for (const Box& box : boxes) {
        double sum[3] = {0, 0, 0};
        double weight = 0.0;
        for (size_t i = box.begin; i < box.end; ++i) {
            const double w = static_cast<double>(colours[i].count);
            for (int c = 0; c < 3; ++c) {
                sum[c] += w * channel(colours[i].key, c);
            }
            weight += w;
        }
        int value[3];
        for (int c = 0; c < 3; ++c) {
            value[c] = std::clamp(static_cast<int>(sum[c] / std::max(weight, 1.0) * 255.0 / 31.0 + 0.5), 0, 255);
        }
        palette.push_back(qRgb(value[0], value[1], value[2]));
    }
    while (palette.size() < 256) {
        palette.push_back(qRgb(0, 0, 0));
    }
    return palette;
}

void putWord(QByteArray& out, int value) {
    out.append(static_cast<char>(value & 0xFF));
    out.append(static_cast<char>((value >> 8) & 0xFF));
}

} // namespace

GifEncoder::GifEncoder(const QList<QImage>& samples) {
    std::vector<std::uint64_t> histogram(32768, 0);
    for (const QImage& sample : samples) {
        if (m_size.isEmpty()) {
            m_size = sample.size();
        }
        const QImage rgb = sample.convertToFormat(QImage::Format_RGB32);
        for (int y = 0; y < rgb.height(); ++y) {
            const auto* line = reinterpret_cast<const QRgb*>(rgb.constScanLine(y));
            for (int x = 0; x < rgb.width(); ++x) {
                ++histogram[static_cast<size_t>(key15(line[x]))];
            }
        }
    }
    std::vector<ColourCount> colours;
    for (int k = 0; k < 32768; ++k) {
        if (histogram[static_cast<size_t>(k)] > 0) {
            colours.push_back({k, histogram[static_cast<size_t>(k)]});
        }
    }
    m_palette = medianCut(colours);
    m_lookup.resize(32768);
    for (int k = 0; k < 32768; ++k) {
        const int r = channel(k, 0) * 255 / 31, g = channel(k, 1) * 255 / 31, b = channel(k, 2) * 255 / 31;
        int best = 0, bestDistance = 1 << 30;
        for (int i = 0; i < m_palette.size(); ++i) {
            const int dr = qRed(m_palette[i]) - r, dg = qGreen(m_palette[i]) - g, db = qBlue(m_palette[i]) - b;
            const int distance = 2 * dr * dr + 4 * dg * dg + 3 * db * db;
            if (distance < bestDistance) {
                bestDistance = distance;
                best = i;
            }
        }
        m_lookup[static_cast<size_t>(k)] = static_cast<unsigned char>(best);
    }
}

int GifEncoder::paletteIndex(QRgb colour) const { return m_lookup[static_cast<size_t>(key15(colour))]; }

QByteArray GifEncoder::header() const {
    QByteArray out("GIF89a");
    putWord(out, m_size.width());
    putWord(out, m_size.height());
    out.append(static_cast<char>(0xF7)); // global colour table of 256 entries, 8 bits a channel
    out.append('\0');                    // background colour index
    out.append('\0');                    // square pixels
    for (QRgb c : m_palette) {
        out.append(static_cast<char>(qRed(c)));
        out.append(static_cast<char>(qGreen(c)));
        out.append(static_cast<char>(qBlue(c)));
    }
    // application extension: loop forever
    out.append("\x21\xFF\x0B", 3);
    out.append("NETSCAPE2.0");
    out.append("\x03\x01\x00\x00\x00", 5);
    return out;
}

QByteArray GifEncoder::frame(const QImage& image, int delayCentiseconds) const {
    const QImage rgb = image.convertToFormat(QImage::Format_RGB32);
    const int w = m_size.width(), h = m_size.height();
    std::vector<unsigned char> indices(static_cast<size_t>(w) * static_cast<size_t>(h), 0);
    for (int y = 0; y < std::min(h, rgb.height()); ++y) {
        const auto* line = reinterpret_cast<const QRgb*>(rgb.constScanLine(y));
        for (int x = 0; x < std::min(w, rgb.width()); ++x) {
            indices[static_cast<size_t>(y) * static_cast<size_t>(w) + static_cast<size_t>(x)] =
                static_cast<unsigned char>(paletteIndex(line[x]));
        }
    }
    QByteArray out("\x21\xF9\x04\x04", 4); // graphic control extension: do not dispose
    putWord(out, std::clamp(delayCentiseconds, 0, 65535));
    out.append("\x00\x00", 2);            // no transparent colour, end of the extension
    out.append('\x2C');                   // image descriptor at (0, 0), no local colour table
    putWord(out, 0);
    putWord(out, 0);
    putWord(out, w);
    putWord(out, h);
    out.append('\0');
    out.append('\x08'); // LZW minimum code size
    out.append(compress(indices));
    out.append('\0');   // end of the image data
    return out;
}

QByteArray GifEncoder::compress(const std::vector<unsigned char>& indices) {
    constexpr int clearCode = 256, endCode = 257, maxCode = 4096;
    QByteArray bytes;
    std::uint32_t bits = 0;
    int bitCount = 0, codeSize = 9;
    const auto emit = [&](int code) {
        bits |= static_cast<std::uint32_t>(code) << bitCount;
        bitCount += codeSize;
        while (bitCount >= 8) {
            bytes.append(static_cast<char>(bits & 0xFF));
            bits >>= 8;
            bitCount -= 8;
        }
    };
    // table of the codes of (prefix code, next index) strings; -1 = not in the table
    std::vector<std::int16_t> table(static_cast<size_t>(maxCode) * 256, -1);
    int next = endCode + 1;
    emit(clearCode);
    if (!indices.empty()) {
        int prefix = indices[0];
        for (size_t i = 1; i < indices.size(); ++i) {
            const size_t key = static_cast<size_t>(prefix) * 256 + indices[i];
            if (table[key] >= 0) {
                prefix = table[key];
                continue;
            }
            emit(prefix);
            table[key] = static_cast<std::int16_t>(next++);
            if (next > (1 << codeSize) && codeSize < 12) {
                ++codeSize;
            }
            if (next == maxCode) { // the table is full: start again
                emit(clearCode);
                std::fill(table.begin(), table.end(), -1);
                next = endCode + 1;
                codeSize = 9;
            }
            prefix = indices[i];
        }
        emit(prefix);
    }
    emit(endCode);
    if (bitCount > 0) {
        bytes.append(static_cast<char>(bits & 0xFF));
    }
    QByteArray out;
    for (qsizetype at = 0; at < bytes.size(); at += 255) {
        const qsizetype n = std::min<qsizetype>(255, bytes.size() - at);
        out.append(static_cast<char>(n));
        out.append(bytes.constData() + at, n);
    }
    return out;
}

} // namespace catenary::ui
