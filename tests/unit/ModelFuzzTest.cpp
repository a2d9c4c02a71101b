// Deterministic property test of parseModel: mutated valid models must either load or be
// rejected with a ModelError whose message starts with its JSON pointer; never another
// exception, never a crash. Accepted models must also round-trip through serializeModel.

#include "io/ModelError.h"
#include "io/ModelIO.h"

#include <array>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#ifndef CATENARY_SOURCE_DIR
#error "CATENARY_SOURCE_DIR must name the source tree"
#endif

namespace catenary {
namespace {

using Json = nlohmann::ordered_json;
using Pointer = Json::json_pointer;

constexpr int kCases = 3000;
constexpr std::uint32_t kSeed = 20240601;

const std::filesystem::path kSourceDir = CATENARY_SOURCE_DIR;

// Exercises the parts of the format the samples leave out (truss, stitch wire, all load types).
constexpr const char* kFullModel = R"json({
  "format": "catenary-studio-model",
  "version": 1,
  "name": "fuzz seed",
  "description": "every object type",
  "gravity_m_per_s2": 9.81,
  "sections": [
    {
      "name": "A",
      "start_m": -10,
      "spans": [{"length_m": 60, "count": 2}, {"length_m": 40}],
      "contact_height_m": 5.5,
      "encumbrance_m": 1.4,
      "wires": [
        {"name": "MW", "role": "messenger", "tension_N": 16000, "mass_kg_per_m": 1.07, "EA_N": 1.16e7,
         "tensioning": "fixed"},
        {"name": "SW", "role": "stitch", "tension_N": 2800, "mass_kg_per_m": 0.31, "EA_N": 3.3e6,
         "stitch_length_m": 16},
        {"name": "CW", "role": "contact", "tension_N": 20000, "mass_kg_per_m": 1.35, "EA_N": 1.5e7,
         "EI_Nm2": 150, "presag_m": 0.05, "stagger_m": [0.3, -0.3], "viscous_damping_per_s": 0.01},
        {"name": "AX", "role": "auxiliary", "tension_N": 5000, "mass_kg_per_m": 0.5, "EA_N": 4e6,
         "height_m": 8}
      ],
      "droppers": [
        {"upper_wire": "MW", "lower_wire": "CW", "positions_m": [10, 30, 50], "EA_N": 2e5, "spans": [0, 1]},
        {"upper_wire": "SW", "lower_wire": "CW", "positions_m": [3, 6], "EA_N": 2e5,
         "mass_kg_per_m": 0.1, "clamp_mass_upper_kg": 0.2, "clamp_mass_lower_kg": 0.1, "spans": [2]}
      ],
      "supports": {
        "ends": {"type": "spring", "stiffness_N_per_m": 1e6, "damping_Ns_per_m": 10, "mass_kg": 1},
        "intermediate": {
          "MW": {"type": "spring", "stiffness_N_per_m": 50000},
          "CW": {"type": "truss", "mass_kg": 0.5,
                 "members": [{"anchor_offset_m": [0, -1.1, 0.2], "EA_N": 2e7, "mass_kg_per_m": 0.9}]}
        }
      }
    }
  ],
  "loads": [
    {"type": "static-point", "wire": "CW", "x_m": 20, "force_N": -50, "lateral_force_N": 5},
    {"type": "released", "wire": "CW", "x_m": 40, "force_N": 100, "time_s": 0.05},
    {"type": "impulse", "wire": "MW", "x_m": 70, "impulse_Ns": 5, "time_s": 0.2},
    {"type": "moving", "wire": "CW", "force_N": 120, "speed_m_per_s": 80}
  ],
  "damping": {"model": "viscous"},
  "discretization": {"max_element_length_m": 0.5, "mass_matrix": "lumped"},
  "statics": {"method": "fixed-point", "relaxation": 0.7, "max_iterations": 300},
  "dynamics": {"integrator": {"scheme": "newmark", "beta": 0.3, "gamma": 0.6}, "courant": 0.8,
               "duration_s": 1.5, "plane": "vertical", "dropper_slack": false},
  "probes": [{"name": "p1", "wire": "CW", "x_m": 0}, {"name": "p2", "wire": "AX", "x_m": 150}],
  "snapshots": {"times_s": [0, 1.5], "wires": ["CW"]}
})json";

