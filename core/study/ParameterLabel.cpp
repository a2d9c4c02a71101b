#include "study/ParameterLabel.h"

#include <array>
#include <cctype>
#include <nlohmann/json.hpp>
#include <utility>

namespace catenary::study {
namespace {

using Json = nlohmann::ordered_json;

// Unit suffixes of the model's keys, the longer ones first so that "_N_per_m" wins over "_m".
constexpr std::array<std::pair<const char*, const char*>, 19> kUnits = {{
    {"_Ns2_per_m2", "N s²/m²"},
    {"_m_per_s2", "m/s²"},
    {"_kg_per_m", "kg/m"},
    {"_Ns_per_m", "N s/m"},
    {"_N_per_m", "N/m"},
    {"_m_per_s", "m/s"},
    {"_percent", "%"},
    {"_per_s", "1/s"},
    {"_km_h", "km/h"},
    {"_Nm2", "N m²"},
    {"_deg", "°"},
    {"_rad", "rad"},
    {"_Ns", "N s"},
    {"_Hz", "Hz"},
    {"_kg", "kg"},
    {"_mm", "mm"},
    {"_N", "N"},
    {"_m", "m"},
    {"_s", "s"},
}};

// The unit suffix of `key` (with its underscore) and its unit; {"", ""} for none.
std::pair<std::string, std::string> unitSuffix(const std::string& key) {
    for (const auto& [suffix, unit] : kUnits) {
        const std::string s(suffix);
        if (key.size() > s.size() && key.ends_with(s)) {
            return {s, unit};
        }
    }
    return {};
}

std::string spaced(std::string text) {
    for (char& c : text) {
        if (c == '_') {
            c = ' ';
        }
    }
    return text;
}

bool isIndex(const std::string& token) {
    if (token.empty()) {
        return false;
    }
    for (char c : token) {
        if (std::isdigit(static_cast<unsigned char>(c)) == 0) {
            return false;
        }
    }
    return true;
}

// "droppers" -> "dropper", "pantograph_models" -> "pantograph model", "lift_table" -> "lift table".
std::string singular(const std::string& collection) {
    std::string words = spaced(collection);
    if (words.size() > 2 && words.back() == 's' && words[words.size() - 2] != 's') {
        words.pop_back();
    }
    return words;
}

// The reference tokens of a JSON pointer with ~1 and ~0 decoded; nullopt if it is not one.
std::optional<std::vector<std::string>> tokens(const std::string& pointer) {
    if (pointer.empty() || pointer.front() != '/') {
        return std::nullopt;
    }
    std::vector<std::string> out;
    std::string current;
    for (std::size_t i = 1; i <= pointer.size(); ++i) {
        if (i == pointer.size() || pointer[i] == '/') {
            out.push_back(current);
            current.clear();
        } else if (pointer[i] == '~') {
            if (i + 1 >= pointer.size() || (pointer[i + 1] != '0' && pointer[i + 1] != '1')) {
                return std::nullopt;
            }
            current += pointer[i + 1] == '0' ? '~' : '/';
            ++i;
        } else {
            current += pointer[i];
        }
    }
    return out;
}

std::string escaped(const std::string& token) {
    std::string out;
    for (char c : token) {
        out += c == '~' ? std::string("~0") : c == '/' ? std::string("~1") : std::string(1, c);
    }
    return out;
}

void collect(const Json& node, const std::string& pointer, std::vector<NumericKey>& keys) {
    if (node.is_object()) {
        for (auto it = node.begin(); it != node.end(); ++it) {
            const std::string child = pointer + "/" + escaped(it.key());
            if (it->is_number()) {
                keys.push_back({child, parameterLabel(child), it->get<double>()});
            } else {
                collect(*it, child, keys);
            }
        }
    } else if (node.is_array()) {
        for (std::size_t i = 0; i < node.size(); ++i) {
            if (node[i].is_object() || node[i].is_array()) {
                collect(node[i], pointer + "/" + std::to_string(i), keys);
            }
        }
    }
}

} // namespace

std::string keyUnit(const std::string& key) { return unitSuffix(key).second; }

std::string keyWords(const std::string& key) {
    const std::string suffix = unitSuffix(key).first;
    return spaced(key.substr(0, key.size() - suffix.size()));
}

std::string parameterLabel(const std::string& pointer) {
    const auto parts = tokens(pointer);
    if (!parts || parts->empty() || parts->back().empty()) {
        return pointer;
    }
    const std::vector<std::string>& t = *parts;
    const std::string& key = t.back();
    // The item holding the key: the names after the last array item ("supports/ends"), or the
    // item itself ("droppers/0": a dropper) when the key is a member of it.
    std::size_t first = 0; // of the names after the last array index
    for (std::size_t j = t.size() - 1; j-- > 0;) {
        if (isIndex(t[j])) {
            first = j + 1;
            break;
        }
    }
    std::string context;
    for (std::size_t j = first; j + 1 < t.size(); ++j) {
        context += (context.empty() ? "" : " ") + (t[j] == "supports" ? std::string("support") : spaced(t[j]));
    }
    if (context.empty() && first >= 2) {
        context = singular(t[first - 2]);
    }
    std::string label = context.empty() ? keyWords(key) : context + " " + keyWords(key);
    const std::string unit = keyUnit(key);
    if (!unit.empty()) {
        label += " [" + unit + "]";
    }
    return label;
}

std::vector<NumericKey> numericKeys(const std::string& canonicalJson) {
    std::vector<NumericKey> keys;
    collect(Json::parse(canonicalJson), "", keys);
    return keys;
}

std::optional<double> numberAt(const std::string& canonicalJson, const std::string& pointer) {
    try {
        const Json doc = Json::parse(canonicalJson);
        const Json::json_pointer p(pointer);
        if (!doc.contains(p) || !doc.at(p).is_number()) {
            return std::nullopt;
        }
        return doc.at(p).get<double>();
    } catch (const Json::exception&) {
        return std::nullopt;
    }
}

} // namespace catenary::study
