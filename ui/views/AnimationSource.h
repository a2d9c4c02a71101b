#pragma once
// A view that can be saved as an animation: a number of frames, the time of each frame and a
// picture of any frame at any size, drawn off screen (the view on the screen keeps its frame).

#include <QImage>
#include <QSize>

namespace catenary::ui {

class AnimationSource {
public:
    virtual ~AnimationSource() = default;
    virtual int frameCount() const = 0;
    virtual double frameTime(int frame) const = 0; // s
    virtual QImage renderFrame(int frame, const QSize& size) = 0;
};

} // namespace catenary::ui