// Two contact wires with support height offsets, pantograph models with a lift table, a train of
// two pantographs and an analysis section with its own filters.
constexpr const char* kTrainModel = R"json({
  "format": "catenary-studio-model",
  "version": 1,
  "name": "fuzz seed with a train",
  "sections": [
    {
      "name": "S",
      "spans": [{"length_m": 50, "count": 3}],
      "wires": [
        {"name": "MW", "role": "messenger", "tension_N": 15000, "mass_kg_per_m": 1.5, "EA_N": 1.5e7},
        {"name": "CW", "role": "contact", "tension_N": 10000, "mass_kg_per_m": 0.89, "EA_N": 1.2e7,
         "stagger_m": [0.25, -0.15], "support_height_offsets_m": [0.3, 0, 0, 0.2]},
        {"name": "CW2", "role": "contact", "tension_N": 10000, "mass_kg_per_m": 0.89, "EA_N": 1.2e7,
         "stagger_m": [0.15, -0.25]}
      ],
      "droppers": [
        {"upper_wire": "MW", "lower_wire": "CW", "positions_m": [5, 25, 45], "EA_N": 2e5},
        {"upper_wire": "MW", "lower_wire": "CW2", "positions_m": [5, 25, 45], "EA_N": 2e5}
      ]
    }
  ],
  "dynamics": {"time_step_s": 0.001, "duration_s": 2, "frame_rate_Hz": 10},
  "pantograph_models": [
    {"name": "P", "stages": [{"mass_kg": 7.2, "stiffness_N_per_m": 4200, "damping_Ns_per_m": 10},
                             {"mass_kg": 15, "stiffness_N_per_m": 50, "damping_Ns_per_m": 90, "friction_N": 3,
                              "lift_coefficient_Ns2_per_m2": 0.002}],
     "static_force_N": 120,
     "lift_table": [{"speed_km_h": 0, "force_N": 0}, {"speed_km_h": 160, "force_N": 20}],
     "contact_stiffness_N_per_m": 50000, "head_half_width_m": 0.8, "friction_smoothing_m_per_s": 0.01},
    {"name": "Q", "stages": [{"mass_kg": 10, "stiffness_N_per_m": 100}], "static_force_N": 90}
  ],
  "train": {"speed_km_h": 160, "start_m": 40,
            "pantographs": [{"name": "a", "model": "P"}, {"name": "b", "model": "Q", "offset_m": -40}]},
  "analysis": {"from_m": 50, "to_m": 100, "sample_rate_Hz": 100, "histogram_bin_N": 5,
               "filters": [{"high_Hz": 20}, {"low_Hz": 5, "high_Hz": 20}]}
})json";

std::string readText(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

// Removes "//" comments (outside strings) up to the end of their line.
std::string withoutLineComments(const std::string& text) {
    std::string out;
    bool inString = false;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (inString) {
            out += c;
            if (c == '\\' && i + 1 < text.size()) {
                out += text[++i];
            } else if (c == '"') {
                inString = false;
            }
        } else if (c == '/' && i + 1 < text.size() && text[i + 1] == '/') {
            while (i < text.size() && text[i] != '\n') {
                ++i;
            }
            out += '\n';
        } else {
            inString = (c == '"');
            out += c;
        }
    }
    return out;
}

// The complete example of docs/model-format.md without its "//" comments.
std::string docsExample() {
    const std::string docs = readText(kSourceDir / "docs" / "model-format.md");
    const std::string open = "```jsonc\n";
    const std::size_t begin = docs.find(open);
    if (begin == std::string::npos) {
        return {};
    }
    const std::size_t end = docs.find("```", begin + open.size());
    return withoutLineComments(docs.substr(begin + open.size(), end - begin - open.size()));
}

