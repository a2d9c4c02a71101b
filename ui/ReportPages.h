#pragma once
// The pages of the PDF report: the text laid out page by page, the figures drawn onto their own
// pages with the PDF painter (charts as vectors, the 3D picture as its bitmap), each with
// "Figure N: caption", a header and "page N of M" on every page. Used by ReportWriter.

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
};

// The figures of the report in order: the result charts with data, then the 3D view (when a
// picture is given), then the elevation view (when given).
std::vector<Figure> reportFigures(const Model& model, const JobResult& result, const ReportOptions& options);

// Lays out `body` and `tail` for the pages of `writer` (A4, margins drawn here) and paints
// body pages, figure pages and tail pages with `header` at the top of each page.
void paintReport(QPdfWriter& writer, QTextDocument& body, std::vector<Figure>& figures, QTextDocument& tail,
                 const QString& header);

} // namespace report
} // namespace catenary::ui
