#include "io/ModelIO.h"

#include "util/JsonText.h"
#include "io/InputFile.h"
#include "io/JsonParse.h"

#include "io/ModelError.h"
#include "io/ProjectIO.h"
#include "io/RunBounds.h"
#include "util/AtomicFile.h"

#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <sstream>
#include <string_view>
#include <tuple>
#include <type_traits>
#include <variant>
#include <vector>

namespace catenary {
namespace {

// Ordered so that iteration follows the file: the first problem reported is the first in the text.
using Json = nlohmann::ordered_json;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kMaxSpansPerSection = 10000;  // guards the span expansion against absurd counts
constexpr double kPositionTolerance = 1e-6; // m, dropper positions closer than this coincide
constexpr double kHeightTolerance = 1e-9;   // m, allowance for rounding in the height checks
constexpr double kDefaultCourant = 0.5;
constexpr std::size_t kLineWidth = 100; // serializer: short scalar containers stay on one line

constexpr double kKmPerHourPerMetrePerSecond = 3.6; // the format gives train speeds in km/h

// ------------------------------------------------------------------------------------------------
// Text helpers

std::string formatNumber(double value) {
    std::array<char, 32> buffer{};
    const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
    return std::string(buffer.data(), result.ptr);
}

// A computed value (a height difference, a section end) in a message: 12 digits hide the
// rounding of the arithmetic (6.5 - 5.3 = 1.2000000000000002).
std::string formatDerived(double value) {
    std::array<char, 32> buffer{};
    const auto result =
        std::to_chars(buffer.data(), buffer.data() + buffer.size(), value, std::chars_format::general, 12);
    return std::string(buffer.data(), result.ptr);
}

// Speeds: km/h in the file, m/s in memory.
double metresPerSecond(double kilometresPerHour) {
    return kilometresPerHour / kKmPerHourPerMetrePerSecond;
}

// The km/h value written for a speed in m/s: the shortest decimal that converts back to exactly
// `speed`, so that a model read from text round-trips (250 km/h stays "250"). Speeds that no
// double in km/h reaches exactly (possible for a model built in memory) get the nearest one.
double kilometresPerHour(double speed) {
    const double guess = speed * kKmPerHourPerMetrePerSecond;
    if (!std::isfinite(guess)) {
        return guess;
    }
    std::array<char, 32> buffer{};
    for (int digits = 1; digits <= std::numeric_limits<double>::max_digits10; ++digits) {
        const auto written = std::to_chars(buffer.data(), buffer.data() + buffer.size(), guess,
                                           std::chars_format::general, digits);
        double candidate = 0.0;
        std::from_chars(buffer.data(), written.ptr, candidate);
        if (metresPerSecond(candidate) == speed) {
            return candidate;
        }
    }
    double up = guess;
    double down = guess;
    for (int step = 0; step < 4; ++step) {
        up = std::nextafter(up, kInf);
        if (metresPerSecond(up) == speed) {
            return up;
        }
        down = std::nextafter(down, -kInf);
        if (metresPerSecond(down) == speed) {
            return down;
        }
    }
    return guess;
}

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


// ------------------------------------------------------------------------------------------------
// Value ranges

struct Bound {
    double lo = -kInf;
    double hi = kInf;
    bool loOpen = false;
    bool hiOpen = false;

    bool contains(double v) const { return (loOpen ? v > lo : v >= lo) && (hiOpen ? v < hi : v <= hi); }

    std::string describe() const {
        if (hi == kInf) {
            return (loOpen ? "> " : ">= ") + formatNumber(lo);
        }
        if (lo == -kInf) {
            return (hiOpen ? "< " : "<= ") + formatNumber(hi);
        }
        return std::string("in ") + (loOpen ? "(" : "[") + formatNumber(lo) + ", " + formatNumber(hi) +
               (hiOpen ? ")" : "]");
    }
};

constexpr Bound kAnyValue{};
constexpr Bound kPositive{0.0, kInf, true, false};
constexpr Bound kNonNegative{0.0, kInf, false, false};
constexpr Bound kFraction{0.0, 1.0, true, false};      // (0, 1]
constexpr Bound kUnitInterval{0.0, 1.0, false, false}; // [0, 1]
constexpr Bound kAtLeastHalf{0.5, kInf, false, false};
constexpr Bound kAtLeastOne{1.0, kInf, false, false};
constexpr Bound kStagger{-1.0, 1.0, false, false}; // m
constexpr Bound kSpanCount{1.0, double(kMaxSpansPerSection), false, false};
constexpr Bound kSupportHeightOffset{-5.0, 5.0, false, false}; // m

// Physical bounds (docs/model-format.md "Bounds"): wide enough for every real line, narrow
// enough that values like 1e308 or 1e-300 are refused here instead of failing in the solvers.
constexpr Bound kCoordinate{-1e6, 1e6, false, false};       // m, positions along the track
constexpr Bound kGravity{0.0, 100.0, false, false};         // m/s^2
constexpr Bound kHeight{0.1, 30.0, false, false};           // m above rail
constexpr Bound kEncumbrance{0.0, 10.0, false, false};      // m
constexpr Bound kSpanLength{0.1, 1000.0, false, false};     // m
constexpr Bound kTension{1.0, 1e6, false, false};           // N
constexpr Bound kWireMass{1e-3, 100.0, false, false};       // kg/m
constexpr Bound kMassPerLength{0.0, 100.0, false, false};   // kg/m, droppers and truss members
constexpr Bound kWireEA{1e3, 1e10, false, false};           // N
constexpr Bound kLinkEA{1e2, 1e12, false, false};           // N, droppers and truss members
constexpr Bound kBending{0.0, 1e6, false, false};           // N m^2
constexpr Bound kPresag{0.0, 5.0, false, false};            // m
constexpr Bound kDampingRate{0.0, 1e4, false, false};       // 1/s
constexpr Bound kClampMass{0.0, 20.0, false, false};        // kg
constexpr Bound kSupportStiffness{1.0, 1e10, false, false}; // N/m
constexpr Bound kSupportDamping{0.0, 1e8, false, false};    // N s/m
constexpr Bound kSupportMass{0.0, 1000.0, false, false};    // kg
constexpr Bound kLoadForce{-1e4, 1e4, false, false};        // N
constexpr Bound kLoadImpulse{-1e3, 1e3, false, false};      // N s
constexpr Bound kLoadSpeed{1e-3, 300.0, false, false};      // m/s
constexpr Bound kEventTime{0.0, 86400.0, false, false};     // s
constexpr Bound kRayleighBeta{0.0, 1.0, false, false};      // s
constexpr Bound kElementLength{1e-3, 1000.0, false, false}; // m
constexpr Bound kAccuracy{1e-4, 0.5, false, false};        // relative: 0.01 % ... 50 %
constexpr Bound kDuration{1e-6, 86400.0, false, false};     // s
constexpr Bound kSampleRate{1e-3, 1e6, false, false};       // Hz
constexpr Bound kFrameRate{0.0, 1000.0, false, false};      // Hz
constexpr Bound kSlackIterations{1.0, 1000.0, false, false};
constexpr Bound kStageMass{1e-3, 1000.0, false, false};       // kg
constexpr Bound kStageStiffness{0.0, 1e8, false, false};      // N/m
constexpr Bound kStageDamping{0.0, 1e6, false, false};        // N s/m
constexpr Bound kPantographForce{0.0, 1e4, false, false};     // N, friction and static push
constexpr Bound kLiftCoefficient{-10.0, 10.0, false, false};  // N s^2/m^2
constexpr Bound kLiftForce{-1e4, 1e4, false, false};          // N
constexpr Bound kContactStiffness{1.0, 1e9, false, false};    // N/m
constexpr Bound kHeadHalfWidth{1e-3, 5.0, false, false};      // m
constexpr Bound kFrictionSmoothing{1e-6, 10.0, false, false}; // m/s
constexpr Bound kTrainSpeed{0.0, 1000.0, false, false};       // km/h
constexpr Bound kOffset{-1e5, 1e5, false, false};             // m
constexpr Bound kHistogramBin{1e-3, 1e5, false, false};       // N
constexpr Bound kFilterFrequency{0.0, 1e5, false, false};     // Hz
constexpr Bound kAnchorOffset{-1000.0, 1000.0, false, false}; // m, truss anchor from the wire point

void checkNumber(const std::string& path, double value, const Bound& bound) {
    if (!std::isfinite(value)) {
        fail(path, "must be a finite number (got " + formatNumber(value) + ")");
    }
    if (!bound.contains(value)) {
        fail(path, "must be " + bound.describe() + " (got " + formatNumber(value) + ")");
    }
}

// ------------------------------------------------------------------------------------------------
// Enumerations and their names in the format

template <class E> struct Named {
    E value;
    std::string_view name;
};

constexpr std::array<Named<WireRole>, 4> kWireRoles{{{WireRole::Messenger, "messenger"},
                                                     {WireRole::Contact, "contact"},
                                                     {WireRole::Stitch, "stitch"},
                                                     {WireRole::Auxiliary, "auxiliary"}}};
constexpr std::array<Named<Tensioning>, 2> kTensionings{
    {{Tensioning::Automatic, "automatic"}, {Tensioning::Fixed, "fixed"}}};
constexpr std::array<Named<SupportKind>, 3> kSupportKinds{
    {{SupportKind::Fixed, "fixed"}, {SupportKind::Spring, "spring"}, {SupportKind::Truss, "truss"}}};
constexpr std::array<Named<LoadKind>, 4> kLoadKinds{{{LoadKind::StaticPoint, "static-point"},
                                                     {LoadKind::Released, "released"},
                                                     {LoadKind::Impulse, "impulse"},
                                                     {LoadKind::Moving, "moving"}}};
constexpr std::array<Named<DampingModel>, 3> kDampingModels{
    {{DampingModel::None, "none"}, {DampingModel::Rayleigh, "rayleigh"}, {DampingModel::Viscous, "viscous"}}};
constexpr std::array<Named<MassMatrix>, 2> kMassMatrices{
    {{MassMatrix::Consistent, "consistent"}, {MassMatrix::Lumped, "lumped"}}};
constexpr std::array<Named<StaticMethod>, 2> kStaticMethods{
    {{StaticMethod::Newton, "newton"}, {StaticMethod::FixedPoint, "fixed-point"}}};
constexpr std::array<Named<Plane>, 2> kPlanes{{{Plane::Full3D, "3d"}, {Plane::Vertical, "vertical"}}};
constexpr std::array<Named<Formulation>, 2> kFormulations{
    {{Formulation::Full, "full"}, {Formulation::Transverse, "transverse"}}};

// Integrator objects: {"scheme": "newmark", "beta", "gamma"} or {"scheme": "generalized-alpha", "rho_inf"}.
enum class Scheme { Newmark, GeneralizedAlpha };
constexpr std::array<Named<Scheme>, 2> kSchemes{
    {{Scheme::Newmark, "newmark"}, {Scheme::GeneralizedAlpha, "generalized-alpha"}}};
constexpr std::array<std::string_view, 4> kIntegratorNames{"trapezoidal", "newmark-0.3025-0.6",
                                                           "newmark-dissipative", "generalized-alpha-0.1"};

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

template <class E, std::size_t N>
void checkChoice(const std::string& path, E value, const std::array<Named<E>, N>& names) {
    if (nameOf(value, names).empty()) {
        fail(path, "invalid value " + std::to_string(static_cast<int>(value)) + " (expected " +
                       alternatives(names) + ")");
    }
}

// Bit of a variant kind (support type, load type, ...) in Field::requiredFor / Field::usedBy.
template <class E> constexpr unsigned bit(E kind) {
    return 1u << static_cast<unsigned>(kind);
}

constexpr unsigned kAllKinds = ~0u;

// ------------------------------------------------------------------------------------------------
// Reading: a JSON value together with its JSON pointer

class Node {
public:
    Node(const Json& value, std::string path) : m_value(&value), m_path(std::move(path)) {}

