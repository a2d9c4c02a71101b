#pragma once
// The 3D view and, below it, the elevation view with their animation controls: play/pause,
// speed, one time slider for both, displacement exaggeration (both views), colour by
// displacement, axis scales, follow the leading pantograph, reset view, PNG export.

#include <QWidget>

class QCheckBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSlider;
class QSplitter;
class QTimer;
class QVBoxLayout;

namespace catenary::ui {

class ElevationView;
class LineView3D;
class ModelDocument;

class ViewPanel : public QWidget {
    Q_OBJECT
public:
    explicit ViewPanel(ModelDocument* document, QWidget* parent = nullptr);

    LineView3D* view() const { return m_view; }
    ElevationView* elevation() const { return m_elevation; }
    QSlider* timeSlider() const { return m_slider; }
    // Moves the time slider to `frame` (both views follow, frameShown is emitted).
    void setFrame(int frame);
    // Gives the elevation view most of the height (--tab elevation) or shares it with the 3D view.
    void setElevationLarge(bool large);
    void play(bool on);
    bool isPlaying() const;
    void exportPng(); // asks for a file
    void setFollowLeadingPantograph(bool on);
    void showFrameAt(double fraction); // 0..1 of the animation

Q_SIGNALS:
    void frameShown(int frame, double time); // s; frame -1: the static state

private:
    void createControls(QVBoxLayout* layout);
    void connectControls();
    void updateScene();
    void advance();
    void showFrame(int frame);

    ModelDocument* m_document;
    LineView3D* m_view = nullptr;
    ElevationView* m_elevation = nullptr;
    QSplitter* m_splitter = nullptr;
    QPushButton* m_play = nullptr;
    QSlider* m_slider = nullptr;
    QLabel* m_time = nullptr;
    QDoubleSpinBox* m_speed = nullptr;
    QDoubleSpinBox* m_exaggeration = nullptr;
    QDoubleSpinBox* m_lateral = nullptr;
    QDoubleSpinBox* m_vertical = nullptr;
    QCheckBox* m_colour = nullptr;
    QCheckBox* m_follow = nullptr;
    QTimer* m_timer = nullptr;
    double m_playTime = 0.0; // s, simulated time shown
    bool m_sceneDirty = true;
    bool m_followElevation = false; // the elevation follows once the check box was toggled
};

} // namespace catenary::ui
