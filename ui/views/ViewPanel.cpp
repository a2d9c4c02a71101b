#include "ViewPanel.h"

#include "ElevationView.h"
#include "ImageFile.h"
#include "LineView3D.h"
#include "ModelDocument.h"
#include "PantographTrack.h"

#include "run/Job.h"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QSlider>
#include <QSplitter>
#include <QTimer>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace catenary::ui {

namespace {
constexpr int kTickMs = 33;
}

ViewPanel::ViewPanel(ModelDocument* document, QWidget* parent) : QWidget(parent), m_document(document) {
    setObjectName(QStringLiteral("viewPanel"));
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    m_view = new LineView3D;
    m_elevation = new ElevationView;
    m_splitter = new QSplitter(Qt::Vertical);
    m_splitter->setObjectName(QStringLiteral("viewSplitter"));
    m_splitter->addWidget(m_view);
    m_splitter->addWidget(m_elevation);
    m_splitter->setChildrenCollapsible(false);
    setElevationLarge(false);
    layout->addWidget(m_splitter, 1);

    createControls(layout);
    connectControls();
    m_view->setExaggeration(m_exaggeration->value());
    m_view->setAxisScales(m_lateral->value(), m_vertical->value());
    updateScene();
}

// The playback bar and two rows of view settings below the views.
void ViewPanel::createControls(QVBoxLayout* layout) {
    auto* bar = new QHBoxLayout;
    m_play = new QPushButton(tr("Play"));
    m_play->setObjectName(QStringLiteral("playButton"));
    m_play->setCheckable(true);
    m_slider = new QSlider(Qt::Horizontal);
    m_slider->setObjectName(QStringLiteral("timeSlider"));
    m_slider->setMinimumWidth(160);
    m_time = new QLabel(tr("static"));
    m_time->setMinimumWidth(90);
    m_speed = new QDoubleSpinBox;
    m_speed->setRange(0.01, 10.0);
    m_speed->setValue(0.25);
    m_speed->setSingleStep(0.05);
    m_speed->setSuffix(tr(" ×"));
    m_speed->setToolTip(tr("Playback speed relative to real time"));
    m_exaggeration = new QDoubleSpinBox;
    m_exaggeration->setObjectName(QStringLiteral("exaggeration"));
    m_exaggeration->setRange(0.0, 10000.0);
    m_exaggeration->setValue(1.0);
    m_exaggeration->setToolTip(tr("Factor of the displacements from the static state in the 3D and elevation "
                                  "views (set after a run so that the contact wire is never drawn above its "
                                  "messenger); the geometry itself keeps its proportions"));
    m_lateral = new QDoubleSpinBox;
    m_lateral->setRange(0.1, 1000.0);
    m_lateral->setValue(1.0);
    m_lateral->setToolTip(tr("Drawing scale of the lateral axis y (makes the stagger visible)"));
    m_vertical = new QDoubleSpinBox;
    m_vertical->setRange(0.1, 1000.0);
    m_vertical->setValue(8.0); // 150 m of track with a 1.2-1.8 m system height: wires apart by many pixels
    m_vertical->setToolTip(tr("Drawing scale of the vertical axis z in the 3D view (heights and displacements)"));
    m_colour = new QCheckBox(tr("Colour by uz"));
    m_colour->setChecked(true);
    m_follow = new QCheckBox(tr("Follow pantograph"));
    m_follow->setObjectName(QStringLiteral("followPantograph"));
    m_follow->setToolTip(tr("Keep the leading pantograph in the centre of the view"));
    auto* reset = new QPushButton(tr("Reset view"));
    reset->setToolTip(tr("About 150 m of track around the leading pantograph"));
    auto* whole = new QPushButton(tr("Whole line"));
    whole->setObjectName(QStringLiteral("wholeLine"));
    whole->setToolTip(tr("The whole line in the 3D view (Reset view returns to the pantograph)"));
    auto* png = new QPushButton(tr("PNG…"));
    bar->addWidget(m_play);
    bar->addWidget(m_slider, 1);
    bar->addWidget(m_time);
    bar->addWidget(new QLabel(tr("Speed")));
    bar->addWidget(m_speed);
    layout->addLayout(bar);
    // Two rows of view settings, so that the window fits 1024 px beside the model panel.
    bar = new QHBoxLayout;
    bar->addWidget(new QLabel(tr("Displacements ×")));
    bar->addWidget(m_exaggeration);
    bar->addWidget(new QLabel(tr("Scale y/z")));
    bar->addWidget(m_lateral);
    bar->addWidget(m_vertical);
    bar->addStretch();
    layout->addLayout(bar);
    bar = new QHBoxLayout;
    bar->addWidget(m_colour);
    bar->addWidget(m_follow);
    bar->addWidget(reset);
    bar->addWidget(whole);
    bar->addWidget(png);
    bar->addStretch();
    layout->addLayout(bar);

    connect(reset, &QPushButton::clicked, m_view, &LineView3D::resetView);
    connect(whole, &QPushButton::clicked, m_view, &LineView3D::showWholeLine);
    connect(png, &QPushButton::clicked, this, &ViewPanel::exportPng);
}