    const Json& json() const { return *m_value; }
    const std::string& path() const { return m_path; }
    [[noreturn]] void fail(const std::string& problem) const { throw ModelError(m_path, problem); }

    void expect(bool ok, const char* what) const {
        if (!ok) {
            fail(std::string("expected ") + what + " (got " + describeType(*m_value) + ")");
        }
    }

    double number(const Bound& bound) const {
        expect(m_value->is_number(), "a number");
        const double value = m_value->get<double>();
        checkNumber(m_path, value, bound);
        return value;
    }

    int integer(const Bound& bound) const {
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

    bool boolean() const {
        expect(m_value->is_boolean(), "true or false");
        return m_value->get<bool>();
    }

    const std::string& string() const {
        expect(m_value->is_string(), "a string");
        return m_value->get_ref<const std::string&>();
    }

    template <class E, std::size_t N> E choice(const std::array<Named<E>, N>& names) const {
        const std::string& text = string();
        for (const Named<E>& named : names) {
            if (named.name == text) {
                return named.value;
            }
        }
        fail("unknown value " + inQuotes(text) + " (expected " + alternatives(names) + ")");
    }

    std::vector<Node> items() const {
        expect(m_value->is_array(), "an array");
        std::vector<Node> nodes;
        nodes.reserve(m_value->size());
        for (std::size_t i = 0; i < m_value->size(); ++i) {
            nodes.emplace_back((*m_value)[i], child(m_path, i));
        }
        return nodes;
    }

    std::vector<double> numbers(const Bound& bound) const {
        std::vector<double> values;
        for (const Node& item : items()) {
            values.push_back(item.number(bound));
        }
        return values;
    }

    std::vector<std::string> strings() const {
        std::vector<std::string> values;
        for (const Node& item : items()) {
            values.push_back(item.string());
        }
        return values;
    }

private:
    const Json* m_value;
    std::string m_path;
};

// An object being read: looks up keys and rejects keys that do not belong to it.
class ObjectReader {
public:
    explicit ObjectReader(const Node& node) : m_node(node) {
        node.expect(node.json().is_object(), "an object");
    }

    const std::string& path() const { return m_node.path(); }
    [[noreturn]] void fail(const std::string& problem) const { m_node.fail(problem); }

    std::optional<Node> find(std::string_view key) const {
        const auto it = m_node.json().find(std::string(key));
        if (it == m_node.json().end()) {
            return std::nullopt;
        }
        return Node(*it, child(path(), key));
    }

    Node require(std::string_view key) const {
        std::optional<Node> node = find(key);
        if (!node) {
            fail("missing key " + inQuotes(key));
        }
        return *node;
    }

