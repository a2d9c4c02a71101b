#pragma once
// Which case of a ranges file a run is assessed against, and the values assessed: the one home
// of these rules for the command line (validate, report) and the desktop application.

#include "post/Assessment.h"
#include "post/ContactAnalysis.h"

#include <string>
#include <utility>
#include <vector>

namespace catenary {
struct Model;
}

namespace catenary::post {

struct CaseChoice {
    std::string name;         // the case, empty when there is none
    bool unknownCase = false; // a case was asked for that the ranges do not have
    double speedKmh = 0.0;    // the train speed a case was looked for
};

// `caseName` if not empty (unknownCase when the ranges lack it), else the case matching the
// train speed (caseForSpeed).
CaseChoice chooseCase(const RangeSpec& ranges, const Model& model, const std::string& caseName);

// The assessed values of every pantograph of a contact analysis, uplift in mm.
std::vector<std::pair<std::string, AssessedValues>> assessedValues(const ContactAnalysis& contact);

} // namespace catenary::post