// Playback, the view settings, a click in the elevation, and the document's changes.
void ViewPanel::connectControls() {
    m_timer = new QTimer(this);
    m_timer->setInterval(kTickMs);
    connect(m_timer, &QTimer::timeout, this, &ViewPanel::advance);
    connect(m_play, &QPushButton::toggled, this, &ViewPanel::play);
    connect(m_slider, &QSlider::valueChanged, this, [this](int value) {
        m_playTime = m_view->frameTime(value);
        showFrame(value);
    });
    connect(m_exaggeration, &QDoubleSpinBox::valueChanged, m_view, &LineView3D::setExaggeration);
    connect(m_exaggeration, &QDoubleSpinBox::valueChanged, m_elevation, &ElevationView::setExaggeration);
    connect(m_elevation, &ElevationView::positionClicked, this, [this](double x) {
        const auto result = m_document->results();
        if (result && result->dynamics) {
            const int frame = frameAtLeadingPosition(*result->dynamics, x);
            if (frame >= 0) {
                setFrame(frame);
            }
        }
    });
    connect(m_colour, &QCheckBox::toggled, m_view, &LineView3D::setColourByDisplacement);
    auto scales = [this] { m_view->setAxisScales(m_lateral->value(), m_vertical->value()); };
    connect(m_lateral, &QDoubleSpinBox::valueChanged, this, scales);
    connect(m_vertical, &QDoubleSpinBox::valueChanged, this, scales);
    connect(m_follow, &QCheckBox::toggled, m_view, &LineView3D::setFollowLeadingPantograph);
    connect(m_follow, &QCheckBox::toggled, m_elevation, [this](bool on) {
        m_followElevation = on;
        m_elevation->setFollowPantograph(on);
    });
    connect(m_document, &ModelDocument::resultsChanged, this, &ViewPanel::updateScene);
    connect(m_document, &ModelDocument::modelChanged, this, [this] {
        if (!m_document->results()) {
            updateScene();
        }
    });
}

void ViewPanel::updateScene() {
    play(false);
    m_view->setScene(m_document->model(), m_document->results());
    m_elevation->setScene(m_document->model(), m_document->results());
    {
        // follow the leading pantograph by default when the run has one
        const QSignalBlocker blocker(m_follow);
        m_follow->setChecked(m_view->pantographCount() > 0);
    }
    m_view->setFollowLeadingPantograph(m_follow->isChecked());
    m_elevation->setFollowPantograph(m_followElevation); // the elevation's own default: the whole line
    m_exaggeration->setValue(m_elevation->exaggeration()); // the default of the run (both views)
    const int frames = m_view->frameCount();
    // after a run: the frame of the largest uplift in the analysis section, what one looks for first
    const int shown = frames > 0 ? std::max(0, m_elevation->largestUpliftFrame()) : -1;
    {
        const QSignalBlocker blocker(m_slider);
        m_slider->setRange(0, std::max(0, frames - 1));
        m_slider->setValue(std::max(0, shown));
    }
    m_slider->setEnabled(frames > 0);
    m_follow->setEnabled(m_view->pantographCount() > 0);
    m_play->setEnabled(frames > 0);
    if (shown >= 0) {
        m_playTime = m_view->frameTime(shown);
        showFrame(shown);
    } else {
        m_playTime = 0.0;
        m_time->setText(tr("static"));
        Q_EMIT frameShown(-1, 0.0);
    }
}

void ViewPanel::setFrame(int frame) {
    if (m_slider->value() == frame) {
        showFrame(frame);
    } else {
        m_slider->setValue(frame);
    }
}

void ViewPanel::setElevationLarge(bool large) {
    const int total = std::max(500, m_splitter->height());
    m_splitter->setSizes(large ? QList<int>{total / 4, total - total / 4} : QList<int>{3 * total / 5, total - 3 * total / 5});
    m_splitter->setStretchFactor(0, large ? 1 : 3);
    m_splitter->setStretchFactor(1, large ? 3 : 2);
}

void ViewPanel::play(bool on) {
    if (on && m_view->frameCount() == 0) {
        on = false;
    }
    {
        const QSignalBlocker blocker(m_play);
        m_play->setChecked(on);
    }
    m_play->setText(on ? tr("Pause") : tr("Play"));
    if (on) {
        if (m_slider->value() >= m_slider->maximum()) {
            m_playTime = 0.0; // start over
        }
        m_timer->start();
    } else {
        m_timer->stop();
    }
}

bool ViewPanel::isPlaying() const { return m_timer->isActive(); }

void ViewPanel::advance() {
    const int frames = m_view->frameCount();
    if (frames == 0) {
        play(false);
        return;
    }
    m_playTime += m_speed->value() * kTickMs / 1000.0;
    int frame = m_slider->value();
    while (frame + 1 < frames && m_view->frameTime(frame + 1) <= m_playTime) {
        ++frame;
    }
    {
        const QSignalBlocker blocker(m_slider);
        m_slider->setValue(frame);
    }
    showFrame(frame);
    if (frame + 1 >= frames) {
        play(false);
    }
}

void ViewPanel::showFrame(int frame) {
    m_view->setFrame(frame);
    m_elevation->setFrame(frame);
    m_time->setText(tr("t = %1 s").arg(m_view->frameTime(frame), 0, 'f', 3));
    Q_EMIT frameShown(frame, m_view->frameTime(frame));
}

void ViewPanel::setFollowLeadingPantograph(bool on) { m_follow->setChecked(on); }

void ViewPanel::showFrameAt(double fraction) {
    const int frames = m_view->frameCount();
    if (frames > 0) {
        m_slider->setValue(static_cast<int>(std::lround(std::clamp(fraction, 0.0, 1.0) * (frames - 1))));
    }
}

void ViewPanel::exportPng() {
    const QString file = QFileDialog::getSaveFileName(this, tr("Export 3D view"), QString(), tr("PNG images (*.png)"));
    if (!file.isEmpty() && !writePngFile(m_view->renderImage(), file)) {
        QMessageBox::warning(this, tr("Export 3D view"), tr("Could not write %1.").arg(file));
    }
}

} // namespace catenary::ui
