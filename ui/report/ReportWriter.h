#pragma once
// The PDF report of a run (A4), a document for a client: on page 1 the title, the title block (the
// model's "project", when it has one) and the summary of what was assessed with the verdict (or
// what was not assessed and why); the model's description in full; the model's tables (sections,
// wires, dropper patterns, supports, pantograph models and stages, train, settings), the static
// results, the run summary and contact-force statistics, the assessment against accepted ranges
// when there is a train, the warnings; then the figures in the text flow with "Figure N:
// caption": the result charts drawn as vectors into the PDF, the 3D view at the largest uplift of
// the contact wire when a picture is available. Tables are numbered "Table N:". No local folder is
// printed (file names only). Needs a QApplication (widgets are used to render the charts) but no
// window: the command line's `report` uses it too.

#include "post/DesignCriteria.h"

#include <QImage>
#include <QString>

#include <memory>
#include <optional>

class QTextDocument;

namespace catenary {
struct JobResult;
struct Model;
}

namespace catenary::ui {

struct ReportOptions {
    QString modelFile;  // its name (without the folder) is shown in the report; may be empty
    QString rangesFile; // empty: the bundled EN 50318:2002 ranges
    QString caseName;   // empty: the case from the train speed
    QImage view3D;      // picture of the 3D view at maxUpliftFrame(); null: no such figure
    QString view3DNote; // why there is no picture, for the caller's messages (not printed: the client
                        // has no use for it)
    QImage elevation;         // picture of the elevation view; null: no such figure
    QString elevationCaption; // its caption (without "Figure N:")
    // The line judged against design criteria (post/DesignCriteria); none: no such section.
    std::optional<post::DesignAssessment> design;
};

// The animation frame where the contact wire is lifted most from its static state, within the
// analysis section of the contact analysis when there is one (the whole line otherwise).
struct UpliftFrame {
    int frame = -1;     // -1: the result has no frames
    double time = 0.0;  // s
    double uplift = 0.0; // m, the largest upward displacement of a contact-wire node in that frame
    double x = 0.0;     // m, where along the track
};
UpliftFrame maxUpliftFrame(const JobResult& result);

// Writes the report; false with the reason in `error` when the file cannot be written.
bool writeReport(const QString& pdfFile, const Model& model, const JobResult& result, const ReportOptions& options,
                 QString* error = nullptr);

// The text of the report (for tests): everything but the figures themselves (their captions are there).
void buildReportDocument(QTextDocument& document, const Model& model, const JobResult& result,
                         const ReportOptions& options);

// True when OpenGL windows can be shown (a display, not the offscreen platform).
bool canRender3D();
// Renders the 3D view of the result at maxUpliftFrame() (the static state without frames) in a window
// of `size` (needs canRender3D()); a null image when it cannot.
QImage render3DPicture(const Model& model, std::shared_ptr<const JobResult> result, const QSize& size);

} // namespace catenary::ui
