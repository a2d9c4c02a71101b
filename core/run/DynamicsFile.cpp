// dynamics.bin: writer and hostile-input reader (docs/output-format.md, "dynamics.bin").
#include "run/DynamicsFile.h"

#include "io/JsonNode.h"
#include "io/JsonParse.h"
#include "io/ModelError.h"
#include "run/ResultJson.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <type_traits>

namespace catenary {

namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;
using json::Bound;
using json::Node;
using json::ObjectReader;

constexpr char kMagic[8] = {'C', 'A', 'T', 'E', 'N', 'D', 'Y', 'N'};
constexpr std::uint32_t kMaxHeaderBytes = 16u * 1024u * 1024u;

enum class Type { F64, F32, U8 };

std::size_t sizeOf(Type t) { return t == Type::F64 ? 8 : t == Type::F32 ? 4 : 1; }
const char* nameOf(Type t) { return t == Type::F64 ? "f64" : t == Type::F32 ? "f32" : "u8"; }
std::size_t padded(std::size_t n) { return (n + 7) / 8 * 8; }

template <class T> void appendLittleEndian(std::string& out, T value) {
    for (std::size_t i = 0; i < sizeof(T); ++i) {
        out.push_back(static_cast<char>((value >> (8 * i)) & 0xff));
    }
}

// The arrays in file order; the writer and the reader list them from the same scalars.
struct ArraySpec {
    std::string name;
    Type type;
};

std::vector<ArraySpec> arrayList(const DynamicResult& d) {
    std::vector<ArraySpec> list = {{"sample_times", Type::F64}};
    for (std::size_t i = 0; i < d.probes.size(); ++i) {
        list.push_back({"probe/" + std::to_string(i) + "/displacement", Type::F64});
        list.push_back({"probe/" + std::to_string(i) + "/velocity", Type::F64});
    }
    for (std::size_t i = 0; i < d.snapshots.size(); ++i) {
        list.push_back({"snapshot/" + std::to_string(i) + "/x", Type::F64});
        list.push_back({"snapshot/" + std::to_string(i) + "/uz", Type::F64});
    }
    for (std::size_t i = 0; i < d.pantographs.size(); ++i) {
        const std::string p = "pantograph/" + std::to_string(i) + "/";
        for (const char* a : {"position", "force", "head_height", "lateral", "momentum"}) {
            list.push_back({p + a, Type::F64});
        }
        for (std::size_t w = 0; w < d.pantographs[i].wireNames.size(); ++w) {
            list.push_back({p + "wire_force/" + std::to_string(w), Type::F64});
        }
    }
    for (std::size_t i = 0; i < d.envelopes.size(); ++i) {
        for (const char* a : {"x", "max_uz", "min_uz"}) {
            list.push_back({"envelope/" + std::to_string(i) + "/" + a, Type::F64});
        }
    }
    list.push_back({"frame_times", Type::F64});
    list.push_back({"frame_uz", Type::F32});
    list.push_back({"frame_slack", Type::U8});
    return list;
}

// The arrays of `d` in the order of arrayList (D: DynamicResult, const for the writer).
template <class D> struct ArrayRefOf {
    template <class T> using Ptr = std::conditional_t<std::is_const_v<D>, const std::vector<T>*, std::vector<T>*>;
    Ptr<double> f64 = nullptr;
    Ptr<float> f32 = nullptr;
    Ptr<std::uint8_t> u8 = nullptr;
    std::size_t size() const { return f64 ? f64->size() : f32 ? f32->size() : u8->size(); }
};

// The reader sizes every pantograph's wireForce to its wireNames first.
template <class D> std::vector<ArrayRefOf<D>> arrayRefs(D& d) {
    std::vector<ArrayRefOf<D>> refs = {{&d.sampleTimes}};
    for (auto& p : d.probes) {
        refs.push_back({&p.displacement});
        refs.push_back({&p.velocity});
    }
    for (auto& s : d.snapshots) {
        refs.push_back({&s.x});
        refs.push_back({&s.uz});
    }
    for (auto& p : d.pantographs) {
        for (auto* a : {&p.position, &p.force, &p.headHeight, &p.lateral, &p.momentum}) {
            refs.push_back({a});
        }
        for (auto& w : p.wireForce) {
            refs.push_back({&w});
        }
    }
    for (auto& e : d.envelopes) {
        refs.push_back({&e.x});
        refs.push_back({&e.maxUz});
        refs.push_back({&e.minUz});
    }
    refs.push_back({&d.frameTimes});
    refs.push_back({nullptr, &d.frameUz});
    refs.push_back({nullptr, nullptr, &d.frameSlack});
    return refs;
}

Json headerJson(const DynamicResult& d) {
    Json h = {{"format", "catenary-studio-dynamics"},
              {"version", kDynamicsFileVersion},
              {"dofs", d.dofs},
              {"bandwidth", d.bandwidth},
              {"mass_bandwidth", d.massBandwidth},
              {"product_bytes", d.productBytes},
              {"steps", d.steps},
              {"time_step_s", d.timeStep},
              {"simulated_s", d.simulated},
              {"wall_s", d.wallSeconds},
              {"integrator", d.integrator},
              {"coefficients", {{"alpha_m", d.coefficients.alphaM}, {"alpha_f", d.coefficients.alphaF},
                                {"beta", d.coefficients.beta}, {"gamma", d.coefficients.gamma}}},
              {"factorizations", d.factorizations},
              {"solves", d.solves},
              {"parallel_solves", d.parallelSolves},
              {"dropper_state_changes", d.dropperStateChanges},
              {"unsettled_steps", d.unsettledSteps},
              {"held_slack", d.heldSlack},
              {"max_slack_droppers", d.maxSlackDroppers},
              {"linear_solver", d.linearSolver},
              {"phases_s", {{"assembly", d.phases.assembly}, {"right_hand_side", d.phases.rightHandSide},
                            {"solve", d.phases.solve}, {"droppers", d.phases.droppers},
                            {"contact", d.phases.contact}, {"output", d.phases.output}}},
              {"frame_nodes", d.frameNodes}};
    Json clearance = {{"static_gap_m", d.dropperClearance.staticGap}, {"x_m", d.dropperClearance.x},
                      {"time_s", d.dropperClearance.time}};
    if (std::isfinite(d.dropperClearance.minimum)) { // +inf (no droppers): absent
        clearance["minimum_m"] = d.dropperClearance.minimum;
    }
    h["dropper_clearance"] = clearance;
    h["probes"] = Json::array();
    for (const ProbeSeries& p : d.probes) {
        h["probes"].push_back(p.name);
    }
    h["snapshots"] = Json::array();
    for (const Snapshot& s : d.snapshots) {
        h["snapshots"].push_back({{"time_s", s.time}, {"wire", s.wire}});
    }
    h["pantographs"] = Json::array();
    for (const PantographHistory& p : d.pantographs) {
        h["pantographs"].push_back({{"name", p.name}, {"static_contact_force_N", p.staticContactForce},
                                    {"aerodynamic_lift_N", p.aerodynamicLift}, {"working_uplift_m", p.workingUplift},
                                    {"wires", p.wireNames}});
    }
    h["support_uplift"] = Json::array();
    for (const SupportUplift& u : d.supportUplift) {
        h["support_uplift"].push_back({{"wire", u.wire}, {"section", u.section}, {"support", u.support},
                                       {"x_m", u.x}, {"max_uplift_m", u.maxUplift}});
    }
    h["envelopes"] = Json::array();
    for (const WireEnvelope& e : d.envelopes) {
        h["envelopes"].push_back(e.wire);
    }
    return h;
}

} // namespace