    // Every key must be in `allowed`. A key in `known` but not in `allowed` belongs to another
    // variant of the object (another support type, ...); `variant` names the chosen one.
    void checkKeys(const std::vector<std::string_view>& allowed,
                   const std::vector<std::string_view>& known = {}, const std::string& variant = {}) const {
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

    std::vector<std::pair<std::string, Node>> entries() const {
        std::vector<std::pair<std::string, Node>> result;
        for (auto it = m_node.json().begin(); it != m_node.json().end(); ++it) {
            result.emplace_back(it.key(), Node(it.value(), child(path(), it.key())));
        }
        return result;
    }

private:
    Node m_node;
};

// ------------------------------------------------------------------------------------------------
// Field tables: one entry per scalar key drives reading, range checking and writing alike.

template <class S>
using MemberPtr = std::variant<double S::*, std::optional<double> S::*, int S::*, bool S::*>;

template <class S> struct Field {
    std::string_view key;
    MemberPtr<S> member;
    Bound bound = kAnyValue;
    unsigned requiredFor = 0;    // kinds (bit mask) that must give the key
    unsigned usedBy = kAllKinds; // kinds the key belongs to
};

template <class S, std::size_t N>
std::vector<std::string_view> keysOf(const Field<S> (&fields)[N], unsigned kinds,
                                     std::initializer_list<std::string_view> extra) {
    std::vector<std::string_view> keys(extra);
    for (const Field<S>& field : fields) {
        if ((field.usedBy & kinds) != 0) {
            keys.push_back(field.key);
        }
    }
    return keys;
}

template <class S, std::size_t N>
void readFields(const ObjectReader& reader, S& target, const Field<S> (&fields)[N],
                unsigned kind = kAllKinds) {
    for (const Field<S>& field : fields) {
        if ((field.usedBy & kind) == 0) {
            continue;
        }
        const std::optional<Node> node = reader.find(field.key);
        if (!node) {
            if ((field.requiredFor & kind) != 0) {
                reader.fail("missing key " + inQuotes(field.key));
            }
            continue;
        }
        std::visit(
            [&](auto member) {
                using T = std::remove_cvref_t<decltype(target.*member)>;
                if constexpr (std::is_same_v<T, bool>) {
                    target.*member = node->boolean();
                } else if constexpr (std::is_same_v<T, int>) {
                    target.*member = node->integer(field.bound);
                } else {
                    target.*member = node->number(field.bound);
                }
            },
            field.member);
    }
}

template <class S, std::size_t N>
void checkFields(const S& source, const std::string& path, const Field<S> (&fields)[N],
                 unsigned kind = kAllKinds) {
    for (const Field<S>& field : fields) {
        if ((field.usedBy & kind) == 0) {
            continue;
        }
        std::visit(
            [&](auto member) {
                using T = std::remove_cvref_t<decltype(source.*member)>;
                if constexpr (std::is_same_v<T, std::optional<double>>) {
                    if (source.*member) {
                        checkNumber(child(path, field.key), *(source.*member), field.bound);
                    }
                } else if constexpr (!std::is_same_v<T, bool>) {
                    checkNumber(child(path, field.key), static_cast<double>(source.*member), field.bound);
                }
            },
            field.member);
    }
}

template <class S, std::size_t N>
void writeFields(Json& object, const S& source, const Field<S> (&fields)[N], unsigned kind = kAllKinds) {
    for (const Field<S>& field : fields) {
        if ((field.usedBy & kind) == 0) {
            continue;
        }
        std::visit(
            [&](auto member) {
                using T = std::remove_cvref_t<decltype(source.*member)>;
                if constexpr (std::is_same_v<T, std::optional<double>>) {
                    if (source.*member) {
                        object[std::string(field.key)] = *(source.*member);
                    }
                } else {
                    object[std::string(field.key)] = source.*member;
                }
            },
            field.member);
    }
}

// Span groups of the format ({"length_m", "count"}), expanded into SectionSpec::spanLengths.
struct SpanGroup {
    double length = 0.0; // m
    int count = 1;
};

// Integrator object parameters.
struct IntegratorParams {
    double beta = 0.25;
    double gamma = 0.5;
    double rhoInf = 1.0;
};

// Lift table points and the train as written in the format (speeds in km/h).
struct LiftPointParams {
    double speedKmh = 0.0; // km/h
    double force = 0.0;    // N
};

struct TrainParams {
    double speedKmh = 0.0; // km/h
    double start = 0.0;    // m
};

constexpr unsigned kSpring = bit(SupportKind::Spring);
constexpr unsigned kTruss = bit(SupportKind::Truss);
constexpr unsigned kStatic = bit(LoadKind::StaticPoint);
constexpr unsigned kReleased = bit(LoadKind::Released);
constexpr unsigned kImpulse = bit(LoadKind::Impulse);
constexpr unsigned kMoving = bit(LoadKind::Moving);
constexpr unsigned kRayleigh = bit(DampingModel::Rayleigh);
constexpr unsigned kNewmark = bit(Scheme::Newmark);
constexpr unsigned kGenAlpha = bit(Scheme::GeneralizedAlpha);

const Field<Model> kModelFields[] = {
    {"gravity_m_per_s2", &Model::gravity, kGravity},
};

const Field<SectionSpec> kSectionFields[] = {
    {"start_m", &SectionSpec::start, kCoordinate},
    {"contact_height_m", &SectionSpec::contactHeight, kHeight},
    {"encumbrance_m", &SectionSpec::encumbrance, kEncumbrance},
};

const Field<SpanGroup> kSpanFields[] = {
    {"length_m", &SpanGroup::length, kSpanLength, kAllKinds},
    {"count", &SpanGroup::count, kSpanCount},
};

const Field<WireSpec> kWireFields[] = {
    {"tension_N", &WireSpec::tension, kTension, kAllKinds},
    {"mass_kg_per_m", &WireSpec::massPerLength, kWireMass, kAllKinds},
    {"EA_N", &WireSpec::axialStiffness, kWireEA, kAllKinds},
    {"EI_Nm2", &WireSpec::bendingStiffness, kBending},
    {"height_m", &WireSpec::heightAtSupports, kHeight},
    {"presag_m", &WireSpec::presag, kPresag},
    {"viscous_damping_per_s", &WireSpec::viscousDamping, kDampingRate},
};

const Field<DropperSpec> kDropperFields[] = {
    {"mass_kg_per_m", &DropperSpec::massPerLength, kMassPerLength},
    {"EA_N", &DropperSpec::axialStiffness, kLinkEA, kAllKinds},
    {"clamp_mass_upper_kg", &DropperSpec::clampMassUpper, kClampMass},
    {"clamp_mass_lower_kg", &DropperSpec::clampMassLower, kClampMass},
};

const Field<SupportSpec> kSupportFields[] = {
    {"stiffness_N_per_m", &SupportSpec::stiffness, kSupportStiffness, kSpring, kSpring},
    {"damping_Ns_per_m", &SupportSpec::damping, kSupportDamping, 0, kSpring},
    {"mass_kg", &SupportSpec::mass, kSupportMass, 0, kSpring | kTruss},
};

const Field<TrussMember> kMemberFields[] = {
    {"EA_N", &TrussMember::axialStiffness, kLinkEA, kAllKinds},
    {"mass_kg_per_m", &TrussMember::massPerLength, kMassPerLength},
};

const Field<LoadSpec> kLoadFields[] = {
    {"x_m", &LoadSpec::x, kCoordinate, kStatic | kReleased | kImpulse},
    {"force_N", &LoadSpec::force, kLoadForce, kStatic | kReleased | kMoving, kStatic | kReleased | kMoving},
    {"lateral_force_N", &LoadSpec::lateralForce, kLoadForce, 0, kStatic},
    {"impulse_Ns", &LoadSpec::impulse, kLoadImpulse, kImpulse, kImpulse},
    {"speed_m_per_s", &LoadSpec::speed, kLoadSpeed, kMoving, kMoving},
    {"time_s", &LoadSpec::time, kEventTime, 0, kReleased | kImpulse | kMoving},
};

const Field<DampingSpec> kDampingFields[] = {
    {"alpha_per_s", &DampingSpec::alpha, kDampingRate, kRayleigh, kRayleigh},
    {"beta_s", &DampingSpec::beta, kRayleighBeta, kRayleigh, kRayleigh},
};

const Field<DiscretizationSpec> kDiscretizationFields[] = {
    {"max_element_length_m", &DiscretizationSpec::maxElementLength, kElementLength},
    {"accuracy", &DiscretizationSpec::accuracy, kAccuracy},
};

const Field<StaticsSpec> kStaticsFields[] = {
    {"relaxation", &StaticsSpec::relaxation, kFraction},
    {"tolerance_N", &StaticsSpec::tolerance, kPositive},
    {"max_iterations", &StaticsSpec::maxIterations, kAtLeastOne},
    {"form_finding", &StaticsSpec::formFinding},
    {"height_tolerance_m", &StaticsSpec::heightTolerance, kPositive},
    {"max_form_iterations", &StaticsSpec::maxFormIterations, kAtLeastOne},
};

const Field<DynamicsSpec> kDynamicsFields[] = {
    {"enabled", &DynamicsSpec::enabled},
    {"time_step_s", &DynamicsSpec::timeStep, kPositive},
    {"courant", &DynamicsSpec::courant, kPositive},
    {"duration_s", &DynamicsSpec::duration, kDuration},
    {"output_rate_Hz", &DynamicsSpec::outputRate, kSampleRate},
    {"frame_rate_Hz", &DynamicsSpec::frameRate, kFrameRate},
    {"dropper_slack", &DynamicsSpec::dropperSlack},
    {"max_slack_iterations", &DynamicsSpec::maxSlackIterations, kSlackIterations},
};

const Field<ProbeSpec> kProbeFields[] = {
    {"x_m", &ProbeSpec::x, kCoordinate, kAllKinds},
};

const Field<PantographStage> kStageFields[] = {
    {"mass_kg", &PantographStage::mass, kStageMass, kAllKinds},
    {"stiffness_N_per_m", &PantographStage::stiffness, kStageStiffness, kAllKinds},
    {"damping_Ns_per_m", &PantographStage::damping, kStageDamping},
    {"friction_N", &PantographStage::friction, kPantographForce},
    {"lift_coefficient_Ns2_per_m2", &PantographStage::liftCoefficient, kLiftCoefficient},
};

const Field<PantographModel> kPantographModelFields[] = {
    {"static_force_N", &PantographModel::staticForce, kPantographForce, kAllKinds},
    {"contact_stiffness_N_per_m", &PantographModel::contactStiffness, kContactStiffness},
    {"head_half_width_m", &PantographModel::headHalfWidth, kHeadHalfWidth},
    {"friction_smoothing_m_per_s", &PantographModel::frictionSmoothing, kFrictionSmoothing},
};

const Field<LiftPointParams> kLiftPointFields[] = {
    {"speed_km_h", &LiftPointParams::speedKmh, kTrainSpeed, kAllKinds},
    {"force_N", &LiftPointParams::force, kLiftForce, kAllKinds},
};

const Field<TrainParams> kTrainFields[] = {
    {"speed_km_h", &TrainParams::speedKmh, kTrainSpeed, kAllKinds},
    {"start_m", &TrainParams::start, kCoordinate},
};

const Field<PantographSpec> kPantographFields[] = {
    {"offset_m", &PantographSpec::offset, kOffset},
};

const Field<AnalysisSpec> kAnalysisFields[] = {
    {"from_m", &AnalysisSpec::from, kCoordinate},
    {"to_m", &AnalysisSpec::to, kCoordinate},
    {"sample_rate_Hz", &AnalysisSpec::sampleRate, kSampleRate},
    {"histogram_bin_N", &AnalysisSpec::histogramBin, kHistogramBin},
};

const Field<FilterSpec> kFilterFields[] = {
    {"low_Hz", &FilterSpec::low, kFilterFrequency},
    {"high_Hz", &FilterSpec::high, kFilterFrequency, kAllKinds},
};

const Field<IntegratorParams> kIntegratorFields[] = {
    {"beta", &IntegratorParams::beta, kNonNegative, kNewmark, kNewmark},
    {"gamma", &IntegratorParams::gamma, kAtLeastHalf, kNewmark, kNewmark},
    {"rho_inf", &IntegratorParams::rhoInf, kUnitInterval, kGenAlpha, kGenAlpha},
};

std::vector<SpanGroup> groupSpans(const std::vector<double>& lengths) {
    std::vector<SpanGroup> groups;
    for (const double length : lengths) {
        if (!groups.empty() && groups.back().length == length) {
            ++groups.back().count;
        } else {
            groups.push_back({length, 1});
        }
    }
    return groups;
}

Scheme schemeOf(const IntegratorSpec& spec) {
    return spec.rhoInf ? Scheme::GeneralizedAlpha : Scheme::Newmark;
}

IntegratorParams paramsOf(const IntegratorSpec& spec) {
    return {spec.beta, spec.gamma, spec.rhoInf.value_or(1.0)};
}

LiftPointParams paramsOf(const LiftTablePoint& point) {
    return {kilometresPerHour(point.speed), point.force};
}

TrainParams paramsOf(const TrainSpec& train) {
    return {kilometresPerHour(train.speed), train.start};
}

bool sameParameters(const IntegratorSpec& a, const IntegratorSpec& b, double tolerance) {
    const auto near = [tolerance](double x, double y) { return std::abs(x - y) <= tolerance; };
    return near(a.alphaM, b.alphaM) && near(a.alphaF, b.alphaF) && near(a.beta, b.beta) &&
           near(a.gamma, b.gamma) && a.rhoInf.has_value() == b.rhoInf.has_value() &&
           (!a.rhoInf || near(*a.rhoInf, *b.rhoInf));
}

// ------------------------------------------------------------------------------------------------
// DOM -> Model (structure, types and single-field ranges; cross-field rules in Validator)

WireSpec readWire(const Node& node) {
    const ObjectReader r(node);
    r.checkKeys(keysOf(kWireFields, kAllKinds,
                       {"name", "role", "tensioning", "stagger_m", "support_height_offsets_m"}));
    WireSpec wire;
    wire.name = r.require("name").string();
    wire.role = r.require("role").choice(kWireRoles);
    readFields(r, wire, kWireFields);
    if (const auto n = r.find("tensioning")) {
        wire.tensioning = n->choice(kTensionings);
    }
    if (const auto n = r.find("stagger_m")) {
        wire.stagger = n->numbers(kStagger);
    }
    if (const auto n = r.find("support_height_offsets_m")) {
        wire.supportHeightOffsets = n->numbers(kSupportHeightOffset);
    }
    return wire;
}

DropperSpec readDropper(const Node& node) {
    const ObjectReader r(node);
    r.checkKeys(keysOf(kDropperFields, kAllKinds, {"upper_wire", "lower_wire", "positions_m", "spans"}));
    DropperSpec dropper;
    dropper.upperWire = r.require("upper_wire").string();
    dropper.lowerWire = r.require("lower_wire").string();
    dropper.positions = r.require("positions_m").numbers(kAnyValue);
    readFields(r, dropper, kDropperFields);
    if (const auto n = r.find("spans")) {
        for (const Node& item : n->items()) {
            dropper.spans.push_back(item.integer(kAnyValue));
        }
    }
    return dropper;
}

TrussMember readMember(const Node& node) {
    const ObjectReader r(node);
    r.checkKeys(keysOf(kMemberFields, kAllKinds, {"anchor_offset_m"}));
    TrussMember member;
    const Node offset = r.require("anchor_offset_m");
    const std::vector<double> d = offset.numbers(kAnchorOffset);
    if (d.size() != 3) {
        offset.fail("expected 3 numbers [dx, dy, dz] (got " + std::to_string(d.size()) + ")");
    }
    member.dx = d[0];
    member.dy = d[1];
    member.dz = d[2];
    readFields(r, member, kMemberFields);
    return member;
}

SupportSpec readSupport(const Node& node) {
    const ObjectReader r(node);
    SupportSpec support;
    support.kind = r.require("type").choice(kSupportKinds);
    const unsigned kind = bit(support.kind);
    std::vector<std::string_view> allowed = keysOf(kSupportFields, kind, {"type"});
    if (support.kind == SupportKind::Truss) {
        allowed.emplace_back("members");
    }
    r.checkKeys(allowed, keysOf(kSupportFields, kAllKinds, {"type", "members"}),
                "support type " + inQuotes(nameOf(support.kind, kSupportKinds)));
    readFields(r, support, kSupportFields, kind);
    if (support.kind == SupportKind::Truss) {
        for (const Node& item : r.require("members").items()) {
            support.members.push_back(readMember(item));
        }
    }
    return support;
}

void readSupports(const Node& node, SectionSpec& section) {
    const ObjectReader r(node);
    r.checkKeys({"ends", "intermediate"});
    if (const auto n = r.find("ends")) {
        section.ends = readSupport(*n);
    }
    if (const auto n = r.find("intermediate")) {
        for (const auto& [wire, item] : ObjectReader(*n).entries()) {
            section.supports.push_back({wire, readSupport(item)});
        }
    }
}

void readSpans(const Node& node, std::vector<double>& lengths) {
    for (const Node& item : node.items()) {
        const ObjectReader r(item);
        r.checkKeys(keysOf(kSpanFields, kAllKinds, {}));
        SpanGroup group;
        readFields(r, group, kSpanFields);
        if (lengths.size() + static_cast<std::size_t>(group.count) > kMaxSpansPerSection) {
            item.fail("too many spans in one section (at most " + std::to_string(kMaxSpansPerSection) + ")");
        }
        lengths.insert(lengths.end(), static_cast<std::size_t>(group.count), group.length);
    }
}

SectionSpec readSection(const Node& node) {
    const ObjectReader r(node);
    r.checkKeys(keysOf(kSectionFields, kAllKinds, {"name", "spans", "wires", "droppers", "supports"}));
    SectionSpec section;
    section.name = r.require("name").string();
    readFields(r, section, kSectionFields);
    readSpans(r.require("spans"), section.spanLengths);
    for (const Node& item : r.require("wires").items()) {
        section.wires.push_back(readWire(item));
    }
    if (const auto n = r.find("droppers")) {
        for (const Node& item : n->items()) {
            section.droppers.push_back(readDropper(item));
        }
    }
    if (const auto n = r.find("supports")) {
        readSupports(*n, section);
    }
    return section;
}

// The start of the section holding `wire` (moving loads start there by default); 0 if the wire
// does not exist (the validator then reports it).
double sectionStartOf(const std::vector<SectionSpec>& sections, const std::string& wire) {
    for (const SectionSpec& section : sections) {
        for (const WireSpec& w : section.wires) {
            if (w.name == wire) {
                return section.start;
            }
        }
    }
    return 0.0;
}

LoadSpec readLoad(const Node& node, const std::vector<SectionSpec>& sections) {
    const ObjectReader r(node);
    LoadSpec load;
    load.kind = r.require("type").choice(kLoadKinds);
    const unsigned kind = bit(load.kind);
    r.checkKeys(keysOf(kLoadFields, kind, {"type", "wire"}), keysOf(kLoadFields, kAllKinds, {}),
                "load type " + inQuotes(nameOf(load.kind, kLoadKinds)));
    load.wire = r.require("wire").string();
    readFields(r, load, kLoadFields, kind);
    if (load.kind == LoadKind::Moving && !r.find("x_m")) {
        load.x = sectionStartOf(sections, load.wire);
    }
    return load;
}

DampingSpec readDamping(const Node& node) {
    const ObjectReader r(node);
    DampingSpec damping;
    if (const auto n = r.find("model")) {
        damping.model = n->choice(kDampingModels);
    }
    const unsigned kind = bit(damping.model);
    r.checkKeys(keysOf(kDampingFields, kind, {"model"}), keysOf(kDampingFields, kAllKinds, {}),
                "damping model " + inQuotes(nameOf(damping.model, kDampingModels)));
    readFields(r, damping, kDampingFields, kind);
    return damping;
}

DiscretizationSpec readDiscretization(const Node& node) {
    const ObjectReader r(node);
    r.checkKeys(keysOf(kDiscretizationFields, kAllKinds, {"mass_matrix"}));
    DiscretizationSpec discretization;
    readFields(r, discretization, kDiscretizationFields);
    if (const auto n = r.find("mass_matrix")) {
        discretization.mass = n->choice(kMassMatrices);
    }
    return discretization;
}

StaticsSpec readStatics(const Node& node) {
    const ObjectReader r(node);
    r.checkKeys(keysOf(kStaticsFields, kAllKinds, {"method"}));
    StaticsSpec statics;
    if (const auto n = r.find("method")) {
        statics.method = n->choice(kStaticMethods);
    }
    readFields(r, statics, kStaticsFields);
    return statics;
}

// The format's default integrator (the in-memory default of IntegratorSpec differs).
IntegratorSpec defaultIntegrator() {
    return *namedIntegrator("generalized-alpha-0.1");
}

IntegratorSpec readIntegrator(const Node& node) {
    if (node.json().is_string()) {
        const std::string& name = node.string();
        std::optional<IntegratorSpec> spec = namedIntegrator(name);
        if (!spec) {
            node.fail("unknown integrator " + inQuotes(name) + " (expected " +
                      alternatives(kIntegratorNames, [](std::string_view s) { return s; }) +
                      ", or an object with a 'scheme')");
        }
        return *spec;
    }
    node.expect(node.json().is_object(), "an integrator name or an object");
    const ObjectReader r(node);
    const Scheme scheme = r.require("scheme").choice(kSchemes);
    const unsigned kind = bit(scheme);
    r.checkKeys(keysOf(kIntegratorFields, kind, {"scheme"}), keysOf(kIntegratorFields, kAllKinds, {}),
                "integrator scheme " + inQuotes(nameOf(scheme, kSchemes)));
    IntegratorParams params;
    readFields(r, params, kIntegratorFields, kind);
    return scheme == Scheme::Newmark ? newmarkIntegrator(params.beta, params.gamma)
                                     : generalizedAlphaIntegrator(params.rhoInf);
}

DynamicsSpec readDynamics(const Node& node) {
    const ObjectReader r(node);
    r.checkKeys(keysOf(kDynamicsFields, kAllKinds, {"integrator", "plane", "formulation"}));
    DynamicsSpec dynamics;
    dynamics.integrator = defaultIntegrator();
    readFields(r, dynamics, kDynamicsFields);
    if (const auto n = r.find("integrator")) {
        dynamics.integrator = readIntegrator(*n);
    }
    if (const auto n = r.find("plane")) {
        dynamics.plane = n->choice(kPlanes);
    }
    if (const auto n = r.find("formulation")) {
        dynamics.formulation = n->choice(kFormulations);
    }
    if (!dynamics.timeStep && !dynamics.courant) {
        dynamics.courant = kDefaultCourant;
    }
    return dynamics;
}

ProbeSpec readProbe(const Node& node) {
    const ObjectReader r(node);
    r.checkKeys(keysOf(kProbeFields, kAllKinds, {"name", "wire"}));
    ProbeSpec probe;
    probe.name = r.require("name").string();
    probe.wire = r.require("wire").string();
    readFields(r, probe, kProbeFields);
    return probe;
}

SnapshotSpec readSnapshots(const Node& node) {
    const ObjectReader r(node);
    r.checkKeys({"times_s", "wires"});
    SnapshotSpec snapshots;
    if (const auto n = r.find("times_s")) {
        snapshots.times = n->numbers(kAnyValue);
    }
    if (const auto n = r.find("wires")) {
        snapshots.wires = n->strings();
    }
    return snapshots;
}

PantographStage readStage(const Node& node) {
    const ObjectReader r(node);
    r.checkKeys(keysOf(kStageFields, kAllKinds, {}));
    PantographStage stage;
    readFields(r, stage, kStageFields);
    return stage;
}

LiftTablePoint readLiftPoint(const Node& node) {
    const ObjectReader r(node);
    r.checkKeys(keysOf(kLiftPointFields, kAllKinds, {}));
    LiftPointParams params;
    readFields(r, params, kLiftPointFields);
    return {metresPerSecond(params.speedKmh), params.force};
}

PantographModel readPantographModel(const Node& node) {
    const ObjectReader r(node);
    r.checkKeys(keysOf(kPantographModelFields, kAllKinds, {"name", "stages", "lift_table"}));
    PantographModel model;
    model.name = r.require("name").string();
    for (const Node& item : r.require("stages").items()) {
        model.stages.push_back(readStage(item));
    }
    readFields(r, model, kPantographModelFields);
    if (const auto n = r.find("lift_table")) {
        for (const Node& item : n->items()) {
            model.liftTable.push_back(readLiftPoint(item));
        }
    }
    return model;
}

PantographSpec readPantograph(const Node& node) {
    const ObjectReader r(node);
    r.checkKeys(keysOf(kPantographFields, kAllKinds, {"name", "model"}));
    PantographSpec pantograph;
    pantograph.name = r.require("name").string();
    pantograph.model = r.require("model").string();
    readFields(r, pantograph, kPantographFields);
    return pantograph;
}

// The train reference starts at the smallest section start by default.
TrainSpec readTrain(const Node& node, const std::vector<SectionSpec>& sections) {
    const ObjectReader r(node);
    r.checkKeys(keysOf(kTrainFields, kAllKinds, {"pantographs"}));
    TrainParams params;
    for (std::size_t i = 0; i < sections.size(); ++i) {
        params.start = (i == 0) ? sections[i].start : std::min(params.start, sections[i].start);
    }
    readFields(r, params, kTrainFields);
    TrainSpec train;
    train.speed = metresPerSecond(params.speedKmh);
    train.start = params.start;
    const Node pantographs = r.require("pantographs");
    for (const Node& item : pantographs.items()) {
        train.pantographs.push_back(readPantograph(item));
    }
    // in memory a train without pantographs is no train: the file must not say otherwise
    if (train.pantographs.empty()) {
        pantographs.fail("needs at least one pantograph");
    }
    return train;
}

FilterSpec readFilter(const Node& node) {
    const ObjectReader r(node);
    r.checkKeys(keysOf(kFilterFields, kAllKinds, {}));
    FilterSpec filter;
    readFields(r, filter, kFilterFields);
    return filter;
}

AnalysisSpec readAnalysis(const Node& node) {
    const ObjectReader r(node);
    r.checkKeys(keysOf(kAnalysisFields, kAllKinds, {"filters"}));
    AnalysisSpec analysis;
    readFields(r, analysis, kAnalysisFields);
    if (const auto n = r.find("filters")) {
        analysis.filters.clear();
        for (const Node& item : n->items()) {
            analysis.filters.push_back(readFilter(item));
        }
    }
    return analysis;
}

// ------------------------------------------------------------------------------------------------
// Cross-field validation, with the JSON pointers of the canonical form written by serializeModel

double messengerHeight(const SectionSpec& section) {
    for (const WireSpec& wire : section.wires) {
        if (wire.role == WireRole::Messenger && wire.heightAtSupports) {
            return *wire.heightAtSupports;
        }
    }
    return section.contactHeight + section.encumbrance;
}

// Height of a wire at the supports (m above rail), with the role defaults of docs/model-format.md.
double supportHeight(const SectionSpec& section, const WireSpec& wire) {
    if (wire.heightAtSupports) {
        return *wire.heightAtSupports;
    }
    switch (wire.role) {
    case WireRole::Messenger:
        return section.contactHeight + section.encumbrance;
    case WireRole::Stitch:
        return messengerHeight(section);
    case WireRole::Contact:
    case WireRole::Auxiliary:
        break;
    }
    return section.contactHeight;
}

double sectionEnd(const SectionSpec& section) {
    double end = section.start;
    for (const double length : section.spanLengths) {
        end += length;
    }
    return end;
}

bool appliesTo(const DropperSpec& dropper, std::size_t span) {
    return dropper.spans.empty() || std::find(dropper.spans.begin(), dropper.spans.end(),
                                              static_cast<int>(span)) != dropper.spans.end();
}

const WireSpec* findWire(const SectionSpec& section, const std::string& name) {
    for (const WireSpec& wire : section.wires) {
        if (wire.name == name) {
            return &wire;
        }
    }
    return nullptr;
}

class Validator {
public:
    explicit Validator(const Model& model) : m_model(model) {}

