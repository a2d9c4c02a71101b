#pragma once
// PNG files written in one step (util/AtomicFile): a reader never sees half an image.

#include <QImage>
#include <QString>

namespace catenary::ui {

// False when the image is null or the file cannot be written (`error`, when given, says why: a
// target that is not a regular file is refused, a symbolic link written through, util/AtomicFile).
bool writePngFile(const QImage& image, const QString& file, QString* error = nullptr);

} // namespace catenary::ui