std::string dynamicsFileContent(const DynamicResult& result) {
    const DynamicResult& d = result;
    const std::vector<ArraySpec> specs = arrayList(d);
    const auto refs = arrayRefs(d);
    if (refs.size() != specs.size()) { // wireForce not one per wire name: a solver bug
        throw Error("dynamics.bin: the pantograph wire forces do not match their wire names");
    }
    Json header = headerJson(d);
    header["arrays"] = Json::array();
    for (std::size_t i = 0; i < specs.size(); ++i) {
        header["arrays"].push_back({{"name", specs[i].name}, {"type", nameOf(specs[i].type)}, {"count", refs[i].size()}});
    }
    std::string text = header.dump();
    text.resize(padded(text.size()), ' ');
    std::string out(kMagic, sizeof kMagic);
    appendLittleEndian<std::uint32_t>(out, kDynamicsFileVersion);
    appendLittleEndian<std::uint32_t>(out, static_cast<std::uint32_t>(text.size()));
    out += text;
    for (const auto& r : refs) {
        if (r.f64) {
            for (double v : *r.f64) {
                appendLittleEndian(out, std::bit_cast<std::uint64_t>(v));
            }
        } else if (r.f32) {
            for (float v : *r.f32) {
                appendLittleEndian(out, std::bit_cast<std::uint32_t>(v));
            }
        } else {
            out.append(reinterpret_cast<const char*>(r.u8->data()), r.u8->size());
        }
        out.resize(padded(out.size()), '\0');
    }
    return out;
}