    void run() {
        const Model& m = m_model;
        if (m.version != kModelFormatVersion) {
            fail("/version", "unsupported format version " + std::to_string(m.version) +
                                 " (this program reads " + std::to_string(kModelFormatVersion) + ")");
        }
        if (m.name.empty()) {
            fail("/name", "must not be empty");
        }
        checkFields(m, "", kModelFields);
        if (m.sections.empty()) {
            fail("/sections", "needs at least one section");
        }
        for (std::size_t i = 0; i < m.sections.size(); ++i) {
            checkSection(i);
        }
        for (std::size_t i = 0; i < m.loads.size(); ++i) {
            checkLoad(m.loads[i], child("/loads", i));
        }
        checkDamping();
        checkChoice("/discretization/mass_matrix", m.discretization.mass, kMassMatrices);
        checkFields(m.discretization, "/discretization", kDiscretizationFields);
        checkChoice("/statics/method", m.statics.method, kStaticMethods);
        checkFields(m.statics, "/statics", kStaticsFields);
        checkDynamics();
        checkProbes();
        checkSnapshots();
        checkPantographModels();
        checkTrain();
        checkAnalysis();
        checkWireSag(m); // the fields they use are checked above
        checkTimeStep(m);
    }

private:
    struct WireLocation {
        std::size_t section = 0;
        std::string path; // of the wire object
    };

