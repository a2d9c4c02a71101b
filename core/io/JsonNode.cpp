#include "io/JsonNode.h"

#include "util/JsonText.h"
#include "util/NumberText.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdio>

namespace catenary::json {

namespace {

// Edit distance of two short keys (insertions, deletions, substitutions).
std::size_t editDistance(std::string_view a, std::string_view b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) {
        row[j] = j;
    }
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t up = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
            diagonal = up;
        }
    }
    return row[b.size()];
}

} // namespace

// A value quoted in a message, control characters escaped so that the message stays one line.
std::string inQuotes(std::string_view text) {
    std::string out = "'";
    for (const char c : text) {
        const auto u = static_cast<unsigned char>(c);
        if (c == '\n') {
            out += "\\n";
        } else if (c == '\r') {
            out += "\\r";
        } else if (c == '\t') {
            out += "\\t";
        } else if (u < 0x20 || u == 0x7f) {
            char hex[8];
            std::snprintf(hex, sizeof hex, "\\x%02x", u);
            out += hex;
        } else {
            out += c;
        }
    }
    return out + "'";
}

// " (did you mean "tension_N"?)" for a typo or a missing unit suffix, else the keys allowed here.
std::string keyHint(const std::string& key, const std::vector<std::string_view>& allowed) {
    std::string_view best;
    std::size_t bestDistance = 3; // at most 2 edits
    for (std::string_view candidate : allowed) {
        const bool unitSuffix = candidate.size() > key.size() && candidate.substr(0, key.size()) == key &&
                                candidate[key.size()] == '_';
        const std::size_t d = unitSuffix ? 1 : editDistance(key, candidate);
        if (d < bestDistance) {
            bestDistance = d;
            best = candidate;
        }
    }
    if (!best.empty()) {
        return " (did you mean " + inQuotes(std::string(best)) + "?)";
    }
    if (allowed.empty() || allowed.size() > 16) {
        return {};
    }
    std::string list;
    for (std::string_view candidate : allowed) {
        list += (list.empty() ? "" : ", ") + std::string(candidate);
    }
    return " (allowed here: " + list + ")";
}


std::string child(const std::string& path, std::string_view key) {
    return path + "/" + jsonPointerToken(key);
}

std::string child(const std::string& path, std::size_t index) {
    return path + "/" + std::to_string(index);
}

[[noreturn]] void fail(const std::string& path, const std::string& problem) {
    throw ModelError(path, problem);
}

const char* describeType(const Json& value) {
    switch (value.type()) {
    case Json::value_t::null:
        return "null";
    case Json::value_t::boolean:
        return "a boolean";
    case Json::value_t::number_integer:
    case Json::value_t::number_unsigned:
    case Json::value_t::number_float:
        return "a number";
    case Json::value_t::string:
        return "a string";
    case Json::value_t::array:
        return "an array";
    case Json::value_t::object:
        return "an object";
    case Json::value_t::binary:
    case Json::value_t::discarded:
        break;
    }
    return "an unsupported value";
}

std::string Bound::describe() const {
    if (hi == kInf) {
        return (loOpen ? "> " : ">= ") + formatNumber(lo);
    }
    if (lo == -kInf) {
        return (hiOpen ? "< " : "<= ") + formatNumber(hi);
    }
    return std::string("in ") + (loOpen ? "(" : "[") + formatNumber(lo) + ", " + formatNumber(hi) +
           (hiOpen ? ")" : "]");
}

void checkNumber(const std::string& path, double value, const Bound& bound) {
    if (!std::isfinite(value)) {
        fail(path, "must be a finite number (got " + formatNumber(value) + ")");
    }
    if (!bound.contains(value)) {
        fail(path, "must be " + bound.describe() + " (got " + formatNumber(value) + ")");
    }
}

void Node::expect(bool ok, const char* what) const {
    if (!ok) {
        fail(std::string("expected ") + what + " (got " + describeType(*m_value) + ")");
    }
}

double Node::number(const Bound& bound) const {
    expect(m_value->is_number(), "a number");
    const double value = m_value->get<double>();
    checkNumber(m_path, value, bound);
    return value;
}

int Node::integer(const Bound& bound) const {
    expect(m_value->is_number(), "an integer");
    const double value = m_value->get<double>();
    if (std::floor(value) != value) {
        fail("expected an integer (got " + formatNumber(value) + ")");
    }
    if (value < double(INT_MIN) || value > double(INT_MAX)) {
        fail("integer out of range (got " + formatNumber(value) + ")");
    }
    checkNumber(m_path, value, bound);
    return static_cast<int>(value);
}

bool Node::boolean() const {
    expect(m_value->is_boolean(), "true or false");
    return m_value->get<bool>();
}

const std::string& Node::string() const {
    expect(m_value->is_string(), "a string");
    return m_value->get_ref<const std::string&>();
}

std::vector<Node> Node::items() const {
    expect(m_value->is_array(), "an array");
    std::vector<Node> nodes;
    nodes.reserve(m_value->size());
    for (std::size_t i = 0; i < m_value->size(); ++i) {
        nodes.emplace_back((*m_value)[i], child(m_path, i));
    }
    return nodes;
}

std::vector<double> Node::numbers(const Bound& bound) const {
    std::vector<double> values;
    for (const Node& item : items()) {
        values.push_back(item.number(bound));
    }
    return values;
}

std::vector<std::string> Node::strings() const {
    std::vector<std::string> values;
    for (const Node& item : items()) {
        values.push_back(item.string());
    }
    return values;
}

ObjectReader::ObjectReader(const Node& node) : m_node(node) {
    node.expect(node.json().is_object(), "an object");
}

std::optional<Node> ObjectReader::find(std::string_view key) const {
    const auto it = m_node.json().find(std::string(key));
    if (it == m_node.json().end()) {
        return std::nullopt;
    }
    return Node(*it, child(path(), key));
}

Node ObjectReader::require(std::string_view key) const {
    std::optional<Node> node = find(key);
    if (!node) {
        fail("missing key " + inQuotes(key));
    }
    return *node;
}

void ObjectReader::checkKeys(const std::vector<std::string_view>& allowed, const std::vector<std::string_view>& known,
                             const std::string& variant) const {
    const auto has = [](const std::vector<std::string_view>& keys, const std::string& key) {
        return std::find(keys.begin(), keys.end(), key) != keys.end();
    };
    for (auto it = m_node.json().begin(); it != m_node.json().end(); ++it) {
        if (has(allowed, it.key())) {
            continue;
        }
        const std::string keyPath = child(path(), it.key());
        if (has(known, it.key())) {
            throw ModelError(keyPath, "not allowed for " + variant);
        }
        throw ModelError(keyPath, "unknown key" + keyHint(it.key(), allowed));
    }
}

std::vector<std::pair<std::string, Node>> ObjectReader::entries() const {
    std::vector<std::pair<std::string, Node>> result;
    for (auto it = m_node.json().begin(); it != m_node.json().end(); ++it) {
        result.emplace_back(it.key(), Node(it.value(), child(path(), it.key())));
    }
    return result;
}

} // namespace catenary::json
