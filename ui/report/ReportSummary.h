#pragma once
// What the report says first: what was assessed (model, line, train speed, pantographs, analysis
// section), the verdict against the accepted ranges or what was not assessed and why, in words
// for a client; and the assessment section with its table. Used by ReportWriter.

#include "post/Assessment.h"

#include <QString>
#include <optional>
#include <string>

namespace catenary {
struct JobResult;
struct Model;
} // namespace catenary

namespace catenary::ui {
struct ReportOptions;
}

namespace catenary::ui::report {

struct AssessmentOutcome {
    std::optional<post::Assessment> assessment;
    QString ranges;      // the ranges' name, e.g. "EN 50318:2002 reference results (accepted ranges)"
    QString source;      // the ranges file's name (without its folder); empty for the bundled ranges
    QString signal;      // what the ranges apply to
    QString notAssessed; // what was not assessed and why; empty when assessed
};
AssessmentOutcome assessForReport(const Model& model, const JobResult& result, const ReportOptions& options);

// "Standard deviation σ [N]": the assessed quantities, with the symbols of the whole report.
QString quantityName(const std::string& quantity);

// "1 section, 10 spans, 650.0 m of line (x = 0.0 to 650.0 m)".
QString lineExtent(const Model& model);

// The verdict of the line against design criteria, for page 1.
struct DesignVerdict {
    QString criteria; // the criteria's name
    QString text;     // the verdict in words
    bool failed = false;
};

// The summary of page 1 (a heading and a table); `modelFile` without its folder. With a design
// verdict that comes first, and the accepted ranges are named for what they are: a check of the
// simulation (EN 50318), not of the line.
QString summaryHtml(const Model& model, const JobResult& result, const AssessmentOutcome& outcome,
                    const QString& modelFile, const std::optional<DesignVerdict>& design = std::nullopt);
// The assessment section: the ranges, the table of every assessed quantity, the verdict.
QString assessmentHtml(const AssessmentOutcome& outcome, int& tables);

} // namespace catenary::ui::report