std::vector<std::string> seedTexts() {
    std::vector<std::string> seeds{kFullModel, kTrainModel, docsExample()};
    for (const char* sample :
         {"model-problem-1.json", "model-problem-2.json", "model-problem-3.json", "simple-catenary.json"}) {
        seeds.push_back(readText(kSourceDir / "samples" / sample));
    }
    return seeds;
}

// Random edits of a model text, on its JSON tree or on its bytes.
class Mutator {
public:
    explicit Mutator(std::uint32_t seed) : m_rng(seed) {}

    // Applies 1 to 3 random edits; `log` names them.
    std::string mutate(const std::string& text, std::vector<std::string>& log) {
        Json doc = Json::parse(text);
        std::string result;
        const std::size_t edits = 1 + below(3);
        bool asText = false;
        for (std::size_t i = 0; i < edits; ++i) {
            if (!asText && below(100) < 75) {
                log.push_back(mutateTree(doc));
                continue;
            }
            if (!asText) {
                result = doc.dump(below(2) == 0 ? -1 : 2);
                asText = true;
            }
            log.push_back(mutateText(result));
        }
        return asText ? result : doc.dump(below(2) == 0 ? -1 : 2);
    }

private:
    std::size_t below(std::size_t n) { return n == 0 ? 0 : m_rng() % n; }
    double unit() { return static_cast<double>(m_rng()) / 4294967296.0; }

    Json randomValue() {
        switch (below(24)) {
        case 0:
            return nullptr;
        case 1:
            return true;
        case 2:
            return false;
        case 3:
            return 0;
        case 4:
            return -0.0;
        case 5:
            return -1;
        case 6:
            return 1;
        case 7:
            return static_cast<int>(below(2001)) - 1000;
        case 8:
            return unit() * 2000.0 - 1000.0;
        case 9:
            return 1e300;
        case 10:
            return -1e300;
        case 11:
            return 1e-300;
        case 12:
            return 2.5;
        case 13:
            return 2147483648.0;
        case 14:
            return 18446744073709551615ULL;
        case 15:
            return "NaN";
        case 16:
            return "Infinity";
        case 17:
            return "-inf";
        case 18:
            return "";
        case 19:
            return "CW";
        case 20:
            return Json::array();
        case 21:
            return Json::array({1, 2, 3});
        case 22:
            return Json::object();
        default:
            return Json::parse(R"({"type": "fixed"})");
        }
    }

    static void collect(const Json& node, const Pointer& at, std::vector<Pointer>& all) {
        all.push_back(at);
        if (node.is_object()) {
            for (auto it = node.begin(); it != node.end(); ++it) {
                collect(it.value(), at / it.key(), all);
            }
        } else if (node.is_array()) {
            for (std::size_t i = 0; i < node.size(); ++i) {
                collect(node[i], at / i, all);
            }
        }
    }

