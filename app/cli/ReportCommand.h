#pragma once
// `catenary-cli report`: runs a model and writes the PDF report of the desktop application
// (built only with the GUI, CATENARY_HAVE_REPORT).

#include <string>

namespace catenary::cli {

struct ReportCommandOptions {
    std::string model;
    std::string out;      // PDF file
    std::string ranges;   // ranges file; empty = the bundled EN 50318:2002 ranges
    std::string caseName; // empty = from the train speed
    bool staticOnly = false;
    bool quiet = false;
};

// Exit code 0 when the report was written, 1 on error.
int reportCommand(const ReportCommandOptions& options, int argc, char** argv);

} // namespace catenary::cli
