#include "ImageFile.h"

#include "util/AtomicFile.h"

#include <QBuffer>
#include <QByteArray>
#include <QFile>

#include <exception>
#include <string_view>

namespace catenary::ui {

bool writePngFile(const QImage& image, const QString& file, QString* error) {
    QByteArray data;
    QBuffer buffer(&data);
    if (!buffer.open(QIODevice::WriteOnly) || !image.save(&buffer, "PNG")) {
        if (error != nullptr) {
            *error = QStringLiteral("cannot write %1: the picture cannot be encoded").arg(file);
        }
        return false;
    }
    try {
        writeFileAtomically(QFile::encodeName(file).toStdString(), std::string_view(data.constData(), data.size()));
    } catch (const std::exception& e) {
        if (error != nullptr) {
            *error = QString::fromUtf8(e.what());
        }
        return false;
    }
    return true;
}

} // namespace catenary::ui
