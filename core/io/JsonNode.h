#pragma once
// Typed reading of a parsed JSON document (see io/JsonParse.h) for the project's input files:
// models, studies and ranges. Every value carries its JSON pointer, so that each error names
// the exact place ("/sections/0/wires/1/tension_N: must be >= 1 (got 0)").

#include "io/ModelError.h"

#include <array>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace catenary::json {

// Ordered so that iteration follows the file: the first problem reported is the first in the text.
using Json = nlohmann::ordered_json;

inline constexpr double kInf = std::numeric_limits<double>::infinity();

// A value quoted in a message, control characters escaped so that the message stays one line.
std::string inQuotes(std::string_view text);

// " (did you mean "tension_N"?)" for a typo or a missing unit suffix, else the keys allowed here.
std::string keyHint(const std::string& key, const std::vector<std::string_view>& allowed);

// "a number", "an object", ... for "expected X (got Y)".
const char* describeType(const Json& value);

// JSON pointer of a member or an item of the container at `path`.
std::string child(const std::string& path, std::string_view key);
std::string child(const std::string& path, std::size_t index);

[[noreturn]] void fail(const std::string& path, const std::string& problem);

// The accepted range of a number; either end may be open or infinite.
struct Bound {
    double lo = -kInf;
    double hi = kInf;
    bool loOpen = false;
    bool hiOpen = false;

    bool contains(double v) const { return (loOpen ? v > lo : v >= lo) && (hiOpen ? v < hi : v <= hi); }
    std::string describe() const; // ">= 1", "in (0, 1]"
};

inline constexpr Bound kAnyValue{};

// Throws ModelError at `path` for a value that is not finite or outside `bound`.
void checkNumber(const std::string& path, double value, const Bound& bound);

// An enumerator and its name in a file.
template <class E> struct Named {
    E value;
    std::string_view name;
};

template <class E, std::size_t N> std::string_view nameOf(E value, const std::array<Named<E>, N>& names) {
    for (const Named<E>& named : names) {
        if (named.value == value) {
            return named.name;
        }
    }
    return {};
}

// "'a', 'b' or 'c'"
template <class Range, class NameOf> std::string alternatives(const Range& range, NameOf name) {
    std::string text;
    const std::size_t n = std::size(range);
    std::size_t i = 0;
    for (const auto& item : range) {
        if (i > 0) {
            text += (i + 1 == n) ? " or " : ", ";
        }
        text += inQuotes(name(item));
        ++i;
    }
    return text;
}

template <class E, std::size_t N> std::string alternatives(const std::array<Named<E>, N>& names) {
    return alternatives(names, [](const Named<E>& named) { return named.name; });
}

// A value in memory that has no name (an enumerator cast from a bad int).
template <class E, std::size_t N>
void checkChoice(const std::string& path, E value, const std::array<Named<E>, N>& names) {
    if (nameOf(value, names).empty()) {
        fail(path, "invalid value " + std::to_string(static_cast<int>(value)) + " (expected " +
                       alternatives(names) + ")");
    }
}

// A JSON value together with its JSON pointer.
class Node {
public:
    Node(const Json& value, std::string path) : m_value(&value), m_path(std::move(path)) {}

    const Json& json() const { return *m_value; }
    const std::string& path() const { return m_path; }
    [[noreturn]] void fail(const std::string& problem) const { throw ModelError(m_path, problem); }

    // "expected <what> (got <type>)" unless `ok`.
    void expect(bool ok, const char* what) const;

    double number(const Bound& bound) const;
    int integer(const Bound& bound) const;
    bool boolean() const;
    const std::string& string() const;

    template <class E, std::size_t N> E choice(const std::array<Named<E>, N>& names) const {
        const std::string& text = string();
        for (const Named<E>& named : names) {
            if (named.name == text) {
                return named.value;
            }
        }
        fail("unknown value " + inQuotes(text) + " (expected " + alternatives(names) + ")");
    }

    std::vector<Node> items() const; // of an array
    std::vector<double> numbers(const Bound& bound) const;
    std::vector<std::string> strings() const;

private:
    const Json* m_value;
    std::string m_path;
};

// An object being read: looks up keys and rejects keys that do not belong to it.
class ObjectReader {
public:
    explicit ObjectReader(const Node& node);

    const std::string& path() const { return m_node.path(); }
    [[noreturn]] void fail(const std::string& problem) const { m_node.fail(problem); }

    std::optional<Node> find(std::string_view key) const;
    Node require(std::string_view key) const; // "missing key 'k'" at the object's path

    // Every key must be in `allowed`. A key in `known` but not in `allowed` belongs to another
    // variant of the object (another support type, ...); `variant` names the chosen one.
    void checkKeys(const std::vector<std::string_view>& allowed, const std::vector<std::string_view>& known = {},
                   const std::string& variant = {}) const;

    std::vector<std::pair<std::string, Node>> entries() const;

private:
    Node m_node;
};

} // namespace catenary::json
