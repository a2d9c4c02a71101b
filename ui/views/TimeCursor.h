#pragma once
// One time for the 3D view, the elevation view and the contact-force chart: the frame the time
// slider shows puts a cursor on the contact-force chart at the leading pantograph's position, and
// a click on that chart moves the slider to the frame where the leading pantograph is there.

namespace catenary::ui {

class ModelDocument;
class ResultsPanel;
class ViewPanel;

void linkTimeCursor(ViewPanel* view, ResultsPanel* results, ModelDocument* document);

} // namespace catenary::ui
