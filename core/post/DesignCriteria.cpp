// Reading and checking a design criteria file (post/DesignCriteria.h).
#include "post/DesignCriteria.h"

#include "io/InputFile.h"
#include "io/JsonNode.h"
#include "io/JsonParse.h"
#include "io/ModelError.h"

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>

namespace catenary::post {

namespace {

using json::Bound;
using json::Node;
using json::ObjectReader;

struct Parameter {
    std::string_view key;
    Bound bound;
};

// The parameters of each criterion's branches and their accepted values.
std::vector<Parameter> parametersOf(std::string_view criterion) {
    const Bound nonNegative{0.0, json::kInf};
    const Bound positive{0.0, json::kInf, true};
    if (criterion == "mean_force_upper") {
        return {{"a", nonNegative}, {"b_N", nonNegative}};
    }
    if (criterion == "mean_force_lower") {
        return {{"value_N", nonNegative}};
    }
    if (criterion == "std_max") {
        return {{"fraction_of_mean", positive}};
    }
    if (criterion == "statistical_minimum") {
        return {{"value_N", json::kAnyValue}};
    }
    if (criterion == "contact_loss") {
        return {{"value_percent", Bound{0.0, 100.0}}};
    }
    if (criterion == "steady_arm_uplift") {
        return {{"factor", positive}, {"limited_factor", positive}};
    }
    return {{"fraction_of_wave_speed", Bound{0.0, 1.0, true}}}; // wave_speed
}

std::string knownList(const auto& names) {
    std::string text;
    for (const std::string_view n : names) {
        text += (text.empty() ? "" : ", ") + std::string(n);
    }
    return text;
}

std::string optionalString(const ObjectReader& r, std::string_view key) {
    const std::optional<Node> node = r.find(key);
    return node ? node->string() : std::string();
}

// A non-empty string at `key`, required.
std::string requiredText(const ObjectReader& r, std::string_view key) {
    const Node node = r.require(key);
    const std::string& text = node.string();
    if (text.find_first_not_of(" \t") == std::string::npos) {
        node.fail("must not be empty");
    }
    return text;
}

CriterionBranch readBranch(const Node& node, std::string_view criterion) {
    node.expect(node.json().is_object(), "an object");
    const ObjectReader r(node);
    const std::vector<Parameter> parameters = parametersOf(criterion);
    std::vector<std::string_view> allowed{"up_to_km_h", "below_km_h", "source",
                                          "confidence", "note",       "missing"};
    for (const Parameter& p : parameters) {
        allowed.push_back(p.key);
    }
    r.checkKeys(allowed);
    CriterionBranch b;
    const Bound speed{0.0, json::kInf, true};
    if (const auto n = r.find("up_to_km_h")) {
        b.upToKmh = n->number(speed);
    }
    if (const auto n = r.find("below_km_h")) {
        if (b.upToKmh) {
            n->fail("a branch has one speed bound: up_to_km_h or below_km_h, not both");
        }
        b.belowKmh = n->number(speed);
    }
    b.note = optionalString(r, "note");
    if (r.find("missing")) {
        b.missing = requiredText(r, "missing");
        for (const Parameter& p : parameters) {
            if (const auto n = r.find(p.key)) {
                n->fail("a branch with \"missing\" has no limit");
            }
        }
        b.source = optionalString(r, "source");
        b.confidence = optionalString(r, "confidence");
        return b;
    }
    for (const Parameter& p : parameters) {
        b.parameters[std::string(p.key)] = r.require(p.key).number(p.bound);
    }
    b.source = requiredText(r, "source");
    const Node confidence = r.require("confidence");
    b.confidence = confidence.string();
    if (b.confidence != "H" && b.confidence != "M" && b.confidence != "L" && b.confidence != "U") {
        confidence.fail("unknown confidence " + json::inQuotes(b.confidence) + " (expected H, M, L or U)");
    }
    return b;
}

// Branches in order of their speed bounds; only the last may have none.
std::vector<CriterionBranch> readBranches(const Node& node, std::string_view criterion) {
    node.expect(node.json().is_array() && !node.json().empty(), "a non-empty array of branches");
    std::vector<CriterionBranch> branches;
    const std::vector<Node> items = node.items();
    double previous = 0.0;
    for (std::size_t i = 0; i < items.size(); ++i) {
        CriterionBranch b = readBranch(items[i], criterion);
        const std::optional<double> bound = b.upToKmh ? b.upToKmh : b.belowKmh;
        if (!bound && i + 1 < items.size()) {
            items[i].fail("only the last branch may have no speed bound (up_to_km_h or below_km_h)");
        }
        if (bound && i > 0 && *bound <= previous) {
            items[i].fail("speed bounds must increase from branch to branch");
        }
        previous = bound.value_or(previous);
        branches.push_back(std::move(b));
    }
    return branches;
}

SupplyLimits readSupply(const Node& node, std::string_view criterion) {
    node.expect(node.json().is_object(), "an object");
    const ObjectReader r(node);
    r.checkKeys({"branches", "conflict", "variants"});
    SupplyLimits limits;
    limits.conflict = optionalString(r, "conflict");
    const std::optional<Node> branches = r.find("branches");
    const std::optional<Node> variants = r.find("variants");
    if (branches.has_value() == variants.has_value()) {
        r.fail("needs either \"branches\" or \"variants\"");
    }
    if (branches) {
        limits.variants[""] = readBranches(*branches, criterion);
        return limits;
    }
    variants->expect(variants->json().is_object() && !variants->json().empty(),
                     "a non-empty object of variants");
    for (const auto& [name, variant] : ObjectReader(*variants).entries()) {
        variant.expect(variant.json().is_object(), "an object");
        const ObjectReader v(variant);
        v.checkKeys({"branches"});
        limits.variants[name] = readBranches(v.require("branches"), criterion);
    }
    if (limits.variants.size() > 1 && limits.conflict.empty()) {
        r.require("conflict").fail("must say why the variants conflict");
    }
    return limits;
}

CriterionSpec readCriterion(const std::string& id, const Node& node) {
    node.expect(node.json().is_object(), "an object");
    const ObjectReader r(node);
    r.checkKeys({"label", "note", "formula", "branches", "supplies"});
    CriterionSpec c;
    c.id = id;
    c.label = requiredText(r, "label");
    c.note = optionalString(r, "note");
    optionalString(r, "formula"); // for the reader of the file; the code has the formula
    const std::optional<Node> branches = r.find("branches");
    const std::optional<Node> supplies = r.find("supplies");
    if (branches.has_value() == supplies.has_value()) {
        r.fail("needs either \"branches\" (every supply) or \"supplies\"");
    }
    if (branches) {
        c.supplies["*"].variants[""] = readBranches(*branches, id);
        return c;
    }
    supplies->expect(supplies->json().is_object() && !supplies->json().empty(),
                     "a non-empty object of supplies");
    for (const auto& [supply, limits] : ObjectReader(*supplies).entries()) {
        if (std::find(kSupplies.begin(), kSupplies.end(), supply) == kSupplies.end()) {
            limits.fail("unknown supply (known: " + knownList(kSupplies) + ")");
        }
        c.supplies[supply] = readSupply(limits, id);
    }
    return c;
}

} // namespace

CriteriaSpec parseCriteria(const std::string& text) {
    const json::Json root = parseStrictJson(text);
    if (!root.is_object()) {
        throw ModelError("", "a criteria file must be a JSON object");
    }
    const ObjectReader r(Node(root, ""));
    r.checkKeys({"name", "description", "confidence_scale", "sources", "criteria"});
    CriteriaSpec spec;
    spec.name = optionalString(r, "name");
    spec.description = optionalString(r, "description");
    for (const char* key : {"confidence_scale", "sources"}) {
        if (const auto node = r.find(key)) {
            node->expect(node->json().is_object(), "an object of texts");
            for (const auto& [name, value] : ObjectReader(*node).entries()) {
                const std::string& t = value.string();
                if (std::string_view(key) == "sources") {
                    spec.sources[name] = t;
                }
            }
        }
    }
    const std::optional<Node> criteria = r.find("criteria");
    if (!criteria) {
        throw ModelError("/criteria", "missing: a criteria file needs a \"criteria\" object");
    }
    criteria->expect(criteria->json().is_object() && !criteria->json().empty(),
                     "a non-empty object of criteria");
    std::map<std::string, CriterionSpec> byId;
    for (const auto& [id, node] : ObjectReader(*criteria).entries()) {
        if (std::find(kCriteria.begin(), kCriteria.end(), id) == kCriteria.end()) {
            node.fail("unknown criterion (known: " + knownList(kCriteria) + ")");
        }
        byId[id] = readCriterion(id, node);
    }
    for (const std::string_view id : kCriteria) {
        if (const auto found = byId.find(std::string(id)); found != byId.end()) {
            spec.criteria.push_back(std::move(found->second));
        }
    }
    return spec;
}

CriteriaSpec loadCriteria(const std::filesystem::path& file) {
    checkInputFile(file, "the criteria file");
    std::ifstream in(file, std::ios::binary);
    if (!in) {
        throw IoError("cannot read the criteria file " + file.string());
    }
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) {
        throw IoError("cannot read the criteria file " + file.string());
    }
    return parseCriteria(text.str());
}

std::vector<std::string> variantsOf(const CriteriaSpec& spec, const std::string& supply) {
    std::set<std::string> names;
    for (const CriterionSpec& c : spec.criteria) {
        const auto limits = c.supplies.find(supply);
        if (limits == c.supplies.end()) {
            continue;
        }
        for (const auto& [name, branches] : limits->second.variants) {
            if (!name.empty()) {
                names.insert(name);
            }
        }
    }
    return {names.begin(), names.end()};
}

} // namespace catenary::post