    void checkSection(std::size_t index) {
        const SectionSpec& s = m_model.sections[index];
        const std::string path = child("/sections", index);
        if (s.name.empty()) {
            fail(path + "/name", "must not be empty");
        }
        if (const auto [it, added] = m_sectionNames.emplace(s.name, path); !added) {
            fail(path + "/name", "duplicate section name " + inQuotes(s.name) + " (also " + it->second + ")");
        }
        checkFields(s, path, kSectionFields);

        if (s.spanLengths.empty()) {
            fail(path + "/spans", "needs at least one span");
        }
        if (s.spanLengths.size() > kMaxSpansPerSection) {
            fail(path + "/spans",
                 "too many spans in one section (at most " + std::to_string(kMaxSpansPerSection) + ")");
        }
        const std::vector<SpanGroup> groups = groupSpans(s.spanLengths);
        for (std::size_t g = 0; g < groups.size(); ++g) {
            checkNumber(child(path + "/spans", g) + "/length_m", groups[g].length, kSpanLength);
        }

        if (s.wires.empty()) {
            fail(path + "/wires", "needs at least one wire");
        }
        std::array<int, 4> roleCount{};
        for (std::size_t j = 0; j < s.wires.size(); ++j) {
            const WireSpec& wire = s.wires[j];
            const std::string wirePath = child(path + "/wires", j);
            checkWire(s, wire, wirePath);
            if (const auto [it, added] = m_wires.emplace(wire.name, WireLocation{index, wirePath}); !added) {
                fail(wirePath + "/name", "duplicate wire name " + inQuotes(wire.name) + " (also " +
                                             it->second.path + "; wire names are unique in the model)");
            }
            const int count = ++roleCount[static_cast<std::size_t>(wire.role)];
            if (wire.role == WireRole::Messenger && count > 1) {
                fail(wirePath + "/role",
                     "a second messenger wire in section " + inQuotes(s.name) + " (at most one per section)");
            }
            if (wire.role == WireRole::Stitch && count > 1) {
                fail(wirePath + "/role",
                     "a second stitch wire in section " + inQuotes(s.name) + " (at most one per section)");
            }
            if (wire.role == WireRole::Contact && count > 2) {
                fail(wirePath + "/role",
                     "a third contact wire in section " + inQuotes(s.name) + " (one or two per section)");
            }
        }
        if (roleCount[static_cast<std::size_t>(WireRole::Contact)] == 0) {
            fail(path + "/wires",
                 "section " + inQuotes(s.name) + " needs a contact wire (one or two per section)");
        }

        for (std::size_t k = 0; k < s.droppers.size(); ++k) {
            checkDropper(s, s.droppers[k], child(path + "/droppers", k));
        }
        checkDropperOverlaps(s, path);

        checkSupport(s.ends, path + "/supports/ends");
        std::set<std::string> supported;
        for (const WireSupportSpec& entry : s.supports) {
            const std::string entryPath = child(path + "/supports/intermediate", entry.wire);
            if (!findWire(s, entry.wire)) {
                fail(entryPath, "no wire " + inQuotes(entry.wire) + " in section " + inQuotes(s.name));
            }
            if (!supported.insert(entry.wire).second) {
                fail(entryPath, "wire " + inQuotes(entry.wire) + " is listed twice");
            }
            checkSupport(entry.support, entryPath);
        }
    }