namespace {

[[noreturn]] void refuse(const fs::path& file, const std::string& problem) {
    throw IoError(file.string() + ": " + problem);
}

double finite(const ObjectReader& o, std::string_view key) { return o.require(key).number(json::kAnyValue); }
int count(const ObjectReader& o, std::string_view key) {
    return static_cast<int>(wholeNumber(o.require(key), 0, std::numeric_limits<int>::max()));
}
std::int64_t count64(const ObjectReader& o, std::string_view key) {
    return wholeNumber(o.require(key), 0, std::numeric_limits<std::int64_t>::max());
}

// The scalars and names of the header; the arrays are sized later.
DynamicResult fromHeader(const Json& header) {
    const ObjectReader h(Node(header, ""));
    if (h.require("format").string() != "catenary-studio-dynamics") {
        h.require("format").fail("not the dynamics file of a result folder");
    }
    DynamicResult d;
    d.dofs = count(h, "dofs");
    d.bandwidth = count(h, "bandwidth");
    d.massBandwidth = count(h, "mass_bandwidth");
    d.productBytes = h.require("product_bytes").number({0.0});
    d.steps = count64(h, "steps");
    d.timeStep = h.require("time_step_s").number({0.0, json::kInf, true});
    d.simulated = h.require("simulated_s").number({0.0});
    d.wallSeconds = h.require("wall_s").number({0.0});
    d.integrator = h.require("integrator").string();
    const ObjectReader c(h.require("coefficients"));
    d.coefficients.alphaM = finite(c, "alpha_m");
    d.coefficients.alphaF = finite(c, "alpha_f");
    d.coefficients.beta = finite(c, "beta");
    d.coefficients.gamma = finite(c, "gamma");
    d.factorizations = count(h, "factorizations");
    d.solves = count64(h, "solves");
    d.parallelSolves = count64(h, "parallel_solves");
    d.dropperStateChanges = count(h, "dropper_state_changes");
    d.unsettledSteps = count(h, "unsettled_steps");
    d.heldSlack = count(h, "held_slack");
    d.maxSlackDroppers = count(h, "max_slack_droppers");
    d.linearSolver = h.require("linear_solver").string();
    const ObjectReader ph(h.require("phases_s"));
    d.phases = {finite(ph, "assembly"), finite(ph, "right_hand_side"), finite(ph, "solve"),
                finite(ph, "droppers"), finite(ph, "contact"),         finite(ph, "output")};
    d.frameNodes = count(h, "frame_nodes");
    const ObjectReader dc(h.require("dropper_clearance"));
    if (const auto m = dc.find("minimum_m")) {
        d.dropperClearance.minimum = m->number(json::kAnyValue);
    }
    d.dropperClearance.staticGap = finite(dc, "static_gap_m");
    d.dropperClearance.x = finite(dc, "x_m");
    d.dropperClearance.time = finite(dc, "time_s");
    for (const std::string& name : h.require("probes").strings()) {
        d.probes.push_back({name, {}, {}});
    }
    for (const Node& n : h.require("snapshots").items()) {
        const ObjectReader s(n);
        Snapshot snap;
        snap.time = finite(s, "time_s");
        snap.wire = s.require("wire").string();
        d.snapshots.push_back(std::move(snap));
    }
    for (const Node& n : h.require("pantographs").items()) {
        const ObjectReader p(n);
        PantographHistory ph2;
        ph2.name = p.require("name").string();
        ph2.staticContactForce = finite(p, "static_contact_force_N");
        ph2.aerodynamicLift = finite(p, "aerodynamic_lift_N");
        ph2.workingUplift = finite(p, "working_uplift_m");
        ph2.wireNames = p.require("wires").strings();
        ph2.wireForce.resize(ph2.wireNames.size());
        d.pantographs.push_back(std::move(ph2));
    }
    for (const Node& n : h.require("support_uplift").items()) {
        const ObjectReader u(n);
        d.supportUplift.push_back({u.require("wire").string(), u.require("section").string(),
                                   count(u, "support"), finite(u, "x_m"), finite(u, "max_uplift_m")});
    }
    for (const std::string& wire : h.require("envelopes").strings()) {
        d.envelopes.push_back({wire, {}, {}, {}});
    }
    return d;
}

template <class T> void readArray(std::ifstream& in, std::vector<T>& values, std::size_t n, const fs::path& file) {
    values.resize(n);
    in.read(reinterpret_cast<char*>(values.data()), static_cast<std::streamsize>(n * sizeof(T)));
    char pad[8];
    const std::size_t padding = padded(n * sizeof(T)) - n * sizeof(T);
    in.read(pad, static_cast<std::streamsize>(padding));
    if (!in) {
        refuse(file, "the file ends before its arrays do (truncated)");
    }
    if constexpr (std::endian::native == std::endian::big && sizeof(T) > 1) {
        for (T& v : values) {
            auto bits = std::bit_cast<std::array<unsigned char, sizeof(T)>>(v);
            std::reverse(bits.begin(), bits.end());
            v = std::bit_cast<T>(bits);
        }
    }
}

template <class T> void checkFinite(const std::vector<T>& values, const std::string& array, bool nanAllowed,
                                    const fs::path& file) {
    for (std::size_t i = 0; i < values.size(); ++i) {
        const T v = values[i];
        if (std::isinf(v) || (std::isnan(v) && !nanAllowed)) {
            refuse(file, "array " + array + ", value " + std::to_string(i) + ": " +
                             (std::isnan(v) ? "nan" : "inf") + " (every value must be finite)");
        }
    }
}

void expectCount(std::size_t got, std::size_t expected, const std::string& array, const std::string& what,
                 const fs::path& file) {
    if (got != expected) {
        refuse(file, "array " + array + " has " + std::to_string(got) + " values, expected " +
                         std::to_string(expected) + " (" + what + ")");
    }
}

void checkShape(const DynamicResult& d, const DynamicsFileShape& shape, const fs::path& file) {
    for (std::size_t i = 0; i < d.probes.size(); ++i) {
        const std::string p = "probe/" + std::to_string(i);
        expectCount(d.probes[i].displacement.size(), d.sampleTimes.size(), p + "/displacement", "one per sample time", file);
        expectCount(d.probes[i].velocity.size(), d.sampleTimes.size(), p + "/velocity", "one per sample time", file);
    }
    for (std::size_t i = 0; i < d.snapshots.size(); ++i) {
        expectCount(d.snapshots[i].uz.size(), d.snapshots[i].x.size(), "snapshot/" + std::to_string(i) + "/uz",
                    "one per node x", file);
    }
    for (std::size_t i = 0; i < d.pantographs.size(); ++i) {
        const PantographHistory& p = d.pantographs[i];
        const std::string a = "pantograph/" + std::to_string(i) + "/";
        const std::size_t n = p.position.size();
        expectCount(p.force.size(), n, a + "force", "one per position", file);
        expectCount(p.headHeight.size(), n, a + "head_height", "one per position", file);
        expectCount(p.lateral.size(), n, a + "lateral", "one per position", file);
        expectCount(p.momentum.size(), n, a + "momentum", "one per position", file);
        for (std::size_t w = 0; w < p.wireForce.size(); ++w) {
            expectCount(p.wireForce[w].size(), n, a + "wire_force/" + std::to_string(w), "one per position", file);
        }
        if (n == 0 || static_cast<std::int64_t>(n) > d.steps + 1) {
            refuse(file, "array " + a + "position has " + std::to_string(n) + " values, expected 1 to " +
                             std::to_string(d.steps + 1) + " (one per time step)");
        }
    }
    for (std::size_t i = 0; i < d.envelopes.size(); ++i) {
        const std::string a = "envelope/" + std::to_string(i) + "/";
        expectCount(d.envelopes[i].maxUz.size(), d.envelopes[i].x.size(), a + "max_uz", "one per node x", file);
        expectCount(d.envelopes[i].minUz.size(), d.envelopes[i].x.size(), a + "min_uz", "one per node x", file);
    }
    const std::size_t frames = d.frameTimes.size();
    if (frames > 0 && static_cast<std::size_t>(d.frameNodes) != shape.nodes) {
        refuse(file, "frame_nodes is " + std::to_string(d.frameNodes) + ", the model's mesh has " +
                         std::to_string(shape.nodes) + " nodes (the file is not of this model)");
    }
    expectCount(d.frameUz.size(), frames * static_cast<std::size_t>(d.frameNodes), "frame_uz",
                "frame_times x frame_nodes", file);
    if (!d.frameSlack.empty() || shape.droppers > 0) {
        expectCount(d.frameSlack.size(), frames * shape.droppers, "frame_slack", "frame_times x the mesh's droppers", file);
    }
    for (std::size_t i = 0; i < d.frameSlack.size(); ++i) {
        if (d.frameSlack[i] > 1) {
            refuse(file, "array frame_slack, value " + std::to_string(i) + ": " + std::to_string(d.frameSlack[i]) +
                             " (a dropper state is 0 or 1)");
        }
    }
}

std::uint32_t littleEndian32(const unsigned char* b) {
    return std::uint32_t(b[0]) | std::uint32_t(b[1]) << 8 | std::uint32_t(b[2]) << 16 | std::uint32_t(b[3]) << 24;
}

} // namespace

