#include "AnimationExportDialog.h"

#include "AnimationSource.h"

#include <QApplication>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QLabel>
#include <QProgressDialog>
#include <QSpinBox>
#include <QVBoxLayout>

namespace catenary::ui {

AnimationSizeDialog::AnimationSizeDialog(const QSize& initial, int frames, double framesPerSecond, QWidget* parent)
    : QDialog(parent) {
    setWindowTitle(tr("Animation size"));
    setObjectName(QStringLiteral("animationSizeDialog"));
    auto* layout = new QVBoxLayout(this);
    auto* form = new QFormLayout;
    m_width = new QSpinBox;
    m_height = new QSpinBox;
    m_width->setObjectName(QStringLiteral("animationWidth"));
    m_height->setObjectName(QStringLiteral("animationHeight"));
    for (QSpinBox* box : {m_width, m_height}) {
        box->setRange(16, 8192);
        box->setSuffix(tr(" px"));
    }
    m_width->setValue(initial.width());
    m_height->setValue(initial.height());
    m_view = new QComboBox;
    m_view->setObjectName(QStringLiteral("animationView"));
    m_view->addItem(tr("3D view"));
    m_view->addItem(tr("Elevation (uplift)"));
    m_view->setToolTip(tr("The view drawn on the frames; both write the time and the leading pantograph's "
                          "position and span on every frame"));
    form->addRow(tr("View"), m_view);
    form->addRow(tr("Width"), m_width);
    form->addRow(tr("Height"), m_height);
    layout->addLayout(form);
    layout->addWidget(new QLabel(tr("%1 frames at %2 frames/s (videos take even sizes)")
                                     .arg(frames)
                                     .arg(framesPerSecond, 0, 'g', 4)));
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    layout->addWidget(buttons);
}

QSize AnimationSizeDialog::frameSize() const { return {m_width->value(), m_height->value()}; }

AnimationView AnimationSizeDialog::view() const {
    return m_view->currentIndex() == 1 ? AnimationView::Elevation : AnimationView::View3D;
}

bool askAnimationExport(QWidget* parent, AnimationSource& source, const QSize& viewSize, QString& path,
                        QSize& size, AnimationView& view) {
    const QString filters = QObject::tr("Animated GIF (*.gif);;MP4 video, H.264 (*.mp4);;WebM video, VP9 (*.webm);;"
                                        "Ogg Theora video (*.ogv)");
    path = QFileDialog::getSaveFileName(parent, QObject::tr("Export animation"), QString(), filters);
    if (path.isEmpty()) {
        return false;
    }
    if (QFileInfo(path).suffix().isEmpty()) {
        path += QStringLiteral(".gif");
    }
    AnimationSizeDialog dialog(viewSize, source.frameCount(), animationFrameRate(source), parent);
    if (dialog.exec() != QDialog::Accepted) {
        return false;
    }
    size = dialog.frameSize();
    view = dialog.view();
    return true;
}

AnimationExportResult exportAnimationWithProgress(QWidget* parent, AnimationSource& source, const QString& path,
                                                  const QSize& size) {
    QProgressDialog progress(QObject::tr("Writing %1…").arg(QFileInfo(path).fileName()), QObject::tr("Cancel"), 0,
                             source.frameCount(), parent);
    progress.setObjectName(QStringLiteral("animationProgress"));
    progress.setWindowTitle(QObject::tr("Export animation"));
    progress.setWindowModality(Qt::WindowModal);
    progress.setMinimumDuration(0);
    progress.setValue(0);
    return exportAnimation(source, path, size, [&progress](int done, int total) {
        progress.setLabelText(QObject::tr("Frame %1 of %2").arg(done).arg(total));
        progress.setValue(done);
        QApplication::processEvents();
        return !progress.wasCanceled();
    });
}

} // namespace catenary::ui