    void checkWire(const SectionSpec& s, const WireSpec& wire, const std::string& path) {
        if (wire.name.empty()) {
            fail(path + "/name", "must not be empty");
        }
        checkChoice(path + "/role", wire.role, kWireRoles);
        checkChoice(path + "/tensioning", wire.tensioning, kTensionings);
        checkFields(wire, path, kWireFields);
        for (std::size_t k = 0; k < wire.stagger.size(); ++k) {
            checkNumber(child(path + "/stagger_m", k), wire.stagger[k], kStagger);
        }
        const std::string offsetsPath = path + "/support_height_offsets_m";
        const std::size_t supportCount = s.spanLengths.size() + 1;
        if (wire.supportHeightOffsets.size() > supportCount) {
            fail(offsetsPath, "at most " + std::to_string(supportCount) +
                                  " entries, one per support of section " + inQuotes(s.name) + " (got " +
                                  std::to_string(wire.supportHeightOffsets.size()) + ")");
        }
        for (std::size_t k = 0; k < wire.supportHeightOffsets.size(); ++k) {
            checkNumber(child(offsetsPath, k), wire.supportHeightOffsets[k], kSupportHeightOffset);
        }
    }

    void checkDropper(const SectionSpec& s, const DropperSpec& d, const std::string& path) {
        const WireSpec* upper = findWire(s, d.upperWire);
        if (!upper) {
            fail(path + "/upper_wire",
                 "no wire " + inQuotes(d.upperWire) + " in section " + inQuotes(s.name));
        }
        const WireSpec* lower = findWire(s, d.lowerWire);
        if (!lower) {
            fail(path + "/lower_wire",
                 "no wire " + inQuotes(d.lowerWire) + " in section " + inQuotes(s.name));
        }
        if (upper == lower) {
            fail(path + "/lower_wire", "must differ from upper_wire (both " + inQuotes(d.lowerWire) + ")");
        }
        checkFields(d, path, kDropperFields);

        const std::size_t spanCount = s.spanLengths.size();
        std::set<int> spans;
        for (std::size_t q = 0; q < d.spans.size(); ++q) {
            const int span = d.spans[q];
            if (span < 0 || static_cast<std::size_t>(span) >= spanCount) {
                fail(child(path + "/spans", q), "no span " + std::to_string(span) + " in section " +
                                                    inQuotes(s.name) + " (span indices run from 0 to " +
                                                    std::to_string(spanCount - 1) + ")");
            }
            if (!spans.insert(span).second) {
                fail(child(path + "/spans", q), "span " + std::to_string(span) + " is listed twice");
            }
        }

        if (d.positions.empty()) {
            fail(path + "/positions_m", "needs at least one position");
        }
        for (std::size_t q = 0; q < d.positions.size(); ++q) {
            const std::string positionPath = child(path + "/positions_m", q);
            const double x = d.positions[q];
            checkNumber(positionPath, x, kAnyValue);
            if (q > 0 && !(x > d.positions[q - 1])) {
                fail(positionPath, "positions must increase strictly (got " + formatNumber(x) + " m after " +
                                       formatNumber(d.positions[q - 1]) + " m)");
            }
            for (std::size_t span = 0; span < spanCount; ++span) {
                const double length = s.spanLengths[span];
                if (appliesTo(d, span) && !(x > 0.0 && x < length)) {
                    fail(positionPath, "dropper at " + formatNumber(x) + " m lies outside span " +
                                           std::to_string(span) + " (length " + formatNumber(length) + " m)");
                }
            }
        }

        const double upperHeight = supportHeight(s, *upper);
        const double lowerHeight = supportHeight(s, *lower);
        const double gap = upperHeight - lowerHeight;
        if (!(gap > kHeightTolerance)) {
            fail(path, "upper wire " + inQuotes(upper->name) + " (" + formatDerived(upperHeight) +
                           " m at the supports) must be higher than lower wire " + inQuotes(lower->name) +
                           " (" + formatDerived(lowerHeight) + " m)");
        }
        if (!(lower->presag < gap - kHeightTolerance)) {
            fail(path, "presag of lower wire " + inQuotes(lower->name) + " (" + formatNumber(lower->presag) +
                           " m) must be less than its distance below " + inQuotes(upper->name) +
                           " at the supports (" + formatDerived(gap) + " m)");
        }
    }

    // Two droppers carrying the same wire at the same point of a span (e.g. two "all spans"
    // patterns with a common position) would double the dropper there.
    void checkDropperOverlaps(const SectionSpec& s, const std::string& path) const {
        struct Entry {
            const std::string* lower;
            double x;
            std::size_t pattern;
            std::size_t index;
        };
        const auto order = [](const Entry& a, const Entry& b) {
            return std::tie(*a.lower, a.x, a.pattern, a.index) < std::tie(*b.lower, b.x, b.pattern, b.index);
        };
        std::vector<Entry> entries;
        for (std::size_t span = 0; span < s.spanLengths.size(); ++span) {
            entries.clear();
            for (std::size_t k = 0; k < s.droppers.size(); ++k) {
                const DropperSpec& d = s.droppers[k];
                if (!appliesTo(d, span)) {
                    continue;
                }
                for (std::size_t q = 0; q < d.positions.size(); ++q) {
                    entries.push_back({&d.lowerWire, d.positions[q], k, q});
                }
            }
            std::sort(entries.begin(), entries.end(), order);
            for (std::size_t i = 1; i < entries.size(); ++i) {
                const Entry& a = entries[i - 1];
                const Entry& b = entries[i];
                if (*a.lower != *b.lower || b.x - a.x > kPositionTolerance) {
                    continue;
                }
                const bool bLater = std::tie(b.pattern, b.index) > std::tie(a.pattern, a.index);
                const Entry& later = bLater ? b : a;
                const Entry& earlier = bLater ? a : b;
                fail(child(child(path + "/droppers", later.pattern) + "/positions_m", later.index),
                     "duplicate dropper at " + formatNumber(later.x) + " m in span " + std::to_string(span) +
                         " on wire " + inQuotes(*later.lower) + " (also " +
                         child(child(path + "/droppers", earlier.pattern) + "/positions_m", earlier.index) +
                         ")");
            }
        }
    }

    void checkSupport(const SupportSpec& support, const std::string& path) const {
        checkChoice(path + "/type", support.kind, kSupportKinds);
        checkFields(support, path, kSupportFields, bit(support.kind));
        if (support.kind != SupportKind::Truss) {
            return;
        }
        if (support.members.empty()) {
            fail(path + "/members", "a truss support needs at least one member");
        }
        for (std::size_t i = 0; i < support.members.size(); ++i) {
            const TrussMember& member = support.members[i];
            const std::string memberPath = child(path + "/members", i);
            const std::string offsetPath = memberPath + "/anchor_offset_m";
            const std::array<double, 3> d{member.dx, member.dy, member.dz};
            for (std::size_t k = 0; k < d.size(); ++k) {
                checkNumber(child(offsetPath, k), d[k], kAnchorOffset);
            }
            if (d[0] == 0.0 && d[1] == 0.0 && d[2] == 0.0) {
                fail(offsetPath, "must not be [0, 0, 0] (the anchor would coincide with the wire point)");
            }
            checkFields(member, memberPath, kMemberFields);
        }
    }

    // The section holding a wire, or an error at `path` if there is no such wire.
    const SectionSpec& sectionOf(const std::string& wire, const std::string& path) const {
        const auto it = m_wires.find(wire);
        if (it == m_wires.end()) {
            fail(path, "no wire named " + inQuotes(wire));
        }
        return m_model.sections[it->second.section];
    }

    void checkInExtent(const std::string& path, double x, const std::string& wire,
                       const std::string& wirePath) const {
        const SectionSpec& s = sectionOf(wire, wirePath);
        const double start = s.start;
        const double end = sectionEnd(s);
        if (!(x >= start && x <= end)) {
            fail(path, "must lie within [" + formatNumber(start) + ", " + formatDerived(end) +
                           "] m, the extent of " + "section " + inQuotes(s.name) + " of wire " +
                           inQuotes(wire) + " (got " + formatNumber(x) + ")");
        }
    }

    void checkLoad(const LoadSpec& load, const std::string& path) const {
        checkChoice(path + "/type", load.kind, kLoadKinds);
        sectionOf(load.wire, path + "/wire");
        checkFields(load, path, kLoadFields, bit(load.kind));
        checkInExtent(path + "/x_m", load.x, load.wire, path + "/wire");
    }

    void checkDamping() const {
        const DampingSpec& damping = m_model.damping;
        checkChoice("/damping/model", damping.model, kDampingModels);
        checkFields(damping, "/damping", kDampingFields, bit(damping.model));
        if (damping.model != DampingModel::Viscous) {
            return;
        }
        for (const SectionSpec& s : m_model.sections) {
            for (const WireSpec& wire : s.wires) {
                if (wire.viscousDamping > 0.0) {
                    return;
                }
            }
        }
        fail("/damping/model", "model 'viscous' needs at least one wire with viscous_damping_per_s > 0");
    }

    void checkDynamics() const {
        const DynamicsSpec& dynamics = m_model.dynamics;
        checkFields(dynamics, "/dynamics", kDynamicsFields);
        if (dynamics.timeStep && dynamics.courant) {
            fail("/dynamics/courant", "not allowed together with time_step_s (give one of them)");
        }
        if (!dynamics.timeStep && !dynamics.courant) {
            fail("/dynamics", "needs time_step_s or courant");
        }
        checkChoice("/dynamics/plane", dynamics.plane, kPlanes);

        const IntegratorSpec& integrator = dynamics.integrator;
        const Scheme scheme = schemeOf(integrator);
        checkFields(paramsOf(integrator), "/dynamics/integrator", kIntegratorFields, bit(scheme));
        if (scheme == Scheme::GeneralizedAlpha) {
            if (!sameParameters(integrator, generalizedAlphaIntegrator(*integrator.rhoInf), 1e-12)) {
                fail("/dynamics/integrator",
                     "parameters do not match rho_inf = " + formatNumber(*integrator.rhoInf));
            }
        } else if (integrator.alphaM != 0.0 || integrator.alphaF != 0.0) {
            fail("/dynamics/integrator", "a Newmark integrator has alphaM = alphaF = 0 (set rhoInf for "
                                         "generalized-alpha)");
        }
    }