DynamicResult readDynamicsFile(const fs::path& file, const DynamicsFileShape& shape) {
    std::error_code ec;
    const fs::file_status status = fs::status(file, ec);
    if (ec || !fs::is_regular_file(status)) {
        refuse(file, ec ? ec.message() : fs::is_directory(status) ? "is a directory" : "not a regular file");
    }
    const std::uintmax_t size = fs::file_size(file, ec);
    if (ec) {
        refuse(file, ec.message());
    }
    if (size > kMaxDynamicsFileBytes) {
        refuse(file, "the file has " + std::to_string(size / (1024 * 1024)) + " MiB, more than the limit of " +
                         std::to_string(kMaxDynamicsFileBytes / (1024 * 1024)) + " MiB");
    }
    std::ifstream in(file, std::ios::binary);
    unsigned char start[16] = {};
    in.read(reinterpret_cast<char*>(start), sizeof start);
    if (!in || std::memcmp(start, kMagic, sizeof kMagic) != 0) {
        refuse(file, "not a dynamics file (no CATENDYN magic at its start)");
    }
    const std::uint32_t version = littleEndian32(start + 8), headerBytes = littleEndian32(start + 12);
    if (version != static_cast<std::uint32_t>(kDynamicsFileVersion)) {
        refuse(file, "version " + std::to_string(version) + ", this version reads " +
                         std::to_string(kDynamicsFileVersion));
    }
    if (headerBytes > kMaxHeaderBytes || headerBytes > size - 16) {
        refuse(file, "header of " + std::to_string(headerBytes) + " bytes in a file of " + std::to_string(size));
    }
    std::string text(headerBytes, '\0');
    in.read(text.data(), headerBytes);
    const Json header = parseResultJson(text, file);
    DynamicResult d = readingFile(file, [&] { return fromHeader(header); });
    const std::vector<ArraySpec> specs = arrayList(d);
    std::vector<std::size_t> counts;
    std::uintmax_t expected = 16 + headerBytes;
    readingFile(file, [&] {
        const std::vector<Node> arrays = ObjectReader(Node(header, "")).require("arrays").items();
        if (arrays.size() != specs.size()) {
            json::fail("/arrays", std::to_string(arrays.size()) + " arrays, the header's names give " +
                                      std::to_string(specs.size()));
        }
        for (std::size_t i = 0; i < specs.size(); ++i) {
            const ObjectReader a(arrays[i]);
            if (a.require("name").string() != specs[i].name || a.require("type").string() != nameOf(specs[i].type)) {
                a.fail("expected the array " + specs[i].name + " of type " + nameOf(specs[i].type));
            }
            const auto n = static_cast<std::size_t>(wholeNumber(
                a.require("count"), 0, static_cast<std::int64_t>(kMaxDynamicsFileBytes / sizeOf(specs[i].type))));
            counts.push_back(n);
            expected += padded(n * sizeOf(specs[i].type));
        }
        return 0;
    });
    if (expected != size) { // before the arrays are read: a cut or padded file costs nothing
        refuse(file, "the file has " + std::to_string(size) + " bytes, its header describes " +
                         std::to_string(expected) + " (truncated or damaged)");
    }
    const auto refs = arrayRefs(d);
    for (std::size_t i = 0; i < refs.size(); ++i) {
        if (refs[i].f64) {
            readArray(in, *refs[i].f64, counts[i], file);
            const bool lateral = specs[i].name.ends_with("/lateral"); // NaN: no contact
            checkFinite(*refs[i].f64, specs[i].name, lateral, file);
        } else if (refs[i].f32) {
            readArray(in, *refs[i].f32, counts[i], file);
            checkFinite(*refs[i].f32, specs[i].name, false, file);
        } else {
            readArray(in, *refs[i].u8, counts[i], file);
        }
    }
    checkShape(d, shape, file);
    return d;
}

} // namespace catenary
