#pragma once
// The line that says which instant a picture of the run shows: the time and where the leading
// pantograph is (m along the track and the span, counted from 1 over the sections as the views
// number them). Written on the elevation, on the 3D view and on every exported animation frame.

#include <QString>

namespace catenary {
struct JobResult;
struct Mesh;
}

namespace catenary::ui {

// The span (1-based, in the order of Mesh::sectionSupportX) that holds x (m); 0 off the line.
int spanNumberAt(const Mesh& mesh, double x);
// "t = 0.512 s   leading pantograph at x = 234.5 m, span 5" for frame `frame` of the run's
// animation (without pantographs only the time); empty for the static state or no frame.
QString frameCaption(const JobResult& result, int frame);

} // namespace catenary::ui
