#include "post/AssessmentCase.h"

#include "model/Model.h"
#include "util/Units.h"

namespace catenary::post {

CaseChoice chooseCase(const RangeSpec& ranges, const Model& model, const std::string& caseName) {
    CaseChoice choice;
    choice.speedKmh = kmPerHourFromMetresPerSecond(model.train.speed);
    if (!caseName.empty()) {
        choice.unknownCase = !ranges.cases.contains(caseName);
        if (!choice.unknownCase) {
            choice.name = caseName;
        }
        return choice;
    }
    choice.name = caseForSpeed(ranges, choice.speedKmh).value_or(std::string());
    return choice;
}

std::vector<std::pair<std::string, AssessedValues>> assessedValues(const ContactAnalysis& contact) {
    std::vector<std::pair<std::string, AssessedValues>> values;
    for (const PantographAnalysis& p : contact.pantographs) {
        values.emplace_back(p.name, assessedValues(p.statistics, 1000.0 * contact.maxUpliftAtSupports));
    }
    return values;
}

} // namespace catenary::post
