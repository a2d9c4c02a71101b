#pragma once
// The figures of the PDF report (the result charts, drawn as vectors, and the pictures of the
// views), their captions and notes, and the pages they are painted on with the text (ReportLayout).
// Used by ReportWriter.

#include "ChartView.h"

#include <QImage>
#include <QString>
#include <memory>
#include <vector>

class QPdfWriter;
class QTextDocument;

namespace catenary {
struct JobResult;
struct Model;
} // namespace catenary

namespace catenary::ui {

struct ReportOptions;

namespace report {

struct Figure {
    std::unique_ptr<ChartView> chart; // a result chart, drawn as vectors; or
    QImage image;                     // a picture (the 3D view)
    QString caption;                  // without "Figure N:"
    QString note;                     // printed under the caption, off the data (statistics)
    QSize layoutSize; // of the chart, in pixels of its screen: its text prints at its point size
};

// The figures of the report in order: the result charts with data, then the 3D view (when a
// picture is given), then the elevation view (when given).
std::vector<Figure> reportFigures(const Model& model, const JobResult& result, const ReportOptions& options);

// The HTML of the figures: each one's slot (ReportLayout's figureSlot, left out without
// `withSlots`), then "Figure N: caption" and its note.
QString figuresHtml(const std::vector<Figure>& figures, bool withSlots);

// Lays out `document` (the report's HTML with the figure slots) for the pages of `writer` (A4)
// and paints every page with `header` at the top.
void paintReport(QPdfWriter& writer, QTextDocument& document, std::vector<Figure>& figures,
                 const QString& header);

} // namespace report
} // namespace catenary::ui
