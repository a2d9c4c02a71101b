#include "study/ModelDiff.h"

#include "study/ParameterLabel.h"
#include "util/NumberText.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <map>

namespace catenary::study {

namespace {

using Json = nlohmann::ordered_json;

// A leaf value as the table shows it: numbers in their shortest exact form, texts unquoted,
// arrays of plain values as one list.
// A number as a designer writes it: whole values below 1e7 in full (200000, not 2e+05), very
// large or small ones as 1.16e7 or 2.5e-4, the others in their shortest exact form.
std::string numberText(double v) {
    const double a = std::abs(v);
    if (v == std::round(v) && a < 1e7) {
        return std::to_string(static_cast<long long>(v));
    }
    if (std::isfinite(v) && (a >= 1e7 || (a > 0.0 && a < 1e-3))) {
        const int exponent = static_cast<int>(std::floor(std::log10(a)));
        const double mantissa = std::round(v / std::pow(10.0, exponent) * 1e6) / 1e6;
        return formatNumber(mantissa) + "e" + std::to_string(exponent);
    }
    return formatNumber(v);
}

std::string valueText(const Json& value) {
    if (value.is_number()) {
        return numberText(value.get<double>());
    }
    if (value.is_string()) {
        return value.get<std::string>();
    }
    if (value.is_boolean()) {
        return value.get<bool>() ? "true" : "false";
    }
    if (value.is_null()) {
        return "null";
    }
    if (value.is_array()) {
        std::string text = "[";
        for (std::size_t i = 0; i < value.size(); ++i) {
            text += (i ? ", " : "") + valueText(value[i]);
        }
        return text + "]";
    }
    return value.dump();
}

bool plainArray(const Json& value) {
    return value.is_array() && std::none_of(value.begin(), value.end(), [](const Json& v) {
               return v.is_object() || v.is_array();
           });
}

std::string escapeToken(const std::string& key) {
    std::string out;
    for (char c : key) {
        out += c == '~' ? std::string("~0") : c == '/' ? std::string("~1") : std::string(1, c);
    }
    return out;
}

// Every leaf of `value` below `pointer` into `leaves` (pointer -> text), in document order.
void flatten(const Json& value, const std::string& pointer, std::vector<std::pair<std::string, std::string>>& leaves) {
    if (value.is_object() && !value.empty()) {
        for (auto it = value.begin(); it != value.end(); ++it) {
            flatten(it.value(), pointer + "/" + escapeToken(it.key()), leaves);
        }
    } else if (value.is_array() && !plainArray(value)) {
        for (std::size_t i = 0; i < value.size(); ++i) {
            flatten(value[i], pointer + "/" + std::to_string(i), leaves);
        }
    } else {
        leaves.emplace_back(pointer, valueText(value));
    }
}

} // namespace

std::vector<InputDifference> modelDifferences(const std::vector<std::string>& canonicalJsons) {
    std::vector<std::string> order;                                 // pointers in first-seen order
    std::map<std::string, std::vector<std::string>> values;        // pointer -> value per model
    const std::size_t n = canonicalJsons.size();
    for (std::size_t m = 0; m < n; ++m) {
        Json json = Json::parse(canonicalJsons[m]);
        json.erase("name");
        json.erase("description");
        json.erase("data_sources"); // the sources of the values, not inputs
        json.erase("format");
        json.erase("version");
        std::vector<std::pair<std::string, std::string>> leaves;
        flatten(json, "", leaves);
        for (auto& [pointer, text] : leaves) {
            auto [it, added] = values.try_emplace(pointer, std::vector<std::string>(n, "—"));
            if (added) {
                order.push_back(pointer);
            }
            it->second[m] = std::move(text);
        }
    }
    std::vector<InputDifference> out;
    for (const std::string& pointer : order) {
        const std::vector<std::string>& v = values[pointer];
        if (std::all_of(v.begin(), v.end(), [&](const std::string& s) { return s == v.front(); })) {
            continue;
        }
        InputDifference d;
        d.pointer = pointer;
        d.label = parameterLabel(pointer);
        d.unit = keyUnit(pointer.substr(pointer.rfind('/') + 1));
        d.name = d.label;
        const std::string suffix = " [" + d.unit + "]";
        if (!d.unit.empty() && d.name.size() > suffix.size() &&
            d.name.compare(d.name.size() - suffix.size(), suffix.size(), suffix) == 0) {
            d.name.resize(d.name.size() - suffix.size());
        }
        d.values = v;
        out.push_back(std::move(d));
    }
    return out;
}

std::string differenceSummary(const std::vector<InputDifference>& differences, std::size_t index,
                              std::size_t maxItems) {
    std::string text;
    std::size_t shown = 0;
    for (const InputDifference& d : differences) {
        if (index >= d.values.size()) {
            continue;
        }
        if (shown == maxItems) {
            return text + " (+" + std::to_string(differences.size() - shown) + " more)";
        }
        text += (shown ? ", " : "") + d.name + " " + d.values[index] + (d.unit.empty() ? "" : " " + d.unit);
        ++shown;
    }
    return text;
}

} // namespace catenary::study
