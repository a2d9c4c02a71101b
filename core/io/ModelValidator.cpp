#include "io/ModelIO.h"
#include "model/DiscretizationRule.h"
#include "model/Stitch.h"

#include "io/DeviationsFormat.h"
#include "io/ModelFormat.h"
#include "io/ModelError.h"
#include "io/RunBounds.h"
#include "util/NumberText.h"

#include <algorithm>
#include <map>
#include <set>
#include <string>
#include <tuple>
#include <vector>

namespace catenary {
namespace {

using namespace modelformat;

constexpr double kPositionTolerance = 1e-6; // m, dropper positions closer than this coincide
constexpr double kHeightTolerance = 1e-9;   // m, allowance for rounding in the height checks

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
        checkGeometryDeviations(m);
        checkWireSag(m); // the fields they use are checked above
        if (m.discretization.accuracy) {
            chooseDiscretization(m, *m.discretization.accuracy); // a rule that cannot apply is refused here
        }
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
        checkSpans(s, path);
        checkSectionWires(index, path);
        for (std::size_t k = 0; k < s.droppers.size(); ++k) {
            checkDropper(s, s.droppers[k], child(path + "/droppers", k));
        }
        checkDropperOverlaps(s, path);
        checkSupport(s.ends, path + "/supports/ends");
        checkIntermediateSupports(s, path);
    }

    void checkSpans(const SectionSpec& s, const std::string& path) const {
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
    }

    // Each wire on its own, unique names across the model, and the wire roles a section allows.
    void checkSectionWires(std::size_t index, const std::string& path) {
        const SectionSpec& s = m_model.sections[index];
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
        for (std::size_t j = 0; j < s.wires.size(); ++j) {
            checkStitch(s, s.wires[j], child(path + "/wires", j));
        }
    }

