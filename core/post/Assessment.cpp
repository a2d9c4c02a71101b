#include "post/Assessment.h"

#include "io/InputFile.h"
#include "io/JsonNode.h"
#include "io/JsonParse.h"
#include "io/ModelError.h"
#include "util/Markdown.h"
#include "util/NumberText.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

namespace catenary::post {

namespace {

using Json = nlohmann::json; // written output: keys sorted, as before
using json::Node;
using json::ObjectReader;

bool knownQuantity(std::string_view q) {
    return std::find(kQuantities.begin(), kQuantities.end(), q) != kQuantities.end();
}

std::string optionalString(const ObjectReader& root, std::string_view key) {
    const std::optional<Node> node = root.find(key);
    return node ? node->string() : std::string();
}

// Fewest decimals that show a range limit exactly (limits are usually whole numbers).
std::string formatLimit(double v) {
    for (int d = 0; d < 3; ++d) {
        const double scale = std::pow(10.0, d);
        if (std::abs(v * scale - std::round(v * scale)) < 1e-9 * std::max(1.0, std::abs(v * scale))) {
            return formatNumber(v, d);
        }
    }
    return formatNumber(v, 3);
}

// One accepted range [lo, hi] of a case; errors at the range's own pointer.
std::pair<double, double> readRange(const Node& node) {
    const auto& range = node.json();
    if (!range.is_array() || range.size() != 2 || !range[0].is_number() || !range[1].is_number()) {
        node.fail("a range must be an array of two numbers [lo, hi]");
    }
    const double lo = range[0].get<double>();
    const double hi = range[1].get<double>();
    if (!std::isfinite(lo) || !std::isfinite(hi)) {
        node.fail("range limits must be finite");
    }
    if (lo > hi) {
        node.fail("lower limit " + formatLimit(lo) + " is above the upper limit " + formatLimit(hi));
    }
    return {lo, hi};
}

std::map<std::string, std::pair<double, double>> readCase(const Node& node) {
    if (!node.json().is_object() || node.json().empty()) {
        node.fail("a case must be a non-empty object of quantity ranges");
    }
    std::map<std::string, std::pair<double, double>> ranges;
    for (const auto& [quantity, range] : ObjectReader(node).entries()) {
        if (!knownQuantity(quantity)) {
            std::string known;
            for (const std::string_view q : kQuantities) {
                known += (known.empty() ? "" : ", ") + std::string(q);
            }
            range.fail("unknown quantity (known: " + known + ")");
        }
        ranges[quantity] = readRange(range);
    }
    return ranges;
}

} // namespace

RangeSpec parseRanges(const std::string& json) {
    const nlohmann::ordered_json root = parseStrictJson(json);
    if (!root.is_object()) {
        throw ModelError("", "a ranges file must be a JSON object");
    }
    const ObjectReader r(Node(root, ""));
    r.checkKeys({"name", "signal", "cases"});
    RangeSpec spec;
    spec.name = optionalString(r, "name");
    spec.signal = optionalString(r, "signal");
    const std::optional<Node> cases = r.find("cases");
    if (!cases) {
        throw ModelError("/cases", "missing: a ranges file needs a \"cases\" object");
    }
    if (!cases->json().is_object() || cases->json().empty()) {
        cases->fail("must be a non-empty object of cases");
    }
    for (const auto& [caseName, quantities] : ObjectReader(*cases).entries()) {
        spec.cases[caseName] = readCase(quantities);
    }
    return spec;
}

RangeSpec loadRanges(const std::filesystem::path& file) {
    checkInputFile(file, "the ranges file"); // no device, FIFO or huge file
    std::ifstream in(file, std::ios::binary);
    if (!in) {
        throw IoError("cannot read the ranges file " + file.string());
    }
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) {
        throw IoError("cannot read the ranges file " + file.string());
    }
    return parseRanges(text.str());
}

double AssessedValues::value(std::string_view quantity) const {
    if (quantity == "mean_N") {
        return meanN;
    }
    if (quantity == "std_N") {
        return stdN;
    }
    if (quantity == "stat_max_N") {
        return statMaxN;
    }
    if (quantity == "stat_min_N") {
        return statMinN;
    }
    if (quantity == "max_N") {
        return maxN;
    }
    if (quantity == "min_N") {
        return minN;
    }
    if (quantity == "max_uplift_at_supports_mm") {
        return maxUpliftAtSupportsMm;
    }
    if (quantity == "contact_loss_percent") {
        return contactLossPercent;
    }
    throw Error("assessment: unknown quantity '" + std::string(quantity) + "'");
}

