#pragma once
// Validation of simulated results against accepted ranges (EN 50318 style). The ranges are read
// from a file (resources/ranges/en50318-2002.json is bundled) so that an engineer holding another
// edition of the standard can enter its ranges without a code change.
//
// Ranges file: {"name": "...", "signal": "...", "cases": {"<case>": {"<quantity>": [lo, hi], ...}}}
// with the quantities listed in kQuantities.

#include "post/Statistics.h"

#include <array>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace catenary::post {

// Quantity names of a ranges file, in the order of the assessment's rows.
inline constexpr std::array<std::string_view, 8> kQuantities{"mean_N",
                                                             "std_N",
                                                             "stat_max_N",
                                                             "stat_min_N",
                                                             "max_N",
                                                             "min_N",
                                                             "max_uplift_at_supports_mm",
                                                             "contact_loss_percent"};

struct RangeSpec {
    std::string name;
    std::string signal; // which signal the ranges apply to (e.g. "contact force, low-pass 0-20 Hz")
    // case name -> quantity -> accepted [lo, hi], both ends included
    std::map<std::string, std::map<std::string, std::pair<double, double>>> cases;
};

// Throws ModelError (with the JSON pointer of the offending field) for invalid JSON, a missing
// "cases" object, an unknown quantity, a range that is not two finite numbers, or lo > hi.
RangeSpec parseRanges(const std::string& json);
// Throws IoError if the file cannot be read, ModelError as parseRanges.
RangeSpec loadRanges(const std::filesystem::path& file);

// The eight assessed quantities of one pantograph. NaN marks a value that was not computed; its
// row fails, so that a missing quantity never passes silently.
struct AssessedValues {
    double meanN = 0.0;
    double stdN = 0.0;
    double statMaxN = 0.0;
    double statMinN = 0.0;
    double maxN = 0.0;
    double minN = 0.0;
    double maxUpliftAtSupportsMm = 0.0;
    double contactLossPercent = 0.0;

    // Value by quantity name of kQuantities; throws catenary::Error for another name.
    double value(std::string_view quantity) const;
};

// Fills the force quantities from contact force statistics and adds the uplift (mm).
AssessedValues assessedValues(const ForceStatistics& force, double maxUpliftAtSupportsMm);

struct AssessmentRow {
    std::string pantograph;
    std::string quantity; // a name of kQuantities
    double value = 0.0;
    double lo = 0.0;
    double hi = 0.0;
    bool pass = false; // lo <= value <= hi
};

struct Assessment {
    std::string caseName;
    std::vector<AssessmentRow> rows;
    // True if there is at least one row and every row passes.
    bool pass() const;
};

// One row per pantograph and per quantity the case gives a range for (in the order of
// kQuantities). Throws catenary::Error if the case is not in the spec.
Assessment assess(const RangeSpec& spec, const std::string& caseName,
                  const std::vector<std::pair<std::string, AssessedValues>>& pantographs);

// A Markdown table: pantograph, quantity, value, accepted range, result.
std::string toMarkdown(const Assessment& assessment);
// {"case", "pass", "rows": [{"pantograph", "quantity", "value", "lo", "hi", "pass"}]}; a NaN
// value is written as null.
std::string toJson(const Assessment& assessment);

// The case named after a speed, e.g. "250 km/h" for 250 (matches within 0.5 km/h; the closest
// wins). Names that do not start with a number followed by "km/h" are ignored.
std::optional<std::string> caseForSpeed(const RangeSpec& spec, double speedKmh);

// Human-readable label of a quantity ("Mean contact force Fm (N)"); the name itself if unknown.
std::string quantityLabel(std::string_view quantity);

} // namespace catenary::post
