#pragma once
// Acceptance of a line design from a simulated run (EN 50367 / EN 50119 style): the criteria
// and their limits are read from a file (resources/criteria/en50367-design.json is bundled),
// each limit with its source and confidence, so that an engineer can correct a value against
// the standard without a code change. Not the validation of the simulator (post/Assessment).
//
// Criteria file (docs/output-format.md, "Design criteria files"):
// {"name", "description", "confidence_scale", "sources",
//  "criteria": {"<id>": {"label", "note", "formula",
//      "branches": [...]                                       (every supply alike) or
//      "supplies": {"<supply>": {"branches": [...]}            (one set of limits) or
//                   {"<supply>": {"conflict": "...", "variants": {"<name>": {"branches": [...]}}}}}}}
// A branch holds the criterion's parameters (kCriteria), "source", "confidence" (H/M/L/U),
// optionally "note" and a speed bound ("up_to_km_h": v <= bound, "below_km_h": v < bound; the
// last branch may have none), or "missing": why there is no limit for those speeds.

#include <array>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace catenary {
struct Model;
}

namespace catenary::post {

struct ContactAnalysis;

// Criterion ids of a criteria file, in the order of the assessment's rows.
inline constexpr std::array<std::string_view, 7> kCriteria{
    "mean_force_upper", "mean_force_lower",  "std_max",   "statistical_minimum",
    "contact_loss",     "steady_arm_uplift", "wave_speed"};

// Current systems: "ac", "dc-3kv", "dc-1.5kv".
inline constexpr std::array<std::string_view, 3> kSupplies{"ac", "dc-3kv", "dc-1.5kv"};

struct CriterionBranch {
    std::optional<double> upToKmh;            // v <= bound
    std::optional<double> belowKmh;           // v < bound
    std::map<std::string, double> parameters; // the criterion's parameters ("a", "b_N", ...)
    std::string missing;                      // not empty: no limit for these speeds, and why
    std::string source;
    std::string confidence; // "H", "M", "L" or "U"
    std::string note;
};

// The limits of a criterion for one supply: one variant, or several whose conflict the file
// names (a variant must then be chosen).
struct SupplyLimits {
    std::string conflict;
    std::map<std::string, std::vector<CriterionBranch>> variants; // "" = a supply without variants
};

struct CriterionSpec {
    std::string id;
    std::string label;
    std::string note;
    std::map<std::string, SupplyLimits> supplies; // "*" = every supply alike
};

struct CriteriaSpec {
    std::string name;
    std::string description;
    std::map<std::string, std::string> sources;
    std::vector<CriterionSpec> criteria; // in the order of kCriteria, only those the file has
};

// Throws ModelError naming the key (JSON pointer) and the problem: invalid JSON, a missing or
// unknown criterion key, a branch without source or confidence, an unknown confidence, a
// parameter that is not a finite number in its range, unordered speed bounds, several variants
// without "conflict", an unknown supply.
CriteriaSpec parseCriteria(const std::string& json);
// Throws IoError if the file cannot be read, ModelError as parseCriteria.
CriteriaSpec loadCriteria(const std::filesystem::path& file);

// The named variants (sorted) the file has for a supply over all criteria.
std::vector<std::string> variantsOf(const CriteriaSpec& spec, const std::string& supply);

// What one pantograph's run gives the criteria.
struct PantographForces {
    std::string name;
    double meanN = 0.0;
    double stdN = 0.0;
    double statMinN = 0.0;           // Fm - 3 sigma
    double contactLossPercent = 0.0; // % of time steps without contact in the analysis section
};

struct ContactWireWave {
    std::string name;
    double tension = 0.0;       // N
    double massPerLength = 0.0; // kg/m
};

struct DesignInputs {
    double speedKmh = 0.0;
    std::vector<PantographForces> pantographs;
    double supportUplift = 0.0; // m, S0: largest uplift at a contact-wire support
    std::vector<ContactWireWave> contactWires;
};

struct DesignChoice {
    std::string supply = "ac";             // a name of kSupplies
    std::string variant;                   // for supplies with conflicting limits; empty = none chosen
    std::optional<double> upliftAllowance; // m, the designer's steady-arm uplift space
    bool upliftLimited = false;            // the uplift is limited mechanically
};

// The speed, the pantographs' statistics over the analysis section, S0 and the contact wires of
// a run (each section's contact wires, design tension and mass per length).
DesignInputs designInputs(const Model& model, const ContactAnalysis& contact);

enum class Verdict { Passed, Failed, NotAssessed };
std::string_view verdictName(Verdict v); // "passed", "failed", "not assessed"

struct CriterionResult {
    std::string criterion; // a name of kCriteria
    std::string label;
    std::string subject;  // pantograph, contact wire, or "line"
    std::string quantity; // what `value` is ("Fm", "sigma", ...)
    std::string unit;     // of value and limit
    std::string relation; // value <relation> limit passes: "<=", ">=", "<", ">"
    double value = 0.0;   // NaN when not available
    double limit = 0.0;   // NaN when there is none
    Verdict verdict = Verdict::NotAssessed;
    std::string reason;  // why not assessed; empty otherwise
    std::string variant; // the variant used, for supplies with several
    std::string source;
    std::string confidence;
};

struct DesignAssessment {
    std::string criteriaName;
    std::string supply;
    std::string variant;
    double speedKmh = 0.0;
    std::vector<CriterionResult> rows;

    int count(Verdict v) const;
    // No row failed (rows not assessed do not fail) and at least one row passed.
    bool passed() const;
};

// Throws catenary::Error for an unknown supply or a variant the file does not have for it.
void checkDesignChoice(const CriteriaSpec& spec, const DesignChoice& choice);
// checkDesignChoice, then one row per criterion of the file and per pantograph (Fm, sigma,
// Fm - 3 sigma, contact loss), per contact wire (wave speed) or for the line (uplift space).
DesignAssessment assessDesign(const CriteriaSpec& spec, const DesignInputs& inputs,
                              const DesignChoice& choice);

// A Markdown table: criterion, subject, value, limit, verdict, confidence, source.
std::string toMarkdown(const DesignAssessment& assessment);
// {"criteria", "supply", "variant", "speed_km_h", "passed", "failed", "not_assessed", "rows": [...]}
std::string toJson(const DesignAssessment& assessment);
std::string toCsv(const DesignAssessment& assessment);

} // namespace catenary::post
