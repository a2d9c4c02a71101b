#pragma once
// PNG files written in one step (util/AtomicFile): a reader never sees half an image.

#include <QImage>
#include <QString>

namespace catenary::ui {

// False when the image is null or the file cannot be written.
bool writePngFile(const QImage& image, const QString& file);

} // namespace catenary::ui