AssessedValues assessedValues(const ForceStatistics& force, double maxUpliftAtSupportsMm) {
    return AssessedValues{force.mean, force.std, force.statMax,         force.statMin,
                          force.max,  force.min, maxUpliftAtSupportsMm, force.contactLossPercent};
}

bool Assessment::pass() const {
    return !rows.empty() &&
           std::all_of(rows.begin(), rows.end(), [](const AssessmentRow& r) { return r.pass; });
}

Assessment assess(const RangeSpec& spec, const std::string& caseName,
                  const std::vector<std::pair<std::string, AssessedValues>>& pantographs) {
    const auto found = spec.cases.find(caseName);
    if (found == spec.cases.end()) {
        std::string known;
        for (const auto& [name, ranges] : spec.cases) {
            known += (known.empty() ? "'" : ", '") + name + "'";
        }
        throw Error("assessment: case '" + caseName + "' is not in the ranges '" + spec.name +
                    "' (cases: " + known + ")");
    }
    Assessment a;
    a.caseName = caseName;
    for (const auto& [pantograph, values] : pantographs) {
        for (const std::string_view quantity : kQuantities) {
            const auto range = found->second.find(std::string(quantity));
            if (range == found->second.end()) {
                continue;
            }
            AssessmentRow row;
            row.pantograph = pantograph;
            row.quantity = std::string(quantity);
            row.value = values.value(quantity);
            row.lo = range->second.first;
            row.hi = range->second.second;
            // NaN compares false: a value not computed fails.
            row.pass = row.value >= row.lo && row.value <= row.hi;
            a.rows.push_back(std::move(row));
        }
    }
    return a;
}

std::string quantityLabel(std::string_view quantity) {
    if (quantity == "mean_N") {
        return "Mean contact force Fm (N)";
    }
    if (quantity == "std_N") {
        return "Standard deviation sigma (N)";
    }
    if (quantity == "stat_max_N") {
        return "Statistical maximum Fm + 3 sigma (N)";
    }
    if (quantity == "stat_min_N") {
        return "Statistical minimum Fm - 3 sigma (N)";
    }
    if (quantity == "max_N") {
        return "Actual maximum (N)";
    }
    if (quantity == "min_N") {
        return "Actual minimum (N)";
    }
    if (quantity == "max_uplift_at_supports_mm") {
        return "Maximum uplift at supports (mm)";
    }
    if (quantity == "contact_loss_percent") {
        return "Loss of contact (%)";
    }
    return std::string(quantity);
}

std::string toMarkdown(const Assessment& assessment) {
    std::ostringstream md;
    md << "Case: " << assessment.caseName << " - " << (assessment.pass() ? "PASS" : "FAIL") << "\n\n";
    md << "| Pantograph | Quantity | Value | Accepted range | Result |\n";
    md << "|---|---|---:|---|---|\n";
    for (const AssessmentRow& r : assessment.rows) {
        md << "| " << markdownCell(r.pantograph) << " | " << quantityLabel(r.quantity) << " | " << formatNumber(r.value, 1)
           << " | " << formatLimit(r.lo) << " to " << formatLimit(r.hi) << " | " << (r.pass ? "pass" : "FAIL")
           << " |\n";
    }
    return md.str();
}

std::string toJson(const Assessment& assessment) {
    Json rows = Json::array();
    for (const AssessmentRow& r : assessment.rows) {
        rows.push_back({{"pantograph", r.pantograph},
                        {"quantity", r.quantity},
                        {"value", std::isfinite(r.value) ? Json(r.value) : Json(nullptr)},
                        {"lo", r.lo},
                        {"hi", r.hi},
                        {"pass", r.pass}});
    }
    const Json out = {{"case", assessment.caseName}, {"pass", assessment.pass()}, {"rows", rows}};
    return out.dump(2) + "\n";
}

std::optional<std::string> caseForSpeed(const RangeSpec& spec, double speedKmh) {
    std::optional<std::string> best;
    double bestDistance = 0.5;
    for (const auto& [name, ranges] : spec.cases) {
        double speed = 0.0;
        const char* begin = name.data();
        const char* end = name.data() + name.size();
        const auto [rest, ec] = std::from_chars(begin, end, speed);
        if (ec != std::errc()) {
            continue;
        }
        std::string unit(rest, end);
        unit.erase(0, unit.find_first_not_of(' '));
        if (unit != "km/h") {
            continue;
        }
        const double distance = std::abs(speed - speedKmh);
        if (distance <= bestDistance) {
            if (!best || distance < bestDistance) {
                best = name;
            }
            bestDistance = distance;
        }
    }
    return best;
}

} // namespace catenary::post