    void checkProbes() const {
        std::map<std::string, std::string> names;
        for (std::size_t i = 0; i < m_model.probes.size(); ++i) {
            const ProbeSpec& probe = m_model.probes[i];
            const std::string path = child("/probes", i);
            if (probe.name.empty()) {
                fail(path + "/name", "must not be empty");
            }
            if (const auto [it, added] = names.emplace(probe.name, path); !added) {
                fail(path + "/name",
                     "duplicate probe name " + inQuotes(probe.name) + " (also " + it->second + ")");
            }
            checkFields(probe, path, kProbeFields);
            checkInExtent(path + "/x_m", probe.x, probe.wire, path + "/wire");
        }
    }

    void checkSnapshots() const {
        const SnapshotSpec& snapshots = m_model.snapshots;
        const double duration = m_model.dynamics.duration;
        for (std::size_t i = 0; i < snapshots.times.size(); ++i) {
            const std::string path = child("/snapshots/times_s", i);
            const double t = snapshots.times[i];
            checkNumber(path, t, kAnyValue);
            if (!(t >= 0.0 && t <= duration)) {
                fail(path, "must lie within [0, " + formatNumber(duration) +
                               "] s, the simulated duration (got " + formatNumber(t) + ")");
            }
        }
        for (std::size_t i = 0; i < snapshots.wires.size(); ++i) {
            sectionOf(snapshots.wires[i], child("/snapshots/wires", i));
        }
    }

    void checkPantographModels() {
        for (std::size_t i = 0; i < m_model.pantographModels.size(); ++i) {
            const PantographModel& model = m_model.pantographModels[i];
            const std::string path = child("/pantograph_models", i);
            if (model.name.empty()) {
                fail(path + "/name", "must not be empty");
            }
            if (const auto [it, added] = m_pantographModels.emplace(model.name, path); !added) {
                fail(path + "/name", "duplicate pantograph model name " + inQuotes(model.name) + " (also " +
                                         it->second + ")");
            }
            if (model.stages.empty()) {
                fail(path + "/stages", "needs at least one stage (stage 0 is the head)");
            }
            for (std::size_t k = 0; k < model.stages.size(); ++k) {
                checkFields(model.stages[k], child(path + "/stages", k), kStageFields);
            }
            checkFields(model, path, kPantographModelFields);
            for (std::size_t k = 0; k < model.liftTable.size(); ++k) {
                const std::string pointPath = child(path + "/lift_table", k);
                const LiftPointParams point = paramsOf(model.liftTable[k]);
                checkFields(point, pointPath, kLiftPointFields);
                if (k > 0 && !(model.liftTable[k].speed > model.liftTable[k - 1].speed)) {
                    fail(pointPath + "/speed_km_h",
                         "speeds must increase strictly (got " + formatNumber(point.speedKmh) +
                             " km/h after " + formatNumber(paramsOf(model.liftTable[k - 1]).speedKmh) +
                             " km/h)");
                }
            }
        }
    }

    void checkTrain() const {
        const TrainSpec& train = m_model.train;
        if (train.pantographs.empty()) {
            // no train; a speed or start without pantographs would be lost in the file
            if (train.speed != 0.0 || train.start != 0.0) {
                fail("/train/pantographs", "needs at least one pantograph");
            }
            return;
        }
        checkFields(paramsOf(train), "/train", kTrainFields);
        const bool hasContactWire =
            std::any_of(m_model.sections.begin(), m_model.sections.end(), [](const SectionSpec& s) {
                return std::any_of(s.wires.begin(), s.wires.end(),
                                   [](const WireSpec& w) { return w.role == WireRole::Contact; });
            });
        if (!hasContactWire) {
            fail("/train", "a train needs at least one contact wire in the model");
        }
        std::map<std::string, std::string> names;
        for (std::size_t i = 0; i < train.pantographs.size(); ++i) {
            const PantographSpec& pantograph = train.pantographs[i];
            const std::string path = child("/train/pantographs", i);
            if (pantograph.name.empty()) {
                fail(path + "/name", "must not be empty");
            }
            if (const auto [it, added] = names.emplace(pantograph.name, path); !added) {
                fail(path + "/name",
                     "duplicate pantograph name " + inQuotes(pantograph.name) + " (also " + it->second + ")");
            }
            if (m_pantographModels.count(pantograph.model) == 0) {
                fail(path + "/model", "no pantograph model named " + inQuotes(pantograph.model) +
                                          " (the names are those of pantograph_models)");
            }
            checkFields(pantograph, path, kPantographFields);
        }
    }

    void checkAnalysis() const {
        const AnalysisSpec& analysis = m_model.analysis;
        checkFields(analysis, "/analysis", kAnalysisFields);
        if (analysis.from && analysis.to && !(*analysis.to > *analysis.from)) {
            fail("/analysis/to_m", "must be greater than from_m = " + formatNumber(*analysis.from) +
                                       " (got " + formatNumber(*analysis.to) + ")");
        }
        const double nyquist = analysis.sampleRate / 2.0;
        for (std::size_t i = 0; i < analysis.filters.size(); ++i) {
            const FilterSpec& filter = analysis.filters[i];
            const std::string path = child("/analysis/filters", i);
            checkFields(filter, path, kFilterFields);
            if (!(filter.high > filter.low)) {
                fail(path + "/high_Hz", "must be greater than low_Hz = " + formatNumber(filter.low) +
                                            " (got " + formatNumber(filter.high) + ")");
            }
            if (!(filter.high < nyquist)) {
                fail(path + "/high_Hz", "must be below " + formatNumber(nyquist) +
                                            " Hz, the Nyquist frequency of sample_rate_Hz = " +
                                            formatNumber(analysis.sampleRate) + " (got " +
                                            formatNumber(filter.high) + ")");
            }
        }
    }