    std::string mutateTree(Json& doc) {
        std::vector<Pointer> all;
        collect(doc, Pointer(), all);
        std::vector<Pointer> objects;
        std::vector<Pointer> arrays;
        for (const Pointer& p : all) {
            if (doc[p].is_object()) {
                objects.push_back(p);
            } else if (doc[p].is_array() && !doc[p].empty()) {
                arrays.push_back(p);
            }
        }
        if (all.size() < 2) {
            return "none";
        }
        const Pointer target = all[1 + below(all.size() - 1)]; // not the root
        switch (below(6)) {
        case 0: { // delete a key or an array item
            Json& parent = doc[target.parent_pointer()];
            if (parent.is_object()) {
                parent.erase(target.back());
            } else {
                parent.erase(std::stoul(target.back()));
            }
            return "delete " + target.to_string();
        }
        case 1:
        case 2: // replace a value by a random one
            doc[target] = randomValue();
            return "replace " + target.to_string();
        case 3: { // insert an unknown key, or a known key in a place where it may not belong
            static constexpr std::array<const char*, 15> kKeys{
                "colour",  "pantographs", "model", "speed_km_h",        "support_height_offsets_m",
                "name",    "type",        "x_m",   "courant",           "time_step_s",
                "members", "alpha_per_s", "spans", "stiffness_N_per_m", "a/b~c"};
            const Pointer object = objects[below(objects.size())];
            const std::string key = kKeys[below(kKeys.size())];
            doc[object][key] = randomValue();
            return "insert " + object.to_string() + " " + key;
        }
        case 4: { // duplicate an array item
            if (arrays.empty()) {
                return "none";
            }
            const Pointer array = arrays[below(arrays.size())];
            Json& items = doc[array];
            const Json copy = items[below(items.size())];
            items.insert(items.begin() + static_cast<std::ptrdiff_t>(below(items.size() + 1)), copy);
            return "duplicate item in " + array.to_string();
        }
        default: { // scale a number: sign flips, zero, huge, tiny
            Json& value = doc[target];
            if (!value.is_number()) {
                value = randomValue();
                return "replace " + target.to_string();
            }
            static constexpr std::array<double, 6> kFactors{-1.0, 0.0, 1e6, 1e-6, 1e300, 0.5};
            value = value.get<double>() * kFactors[below(kFactors.size())];
            return "scale " + target.to_string();
        }
        }
    }

    std::string mutateText(std::string& text) {
        if (text.empty()) {
            text = "{";
            return "text: empty";
        }
        switch (below(4)) {
        case 0: { // truncate
            const std::size_t at = below(text.size());
            text.resize(at);
            return "truncate at " + std::to_string(at);
        }
        case 1: { // flip bytes
            static constexpr std::array<char, 12> kBytes{'{', '}',  '[',  ']', '"', ',',
                                                         ':', '\\', '\0', '-', 'e', static_cast<char>(0xff)};
            const std::size_t flips = 1 + below(3);
            for (std::size_t i = 0; i < flips; ++i) {
                char& c = text[below(text.size())];
                c = below(2) == 0 ? static_cast<char>(c ^ (1 << below(8))) : kBytes[below(kBytes.size())];
            }
            return "flip " + std::to_string(flips) + " bytes";
        }
        case 2: { // insert a raw token
            static constexpr std::array<const char*, 14> kTokens{
                "NaN", "Infinity", "-1e999", "1e-400", "\"\\ud800\"", "[",    "}",
                ",",   "//",       "tru",    "00",     "-",           "0x10", "1e400"};
            const char* token = kTokens[below(kTokens.size())];
            text.insert(below(text.size() + 1), token);
            return std::string("insert token ") + token;
        }
        default: { // repeat a key right after an opening brace: often a duplicate key
            static constexpr std::array<const char*, 6> kKeys{"name", "type",     "wire",
                                                              "x_m",  "length_m", "format"};
            const std::size_t brace = text.find('{', below(text.size()));
            if (brace == std::string::npos) {
                return "none";
            }
            const std::string key = kKeys[below(kKeys.size())];
            text.insert(brace + 1, "\"" + key + "\": 1, ");
            return "repeat key " + key;
        }
        }
    }

    std::mt19937 m_rng;
};

std::string joined(const std::vector<std::string>& parts) {
    std::string text;
    for (const std::string& part : parts) {
        text += (text.empty() ? "" : "; ") + part;
    }
    return text;
}

// The error contract: "<path>: <problem>" with a JSON pointer path.
::testing::AssertionResult wellFormed(const ModelError& e) {
    const std::string what = e.what();
    if (what.empty() || what.front() != '/') {
        return ::testing::AssertionFailure() << "message does not start with '/': " << what;
    }
    if (!e.path().empty() && e.path().front() != '/') {
        return ::testing::AssertionFailure() << "path is not a JSON pointer: " << e.path();
    }
    if (what != (e.path().empty() ? "/" : e.path()) + ": " + e.problem() || e.problem().empty()) {
        return ::testing::AssertionFailure() << "message is not '<path>: <problem>': " << what;
    }
    if (what.find_first_of("\n\r") != std::string::npos) {
        return ::testing::AssertionFailure() << "message is not one line: " << what;
    }
    return ::testing::AssertionSuccess();
}

