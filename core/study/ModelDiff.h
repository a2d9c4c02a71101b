#pragma once
// What differs between the models of runs being compared: every key of the canonical model JSON
// (serializeModel) whose value is not the same in all of them, with a readable label, its unit
// and each model's value. The comparison names its runs and lists their changed inputs from it.

#include <string>
#include <vector>

namespace catenary::study {

struct InputDifference {
    std::string pointer;             // JSON pointer: "/train/speed_km_h", "/droppers/0/EA_N"
    std::string label;               // parameterLabel(pointer): "train speed [km/h]"
    std::string name;                // the label without its unit: "train speed"
    std::string unit;                // "km/h"; empty for a ratio, a count or a text
    std::vector<std::string> values; // one per model, in their order; "—" where the key is absent
};

// The differing keys of `canonicalJsons` (one serializeModel text per model), in the document
// order of the first model that has each. Arrays of numbers or texts (dropper positions) compare
// as one value; arrays of objects by index. The model's name and description are left out (the
// run's name says which model it is). Throws nlohmann::json::parse_error for text that is not JSON.
std::vector<InputDifference> modelDifferences(const std::vector<std::string>& canonicalJsons);

// The changed inputs of model `index` in words, at most `maxItems`, e.g. "train speed 300 km/h,
// dropper EA 10000 N" (and "+2 more"); empty when it has no difference.
std::string differenceSummary(const std::vector<InputDifference>& differences, std::size_t index,
                              std::size_t maxItems = 2);

} // namespace catenary::study
