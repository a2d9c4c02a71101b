// MainWindow: File > Export animation… and its unattended form (catenary-studio --animation), of
// the 3D view or the elevation.
#include "AnimationExportDialog.h"
#include "ElevationView.h"
#include "LineView3D.h"
#include "MainWindow.h"
#include "ViewPanel.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QStatusBar>
#include <QTabWidget>

namespace catenary::ui {

AnimationExportResult MainWindow::exportAnimation(const QString& path, const QSize& size, bool progress,
                                                  AnimationView which) {
    LineView3D* view = m_view->view();
    ElevationView* elevation = m_view->elevation();
    AnimationSource& source = which == AnimationView::Elevation ? static_cast<AnimationSource&>(*elevation)
                                                                : static_cast<AnimationSource&>(*view);
    AnimationExportResult result;
    AnimationFormat format = AnimationFormat::Gif;
    if (!animationFormatFor(path, format)) {
        result.error = unsupportedAnimationFormatMessage(path);
    } else if (source.frameCount() <= 0) {
        result.error = tr("There are no animation frames: make a dynamic run first.");
    } else {
        if (which == AnimationView::View3D && !view->isValid()) {
            // the view draws only once it has been shown: bring the 3D tab forward for a moment
            m_tabs->setCurrentWidget(m_view);
            QElapsedTimer clock;
            clock.start();
            while (!view->isValid() && clock.elapsed() < 3000) {
                QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
            }
        }
        QWidget* shown = which == AnimationView::Elevation ? static_cast<QWidget*>(elevation) : view;
        const QSize frameSize = size.isEmpty() ? (QSizeF(shown->size()) * shown->devicePixelRatioF()).toSize() : size;
        result = progress ? exportAnimationWithProgress(this, source, path, frameSize)
                          : catenary::ui::exportAnimation(source, path, frameSize);
    }
    if (result.status == AnimationExportResult::Failed) {
        reportError(tr("Cannot export the animation"), result.error);
    } else if (result.status == AnimationExportResult::Cancelled) {
        statusBar()->showMessage(tr("Animation export cancelled: no file written."), 8000);
    } else {
        statusBar()->showMessage(tr("Animation written to %1 (%2 frames of %3x%4 in %5 s, %6 frames/s)")
                                     .arg(path)
                                     .arg(result.frames)
                                     .arg(result.size.width())
                                     .arg(result.size.height())
                                     .arg(result.seconds, 0, 'f', 1)
                                     .arg(result.frames / std::max(result.seconds, 1e-3), 0, 'f', 1),
                                 10000);
    }
    return result;
}

void MainWindow::exportAnimationInteractive() {
    LineView3D* view = m_view->view();
    if (view->frameCount() <= 0) {
        reportError(tr("Cannot export the animation"), tr("There are no animation frames: make a dynamic run first."));
        return;
    }
    QString path;
    QSize size;
    AnimationView which = AnimationView::View3D;
    const QSize viewSize = (QSizeF(view->size()) * view->devicePixelRatioF()).toSize();
    if (askAnimationExport(this, *view, viewSize, path, size, which)) {
        exportAnimation(path, size, true, which);
    }
}

} // namespace catenary::ui
