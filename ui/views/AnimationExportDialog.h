#pragma once
// File > Export animation… : the file and frame-size questions and the export with a progress
// dialog that can cancel it (a cancelled export leaves no file).

#include "AnimationExport.h"

#include <QDialog>

class QComboBox;
class QLabel;
class QSpinBox;

namespace catenary::ui {

class AnimationSource;

// The view (3D or elevation), width and height of the frames, starting from the view's size, with
// a line on the frames.
class AnimationSizeDialog : public QDialog {
    Q_OBJECT
public:
    AnimationSizeDialog(const QSize& initial, int frames, double framesPerSecond, QWidget* parent = nullptr);
    QSize frameSize() const;
    AnimationView view() const;

private:
    QComboBox* m_view = nullptr;
    QSpinBox* m_width = nullptr;
    QSpinBox* m_height = nullptr;
};

// Asks for the file (the extension chooses the format; none given: .gif), the view and the frame
// size; false when the user cancelled either question.
bool askAnimationExport(QWidget* parent, AnimationSource& source, const QSize& viewSize, QString& path,
                        QSize& size, AnimationView& view);

// Exports with a modal progress dialog; its Cancel button stops the export.
AnimationExportResult exportAnimationWithProgress(QWidget* parent, AnimationSource& source, const QString& path,
                                                  const QSize& size);

} // namespace catenary::ui