    void checkIntermediateSupports(const SectionSpec& s, const std::string& path) const {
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

    // A stitch wire needs its length and a messenger to be clamped to, and fits between the
    // neighbouring supports; other wires take no stitch keys.
    void checkStitch(const SectionSpec& s, const WireSpec& wire, const std::string& path) const {
        if (wire.role != WireRole::Stitch) {
            if (wire.stitchLength) {
                fail(path + "/stitch_length_m", "only for a wire of role 'stitch'");
            }
            if (!wire.stitchSupports.empty()) {
                fail(path + "/stitch_supports", "only for a wire of role 'stitch'");
            }
            return;
        }
        if (!wire.stitchLength) {
            fail(path, "missing key 'stitch_length_m' (a stitch wire's length, clamp to clamp)");
        }
        if (!sectionMessenger(s)) {
            fail(path + "/role", "a stitch wire is clamped to the messenger, and section " + inQuotes(s.name) +
                                     " has none");
        }
        const int supports = static_cast<int>(s.spanLengths.size()) + 1;
        std::set<int> seen;
        for (std::size_t q = 0; q < wire.stitchSupports.size(); ++q) {
            const int k = wire.stitchSupports[q];
            const std::string at = child(path + "/stitch_supports", q);
            if (k <= 0 || k >= supports - 1) {
                fail(at, "support " + std::to_string(k) + " is not an intermediate support of section " +
                             inQuotes(s.name) + " (1 to " + std::to_string(supports - 2) +
                             "; a stitch wire needs a span on both sides)");
            }
            if (!seen.insert(k).second) {
                fail(at, "support " + std::to_string(k) + " is listed twice");
            }
        }
        const double length = *wire.stitchLength;
        for (const int k : stitchedSupports(s, wire)) {
            for (const int span : {k - 1, k}) {
                const double spanLength = s.spanLengths[static_cast<std::size_t>(span)];
                if (length > spanLength + kPositionTolerance) {
                    fail(path + "/stitch_length_m",
                         "a stitch wire of " + formatNumber(length) + " m is longer than span " +
                             std::to_string(span) + " (" + formatNumber(spanLength) + " m) beside support " +
                             std::to_string(k) + ": its clamps would pass those of the next support");
                }
            }
        }
    }

    // Droppers on a stitch wire lie inside the stitch wire of their support and carry a contact
    // wire; no dropper carries a stitch wire (it hangs from the messenger by its clamps).
    void checkStitchDroppers(const SectionSpec& s, const DropperSpec& d, const WireSpec& upper,
                             const WireSpec& lower, const std::string& path) const {
        if (lower.role == WireRole::Stitch) {
            fail(path + "/lower_wire", "a stitch wire hangs from the messenger by its clamps; no dropper carries it");
        }
        if (upper.role != WireRole::Stitch || !upper.stitchLength) {
            return;
        }
        if (lower.role != WireRole::Contact) {
            fail(path + "/lower_wire", "droppers on the stitch wire " + inQuotes(upper.name) + " carry a contact wire");
        }
        const double half = 0.5 * *upper.stitchLength;
        for (std::size_t span = 0; span < s.spanLengths.size(); ++span) {
            if (!appliesTo(d, span)) {
                continue;
            }
            for (std::size_t q = 0; q < d.positions.size(); ++q) {
                const int sp = static_cast<int>(span);
                const std::optional<int> support = stitchSupportOf(s, upper, sp, d.positions[q]);
                const double distance = distanceFromSupport(s, sp, d.positions[q]);
                if (support && !(distance < half - kPositionTolerance)) {
                    fail(child(path + "/positions_m", q),
                         "dropper at " + formatNumber(d.positions[q]) + " m in span " + std::to_string(span) +
                             " is " + formatNumber(distance) + " m from support " + std::to_string(*support) +
                             ", outside the stitch wire " + inQuotes(upper.name) + " (it reaches " +
                             formatNumber(half) + " m either side of the support)");
                }
            }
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
        checkDropperSpans(s, d, path);
        checkDropperPositions(s, d, path);
        checkStitchDroppers(s, d, *upper, *lower, path);
        checkDropperHeights(s, *upper, *lower, path);
    }

    void checkDropperSpans(const SectionSpec& s, const DropperSpec& d, const std::string& path) const {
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
    }

    // Strictly increasing, and inside every span the pattern applies to.
    void checkDropperPositions(const SectionSpec& s, const DropperSpec& d, const std::string& path) const {
        const std::size_t spanCount = s.spanLengths.size();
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
    }

    // The upper wire above the lower one at the supports, and the lower wire's presag smaller
    // than the gap (a dropper of zero or negative length otherwise).
    void checkDropperHeights(const SectionSpec& s, const WireSpec& upper, const WireSpec& lower,
                             const std::string& path) const {
        const double upperHeight = supportHeight(s, upper);
        const double lowerHeight = supportHeight(s, lower);
        const double gap = upperHeight - lowerHeight;
        if (!(gap > kHeightTolerance)) {
            fail(path, "upper wire " + inQuotes(upper.name) + " (" + formatDerived(upperHeight) +
                           " m at the supports) must be higher than lower wire " + inQuotes(lower.name) +
                           " (" + formatDerived(lowerHeight) + " m)");
        }
        if (!(lower.presag < gap - kHeightTolerance)) {
            fail(path, "presag of lower wire " + inQuotes(lower.name) + " (" + formatNumber(lower.presag) +
                           " m) must be less than its distance below " + inQuotes(upper.name) +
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
                const WireSpec* upper = findWire(s, d.upperWire);
                for (std::size_t q = 0; q < d.positions.size(); ++q) {
                    const bool hung = !upper || upper->role != WireRole::Stitch ||
                                      stitchSupportOf(s, *upper, static_cast<int>(span), d.positions[q]);
                    if (hung) { // a stitch dropper beside a support without a stitch wire is not hung
                        entries.push_back({&d.lowerWire, d.positions[q], k, q});
                    }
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

} // namespace

void validateModel(const Model& model) {
    Validator(model).run();
}

} // namespace catenary
