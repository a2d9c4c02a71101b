#pragma once
// The PDF report of a run (A4): title, model summary, static results, run summary, the
// assessment against accepted ranges when there is a train, the result charts (rendered off
// screen) and a picture of the 3D view when one is available. Needs a QApplication (widgets are
// used to render the charts) but no window: the command line's `report` uses it too.

#include <QImage>
#include <QString>

#include <memory>

class QTextDocument;

namespace catenary {
struct JobResult;
struct Model;
}

namespace catenary::ui {

struct ReportOptions {
    QString modelFile;  // shown in the report (may be empty)
    QString rangesFile; // empty: the bundled EN 50318:2002 ranges
    QString caseName;   // empty: the case from the train speed
    QImage view3D;      // picture of the 3D view; null: left out with `view3DNote`
    QString view3DNote;
};

// Writes the report; false with the reason in `error` when the file cannot be written.
bool writeReport(const QString& pdfFile, const Model& model, const JobResult& result, const ReportOptions& options,
                 QString* error = nullptr);

// The report as HTML with its images registered in `document` (for the PDF and for tests).
void buildReportDocument(QTextDocument& document, const Model& model, const JobResult& result,
                         const ReportOptions& options);

// True when OpenGL windows can be shown (a display, not the offscreen platform).
bool canRender3D();
// Renders the 3D view of the result in a window of `size` (needs canRender3D()); a null image when
// it cannot.
QImage render3DPicture(const Model& model, std::shared_ptr<const JobResult> result, const QSize& size);

} // namespace catenary::ui