    const Model& m_model;
    std::map<std::string, std::string> m_pantographModels;
    std::map<std::string, std::string> m_sectionNames;
    std::map<std::string, WireLocation> m_wires;
};

// ------------------------------------------------------------------------------------------------
// Model -> DOM -> text

template <class E, std::size_t N> Json nameJson(E value, const std::array<Named<E>, N>& names) {
    return std::string(nameOf(value, names));
}

Json writeSupport(const SupportSpec& support) {
    Json j = Json::object();
    j["type"] = nameJson(support.kind, kSupportKinds);
    writeFields(j, support, kSupportFields, bit(support.kind));
    if (support.kind == SupportKind::Truss) {
        Json members = Json::array();
        for (const TrussMember& member : support.members) {
            Json m = Json::object();
            m["anchor_offset_m"] = {member.dx, member.dy, member.dz};
            writeFields(m, member, kMemberFields);
            members.push_back(std::move(m));
        }
        j["members"] = std::move(members);
    }
    return j;
}

Json writeWire(const WireSpec& wire) {
    Json j = Json::object();
    j["name"] = wire.name;
    j["role"] = nameJson(wire.role, kWireRoles);
    writeFields(j, wire, kWireFields);
    j["tensioning"] = nameJson(wire.tensioning, kTensionings);
    j["stagger_m"] = wire.stagger;
    j["support_height_offsets_m"] = wire.supportHeightOffsets;
    return j;
}

Json writeDropper(const DropperSpec& dropper) {
    Json j = Json::object();
    j["upper_wire"] = dropper.upperWire;
    j["lower_wire"] = dropper.lowerWire;
    j["positions_m"] = dropper.positions;
    writeFields(j, dropper, kDropperFields);
    j["spans"] = dropper.spans;
    return j;
}

Json writeSection(const SectionSpec& section) {
    Json j = Json::object();
    j["name"] = section.name;
    writeFields(j, section, kSectionFields);
    Json spans = Json::array();
    for (const SpanGroup& group : groupSpans(section.spanLengths)) {
        Json g = Json::object();
        writeFields(g, group, kSpanFields);
        spans.push_back(std::move(g));
    }
    j["spans"] = std::move(spans);
    Json wires = Json::array();
    for (const WireSpec& wire : section.wires) {
        wires.push_back(writeWire(wire));
    }
    j["wires"] = std::move(wires);
    Json droppers = Json::array();
    for (const DropperSpec& dropper : section.droppers) {
        droppers.push_back(writeDropper(dropper));
    }
    j["droppers"] = std::move(droppers);
    Json intermediate = Json::object();
    for (const WireSupportSpec& entry : section.supports) {
        intermediate[entry.wire] = writeSupport(entry.support);
    }
    j["supports"] = {{"ends", writeSupport(section.ends)}, {"intermediate", std::move(intermediate)}};
    return j;
}

Json writeLoad(const LoadSpec& load) {
    Json j = Json::object();
    j["type"] = nameJson(load.kind, kLoadKinds);
    j["wire"] = load.wire;
    writeFields(j, load, kLoadFields, bit(load.kind));
    return j;
}

Json writeIntegrator(const IntegratorSpec& integrator) {
    if (const std::optional<IntegratorSpec> named = namedIntegrator(integrator.name)) {
        if (sameParameters(*named, integrator, 0.0)) {
            return integrator.name;
        }
    }
    const Scheme scheme = schemeOf(integrator);
    Json j = Json::object();
    j["scheme"] = nameJson(scheme, kSchemes);
    writeFields(j, paramsOf(integrator), kIntegratorFields, bit(scheme));
    return j;
}

Json writePantographModel(const PantographModel& model) {
    Json j = Json::object();
    j["name"] = model.name;
    Json stages = Json::array();
    for (const PantographStage& stage : model.stages) {
        Json s = Json::object();
        writeFields(s, stage, kStageFields);
        stages.push_back(std::move(s));
    }
    j["stages"] = std::move(stages);
    writeFields(j, model, kPantographModelFields);
    Json table = Json::array();
    for (const LiftTablePoint& point : model.liftTable) {
        Json p = Json::object();
        writeFields(p, paramsOf(point), kLiftPointFields);
        table.push_back(std::move(p));
    }
    j["lift_table"] = std::move(table);
    return j;
}

Json writeTrain(const TrainSpec& train) {
    Json j = Json::object();
    writeFields(j, paramsOf(train), kTrainFields);
    Json pantographs = Json::array();
    for (const PantographSpec& pantograph : train.pantographs) {
        Json p = Json::object();
        p["name"] = pantograph.name;
        p["model"] = pantograph.model;
        writeFields(p, pantograph, kPantographFields);
        pantographs.push_back(std::move(p));
    }
    j["pantographs"] = std::move(pantographs);
    return j;
}

Json writeAnalysis(const AnalysisSpec& analysis) {
    Json j = Json::object();
    writeFields(j, analysis, kAnalysisFields);
    Json filters = Json::array();
    for (const FilterSpec& filter : analysis.filters) {
        Json f = Json::object();
        writeFields(f, filter, kFilterFields);
        filters.push_back(std::move(f));
    }
    j["filters"] = std::move(filters);
    return j;
}

Json writeModel(const Model& model) {
    Json root = Json::object();
    root["format"] = kModelFormatName;
    root["version"] = kModelFormatVersion;
    root["name"] = model.name;
    root["description"] = model.description;
    if (!model.project.empty()) {
        root["project"] = writeProjectInfo(model.project);
    }
    writeFields(root, model, kModelFields);
    Json sections = Json::array();
    for (const SectionSpec& section : model.sections) {
        sections.push_back(writeSection(section));
    }
    root["sections"] = std::move(sections);
    Json loads = Json::array();
    for (const LoadSpec& load : model.loads) {
        loads.push_back(writeLoad(load));
    }
    root["loads"] = std::move(loads);

    Json damping = Json::object();
    damping["model"] = nameJson(model.damping.model, kDampingModels);
    writeFields(damping, model.damping, kDampingFields, bit(model.damping.model));
    root["damping"] = std::move(damping);

    Json discretization = Json::object();
    writeFields(discretization, model.discretization, kDiscretizationFields);
    discretization["mass_matrix"] = nameJson(model.discretization.mass, kMassMatrices);
    root["discretization"] = std::move(discretization);

    Json statics = Json::object();
    statics["method"] = nameJson(model.statics.method, kStaticMethods);
    writeFields(statics, model.statics, kStaticsFields);
    root["statics"] = std::move(statics);

    Json dynamics = Json::object();
    dynamics["enabled"] = model.dynamics.enabled;
    dynamics["integrator"] = writeIntegrator(model.dynamics.integrator);
    writeFields(dynamics, model.dynamics, kDynamicsFields);
    dynamics["plane"] = nameJson(model.dynamics.plane, kPlanes);
    dynamics["formulation"] = nameJson(model.dynamics.formulation, kFormulations);
    root["dynamics"] = std::move(dynamics);

    Json probes = Json::array();
    for (const ProbeSpec& probe : model.probes) {
        Json p = Json::object();
        p["name"] = probe.name;
        p["wire"] = probe.wire;
        writeFields(p, probe, kProbeFields);
        probes.push_back(std::move(p));
    }
    root["probes"] = std::move(probes);
    root["snapshots"] = {{"times_s", model.snapshots.times}, {"wires", model.snapshots.wires}};
    Json pantographModels = Json::array();
    for (const PantographModel& pantographModel : model.pantographModels) {
        pantographModels.push_back(writePantographModel(pantographModel));
    }
    root["pantograph_models"] = std::move(pantographModels);
    if (!model.train.pantographs.empty()) {
        root["train"] = writeTrain(model.train); // no pantographs: no train, no key
    }
    root["analysis"] = writeAnalysis(model.analysis);
    return root;
}

bool hasOnlyScalars(const Json& value) {
    return std::all_of(value.begin(), value.end(), [](const Json& item) { return !item.is_structured(); });
}

// Arrays of scalars, and objects of scalars and such arrays, may be written on one line.
bool isFlat(const Json& value) {
    if (value.is_array()) {
        return hasOnlyScalars(value);
    }
    return std::all_of(value.begin(), value.end(), [](const Json& item) {
        return !item.is_structured() || (item.is_array() && hasOnlyScalars(item));
    });
}

void printInline(std::string& out, const Json& value) {
    if (value.is_object()) {
        out += '{';
        for (auto it = value.begin(); it != value.end(); ++it) {
            out += (it == value.begin()) ? "" : ", ";
            out += Json(it.key()).dump() + ": ";
            printInline(out, it.value());
        }
        out += '}';
    } else if (value.is_array()) {
        out += '[';
        for (std::size_t i = 0; i < value.size(); ++i) {
            out += (i == 0) ? "" : ", ";
            printInline(out, value[i]);
        }
        out += ']';
    } else {
        out += value.dump();
    }
}

// Indented layout with containers of scalars kept on one line when they fit.
void printPretty(std::string& out, const Json& value, std::size_t indent, std::size_t column) {
    if (!value.is_structured() || value.empty()) {
        out += value.dump();
        return;
    }
    if (isFlat(value)) {
        std::string line;
        printInline(line, value);
        if (column + line.size() <= kLineWidth) {
            out += line;
            return;
        }
    }
    const bool isObject = value.is_object();
    const std::string pad(indent + 2, ' ');
    out += isObject ? "{\n" : "[\n";
    std::size_t i = 0;
    for (auto it = value.begin(); it != value.end(); ++it, ++i) {
        out += pad;
        std::size_t itemColumn = pad.size();
        if (isObject) {
            const std::string key = Json(it.key()).dump() + ": ";
            out += key;
            itemColumn += key.size();
        }
        printPretty(out, it.value(), indent + 2, itemColumn);
        out += (i + 1 < value.size()) ? ",\n" : "\n";
    }
    out += std::string(indent, ' ') + (isObject ? "}" : "]");
}

} // namespace

Model parseModel(const std::string& jsonText) {
    const Json root = parseStrictJson(jsonText);
    const ObjectReader r(Node(root, ""));
    Model model;

    // Identify the file before anything else, so a file of another kind or version is named as such.
    const Node format = r.require("format");
    if (format.string() != kModelFormatName) {
        format.fail("unknown format " + inQuotes(format.string()) + " (expected " +
                    inQuotes(kModelFormatName) + ")");
    }
    const Node version = r.require("version");
    model.version = version.integer(kAnyValue);
    if (model.version != kModelFormatVersion) {
        version.fail("unsupported format version " + std::to_string(model.version) + " (this program reads " +
                     std::to_string(kModelFormatVersion) + ")");
    }
    if (const auto n = r.find("pantographs")) {
        n->fail("pantographs belong in train.pantographs (models in pantograph_models)");
    }
    r.checkKeys(
        keysOf(kModelFields, kAllKinds,
               {"format", "version", "name", "description", "project", "sections", "loads", "damping", "discretization",
                "statics", "dynamics", "probes", "snapshots", "pantograph_models", "train", "analysis"}));

    model.name = r.require("name").string();
    if (const auto n = r.find("description")) {
        model.description = n->string();
    }
    if (const auto n = r.find("project")) {
        model.project = readProjectInfo(n->json(), n->path());
    }
    readFields(r, model, kModelFields);
    for (const Node& item : r.require("sections").items()) {
        model.sections.push_back(readSection(item));
    }
    if (const auto n = r.find("loads")) {
        for (const Node& item : n->items()) {
            model.loads.push_back(readLoad(item, model.sections));
        }
    }
    if (const auto n = r.find("damping")) {
        model.damping = readDamping(*n);
    }
    if (const auto n = r.find("discretization")) {
        model.discretization = readDiscretization(*n);
    }
    if (const auto n = r.find("statics")) {
        model.statics = readStatics(*n);
    }
    model.dynamics.integrator = defaultIntegrator();
    model.dynamics.courant = kDefaultCourant;
    if (const auto n = r.find("dynamics")) {
        model.dynamics = readDynamics(*n);
    }
    if (const auto n = r.find("probes")) {
        for (const Node& item : n->items()) {
            model.probes.push_back(readProbe(item));
        }
    }
    if (const auto n = r.find("snapshots")) {
        model.snapshots = readSnapshots(*n);
    }
    if (const auto n = r.find("pantograph_models")) {
        for (const Node& item : n->items()) {
            model.pantographModels.push_back(readPantographModel(item));
        }
    }
    if (const auto n = r.find("train")) {
        model.train = readTrain(*n, model.sections);
    }
    if (const auto n = r.find("analysis")) {
        model.analysis = readAnalysis(*n);
    }

    validateModel(model);
    return model;
}

Model loadModel(const std::filesystem::path& file) {
    return parseModel(readInputFile(file, "model file")); // regular files of at most 64 MiB
}

std::string serializeModel(const Model& model) {
    validateModel(model); // the text must load again
    const Json root = writeModel(model);
    std::string text;
    try {
        printPretty(text, root, 0, 0);
    } catch (const Json::exception& e) {
        // invalid UTF-8 in a name or the description
        throw ModelError("", "cannot write the model: " + withoutJsonExceptionId(e.what()));
    }
    text += '\n';
    return text;
}

void saveModel(const Model& model, const std::filesystem::path& file) {
    writeFileAtomically(file, serializeModel(model));
}

void validateModel(const Model& model) {
    Validator(model).run();
}

} // namespace catenary