TEST(ModelFuzz, SeedsAreValid) {
    for (const std::string& seed : seedTexts()) {
        EXPECT_NO_THROW(parseModel(seed));
    }
}

TEST(ModelFuzz, MutatedModelsLoadOrFailWithModelError) {
    const std::vector<std::string> seeds = seedTexts();
    Mutator mutator(kSeed);
    int accepted = 0;
    int rejected = 0;
    std::map<std::string, int> problems; // first words of the rejections
    for (int i = 0; i < kCases; ++i) {
        std::vector<std::string> log;
        const std::string text = mutator.mutate(seeds[static_cast<std::size_t>(i) % seeds.size()], log);
        try {
            const Model model = parseModel(text);
            ++accepted;
            const std::string canonical = serializeModel(model);
            EXPECT_EQ(serializeModel(parseModel(canonical)), canonical)
                << "case " << i << ": " << joined(log);
        } catch (const ModelError& e) {
            ++rejected;
            EXPECT_TRUE(wellFormed(e)) << "case " << i << ": " << joined(log);
            const std::string& problem = e.problem();
            ++problems[problem.substr(0, std::min(problem.find_first_of("('0123456789"), std::size_t{24}))];
        } catch (const std::exception& e) {
            ADD_FAILURE() << "case " << i << " (" << joined(log) << "): unexpected exception: " << e.what();
        } catch (...) {
            ADD_FAILURE() << "case " << i << " (" << joined(log) << "): unexpected non-standard exception";
        }
    }
    std::cout << "[ fuzz     ] " << kCases << " mutated models: " << accepted << " accepted, " << rejected
              << " rejected\n";
    for (const auto& [problem, count] : problems) {
        std::cout << "[ fuzz     ]   " << count << " x " << problem << "\n";
    }
    RecordProperty("accepted", accepted);
    RecordProperty("rejected", rejected);
    EXPECT_EQ(accepted + rejected, kCases);
    // both outcomes must be well represented, or the mutations miss the parser's interesting parts
    EXPECT_GT(accepted, kCases / 20);
    EXPECT_GT(rejected, kCases / 2);
}

// A value quoted in a message keeps the message on one line (a name may hold a newline).
TEST(ModelFuzz, QuotedValuesWithControlCharactersStayOnOneLine) {
    std::string text = readText(kSourceDir / "samples" / "simple-catenary.json");
    const std::string role = "\"role\": \"messenger\"";
    const std::size_t at = text.find(role);
    ASSERT_NE(at, std::string::npos);
    text.replace(at, role.size(), "\"role\": \"line\\nbreak\\u0001\"");
    try {
        parseModel(text);
        FAIL() << "an unknown role was accepted";
    } catch (const ModelError& e) {
        EXPECT_TRUE(wellFormed(e));
        EXPECT_NE(std::string(e.what()).find("'line\\nbreak\\x01'"), std::string::npos) << e.what();
    }
}

TEST(ModelFuzz, EveryTruncationIsRejectedCleanly) {
    const std::string text = readText(kSourceDir / "samples" / "model-problem-1.json");
    ASSERT_FALSE(text.empty());
    // all proper prefixes; the last ones differ from the full text only by trailing white space
    const std::size_t end = text.find_last_not_of(" \n\r\t");
    for (std::size_t n = 0; n < end + 1; ++n) {
        try {
            parseModel(text.substr(0, n));
            ADD_FAILURE() << "prefix of " << n << " bytes was accepted";
        } catch (const ModelError& e) {
            EXPECT_TRUE(wellFormed(e));
            EXPECT_EQ(e.path(), "") << "prefix of " << n << " bytes";
        }
    }
}

} // namespace
} // namespace catenary
