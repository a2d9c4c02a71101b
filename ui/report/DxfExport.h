#pragma once
// A DXF drawing of the line (dxflib): side view with the wire heights along the line, the
// droppers and the support masts; plan view with the stagger of the contact wires; and the
// dropper schedule (span, position, cut length, force) as text; a title block with the model's
// "project" (project, line, revision, author, date), model name, units and scales on layer TITLE.
// The drawing units are metres (header $INSUNITS = 6). Heights and lateral offsets are
// drawn exaggerated (the scales are written on the drawing); lengths along the track are true.

#include <QString>

namespace catenary {
struct JobResult;
struct Model;
}

namespace catenary::ui {

struct DxfOptions {
    double verticalScale = 10.0; // drawing units per m of height (side view)
    double lateralScale = 10.0;  // drawing units per m of lateral offset (plan view)
};

struct DxfSummary {
    int polylines = 0;
    int lines = 0;
    int texts = 0;
};

// Writes the drawing of the static state of `result`, or of the design geometry when `result` is
// null (then the schedule has no forces). False with the reason in `error` on failure.
bool writeDxf(const QString& file, const Model& model, const JobResult* result, const DxfOptions& options = {},
              DxfSummary* summary = nullptr, QString* error = nullptr);

} // namespace catenary::ui
