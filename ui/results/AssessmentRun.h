#pragma once
// The assessment of a run for the desktop application, the report and the CLI's report
// command: the ranges (bundled in the resources or from a file) and the reasons, in the user's
// language, why a run cannot be assessed. The rules themselves are in post/AssessmentCase.h.

#include "post/Assessment.h"

#include <QString>

#include <optional>
#include <string>

namespace catenary {
struct JobResult;
struct Model;
}

namespace catenary::ui {

// The bundled EN 50318:2002 ranges (from the application's resources).
post::RangeSpec bundledRanges();
// Loads a ranges file; an empty path gives the bundled ranges. Throws catenary::Error.
post::RangeSpec loadRangesFile(const QString& path);
// The case for the run: `caseName` if not empty, else the one matching the train speed.
// Empty when there is none (the reason in `why`).
std::string chooseCase(const post::RangeSpec& ranges, const Model& model, const std::string& caseName,
                       QString* why = nullptr);
// Assesses a run with pantographs; nullopt (the reason in `why`) when there is no contact
// analysis or no case.
std::optional<post::Assessment> assessRun(const post::RangeSpec& ranges, const Model& model,
                                          const JobResult& result, const std::string& caseName,
                                          QString* why = nullptr);
// Display text of an assessed value and of its range.
QString formatAssessedValue(const post::AssessmentRow& row);
QString formatRange(const post::AssessmentRow& row);

} // namespace catenary::ui
