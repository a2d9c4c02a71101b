#pragma once
// Where the pantographs of a run are at a time, and the reverse: the animation frame at which the
// leading pantograph passes a position. Shared by the 3D view's slider, the elevation view and
// the cursor of the contact-force chart, so that all three show the same instant.

#include <vector>

namespace catenary {
struct DynamicResult;
struct JobResult;
}

namespace catenary::ui {

struct PantographAt {
    double x = 0.0;     // m, position along the track
    double headZ = 0.0; // m, absolute head height
    double force = 0.0; // N, total contact force (0: no contact)
};

// Index of the leading pantograph (the largest position at the start), -1 when the run has none.
int leadingPantograph(const DynamicResult& d);
// Pantograph `index` at time `t` (s), linear between time steps, clamped to the run.
PantographAt pantographAt(const DynamicResult& d, int index, double t);
// The frame (index into frameTimes) at which the leading pantograph is nearest to `x` (m);
// -1 without frames or pantographs.
int frameAtLeadingPosition(const DynamicResult& d, double x);

} // namespace catenary::ui
