#pragma once
// Helpers of the UI tests: waiting on signals, image checks, sample paths.

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QImage>
#include <QSet>
#include <QString>
#include <QTimer>

#include <functional>

namespace catenary::ui::test {

inline QString samplePath(const char* name) {
    return QStringLiteral(CATENARY_SOURCE_DIR "/samples/") + QString::fromLatin1(name);
}

// Processes events until `done` is true or `timeoutMs` has passed; true when done.
inline bool waitFor(const std::function<bool()>& done, int timeoutMs) {
    QElapsedTimer clock;
    clock.start();
    while (!done()) {
        if (clock.elapsed() > timeoutMs) {
            return false;
        }
        QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    }
    return true;
}

inline void settle(int ms = 50) {
    QEventLoop loop;
    QTimer::singleShot(ms, &loop, &QEventLoop::quit);
    loop.exec();
}

inline int distinctColours(const QImage& image, int limit = 1000) {
    QSet<QRgb> colours;
    const QImage rgb = image.convertToFormat(QImage::Format_RGB32);
    for (int y = 0; y < rgb.height(); y += 2) {
        for (int x = 0; x < rgb.width(); x += 2) {
            colours.insert(rgb.pixel(x, y));
            if (colours.size() >= limit) {
                return static_cast<int>(colours.size());
            }
        }
    }
    return static_cast<int>(colours.size());
}

} // namespace catenary::ui::test
