#pragma once
// `catenary-cli report`: runs a model and writes the PDF report of the desktop application
// (built only with the GUI, CATENARY_HAVE_REPORT).

#include <optional>
#include <string>

namespace catenary::cli {

struct ReportCommandOptions {
    std::string model;
    std::string out;      // PDF file
    std::string ranges;   // ranges file; empty = the bundled EN 50318:2002 ranges
    std::string caseName; // empty = from the train speed
    bool staticOnly = false;
    bool quiet = false;
    // The design criteria section (as `assess`): a criteria file or bundled name; empty = none.
    std::string criteria;
    std::string supply = "ac";
    std::string variant;
    std::optional<double> upliftAllowance; // m
    bool upliftLimited = false;
};

// Exit code 0 when the report was written, 1 on error.
int reportCommand(const ReportCommandOptions& options, int argc, char** argv);

} // namespace catenary::cli
