#include "fem/Mesh.h"

#include "model/DiscretizationRule.h"
#include "model/Stitch.h"

#include "fem/GeometryDeviations.h"
#include "fem/MeshSize.h"
#include "io/ModelError.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <numeric>

namespace catenary {

namespace {

constexpr double kMergeTolerance = 1e-9; // m: break points closer than this are one node

double wireHeightAtSupports(const SectionSpec& section, const WireSpec& wire) {
    if (wire.heightAtSupports) {
        return *wire.heightAtSupports;
    }
    switch (wire.role) {
    case WireRole::Messenger:
    case WireRole::Stitch: return section.contactHeight + section.encumbrance;
    case WireRole::Contact:
    case WireRole::Auxiliary: return section.contactHeight;
    }
    return section.contactHeight;
}

struct SpanLocation {
    int span = -1;
    double xLeft = 0.0;
    double length = 0.0;
};

SpanLocation findSpan(const std::vector<double>& supportX, double x) {
    SpanLocation loc;
    const auto it = std::upper_bound(supportX.begin(), supportX.end(), x);
    int k = static_cast<int>(it - supportX.begin()) - 1;
    k = std::clamp(k, 0, static_cast<int>(supportX.size()) - 2);
    loc.span = k;
    loc.xLeft = supportX[k];
    loc.length = supportX[k + 1] - supportX[k];
    return loc;
}

// Height offset of a wire at x: linear between the offsets given at the supports.
double offsetAt(const WireSpec& wire, const std::vector<double>& supportX, double x) {
    if (wire.supportHeightOffsets.empty()) {
        return 0.0;
    }
    const SpanLocation loc = findSpan(supportX, x);
    auto at = [&](int k) {
        const auto i = static_cast<std::size_t>(k);
        return i < wire.supportHeightOffsets.size() ? wire.supportHeightOffsets[i] : 0.0;
    };
    const double xi = std::clamp((x - loc.xLeft) / loc.length, 0.0, 1.0);
    return at(loc.span) + (at(loc.span + 1) - at(loc.span)) * xi;
}

double staggerAt(const WireSpec& wire, const std::vector<double>& supportX, double x) {
    if (wire.stagger.empty()) {
        return 0.0;
    }
    const SpanLocation loc = findSpan(supportX, x);
    const auto n = wire.stagger.size();
    const double y0 = wire.stagger[static_cast<std::size_t>(loc.span) % n];
    const double y1 = wire.stagger[static_cast<std::size_t>(loc.span + 1) % n];
    const double xi = (x - loc.xLeft) / loc.length;
    return y0 + (y1 - y0) * xi; // straight in plan between supports
}

} // namespace

int Mesh::findWire(const std::string& name) const {
    for (std::size_t i = 0; i < wires.size(); ++i) {
        if (wires[i].name == name) {
            return static_cast<int>(i);
        }
    }
    return -1;
}

int Mesh::findWire(const std::string& name, double x) const {
    for (std::size_t i = 0; i < wires.size(); ++i) {
        if (wires[i].name == name && x >= wires[i].xStart - kMergeTolerance && x <= wires[i].xEnd + kMergeTolerance) {
            return static_cast<int>(i);
        }
    }
    return findWire(name);
}

bool Mesh::locate(int wire, double x, int& segment, double& weight2) const {
    const MeshWire& w = wires[static_cast<std::size_t>(wire)];
    if (w.nodes.size() < 2 || x < w.xStart - kMergeTolerance || x > w.xEnd + kMergeTolerance) {
        return false;
    }
    const auto begin = w.nodes.begin();
    auto it = std::upper_bound(begin, w.nodes.end(), x,
                               [this](double xv, int node) { return xv < nodes[node].design.x(); });
    int i = static_cast<int>(it - begin) - 1;
    i = std::clamp(i, 0, static_cast<int>(w.nodes.size()) - 2);
    const double x1 = nodes[w.nodes[i]].design.x();
    const double x2 = nodes[w.nodes[i + 1]].design.x();
    segment = i;
    weight2 = std::clamp((x - x1) / (x2 - x1), 0.0, 1.0);
    return true;
}

double designHeight(const Model& model, const MeshWire& wire, double x) {
    const SectionSpec& section = model.sections[static_cast<std::size_t>(wire.section)];
    std::vector<double> xs{section.start};
    for (double l : section.spanLengths) {
        xs.push_back(xs.back() + l);
    }
    const SpanLocation loc = findSpan(xs, x);
    const double xi = std::clamp((x - loc.xLeft) / loc.length, 0.0, 1.0);
    return wire.heightAtSupports + offsetAt(*wire.spec, xs, x) - 4.0 * wire.spec->presag * xi * (1.0 - xi);
}

namespace {

struct RawNode {
    Eigen::Vector3d position;
    int wire;
    double mass;
};

struct DropperPoint {
    int upper, lower, span; // wires as mesh wire indices
    double x;
    const DropperSpec* spec;
    double previousGap, nextGap; // m, to the neighbouring dropper or support
};

// One stitch wire of a section: its support and its clamp points on the messenger.
struct StitchPiece {
    int support = -1;
    double xFrom = 0.0, xTo = 0.0; // m, clamps
    int meshWire = -1;
};

// Builds the mesh section by section on raw node indices, then numbers the nodes along the
// track (banded matrices) and adds the wire segments between the renumbered nodes.
class MeshBuilder {
public:
    MeshBuilder(const Model& model, double hMax) : m_model(model), m_hMax(hMax) {
        if (model.geometryDeviations) {
            m_drawer = std::make_unique<DeviationDrawer>(*model.geometryDeviations);
        }
    }

    Mesh build() {
        for (std::size_t s = 0; s < m_model.sections.size(); ++s) {
            addSection(s);
        }
        numberAlongTrack();
        addWireSegments();
        return std::move(m_mesh);
    }

private:
    void addSection(std::size_t s) {
        const SectionSpec& section = m_model.sections[s];
        const std::vector<double> supportX = supportPositions(section);
        m_mesh.sectionSupportX.push_back(supportX);
        mapSectionWires(s, supportX);
        // Break points per wire of the section: supports, dropper points, stitch clamps.
        std::vector<std::vector<double>> breaks(section.wires.size(), supportX);
        const std::vector<DropperPoint> droppers = dropperPoints(s, supportX, breaks);
        for (std::size_t w = 0; w < section.wires.size(); ++w) {
            if (section.wires[w].role != WireRole::Stitch) {
                addWire(s, w, supportX, breaks[w]);
            }
        }
        for (std::size_t w = 0; w < section.wires.size(); ++w) {
            if (section.wires[w].role == WireRole::Stitch) {
                addStitchWires(s, w, supportX, breaks[w]);
            }
        }
        if (m_drawer) {
            for (std::size_t w = 0; w < section.wires.size(); ++w) {
                if (section.wires[w].role == WireRole::Contact) {
                    deviateContactWire(m_meshWireOf[w], supportX, droppers);
                }
            }
        }
        for (const DropperPoint& dp : droppers) {
            addDropper(s, dp);
        }
        addSupports(s, supportX);
    }

    // Mesh wire indices of the section's wires: the wires in their order, then one wire per
    // stitched support of a stitch wire.
    void mapSectionWires(std::size_t s, const std::vector<double>& supportX) {
        const SectionSpec& section = m_model.sections[s];
        int next = static_cast<int>(m_mesh.wires.size());
        m_meshWireOf.assign(section.wires.size(), -1);
        m_stitches.assign(section.wires.size(), {});
        for (std::size_t w = 0; w < section.wires.size(); ++w) {
            if (section.wires[w].role != WireRole::Stitch) {
                m_meshWireOf[w] = next++;
            }
        }
        for (std::size_t w = 0; w < section.wires.size(); ++w) {
            const WireSpec& spec = section.wires[w];
            if (spec.role != WireRole::Stitch) {
                continue;
            }
            const double half = 0.5 * spec.stitchLength.value_or(0.0);
            for (const int k : stitchedSupports(section, spec)) {
                const double x = supportX[static_cast<std::size_t>(k)];
                m_stitches[w].push_back({k, x - half, x + half, next++});
            }
        }
    }

    int wireIndexInSection(std::size_t s, const std::string& name) const {
        const SectionSpec& section = m_model.sections[s];
        for (std::size_t w = 0; w < section.wires.size(); ++w) {
            if (section.wires[w].name == name) {
                return static_cast<int>(w);
            }
        }
        throw ModelError("/sections/" + std::to_string(s), "unknown wire '" + name + "'");
    }

    // The mesh wire a dropper at x (p m into `span`) hangs from: the wire itself, or for a stitch
    // wire the stitch of the span's nearer support; -1 where that support has no stitch wire.
    int upperMeshWire(std::size_t s, int up, int span, double p, double x, std::size_t pattern,
                      std::size_t k) const {
        const SectionSpec& section = m_model.sections[s];
        const WireSpec& spec = section.wires[static_cast<std::size_t>(up)];
        if (spec.role != WireRole::Stitch) {
            return m_meshWireOf[static_cast<std::size_t>(up)];
        }
        const std::optional<int> support = stitchSupportOf(section, spec, span, p);
        if (!support) {
            return -1;
        }
        for (const StitchPiece& piece : m_stitches[static_cast<std::size_t>(up)]) {
            if (piece.support == *support && x > piece.xFrom + kMergeTolerance && x < piece.xTo - kMergeTolerance) {
                return piece.meshWire;
            }
        }
        throw ModelError("/sections/" + std::to_string(s) + "/droppers/" + std::to_string(pattern) +
                             "/positions_m/" + std::to_string(k),
                         "the dropper lies outside the stitch wire '" + spec.name + "' of support " +
                             std::to_string(*support));
    }

    std::vector<DropperPoint> dropperPoints(std::size_t s, const std::vector<double>& supportX,
                                            std::vector<std::vector<double>>& breaks) const {
        const SectionSpec& section = m_model.sections[s];
        std::vector<DropperPoint> points;
        for (std::size_t pattern = 0; pattern < section.droppers.size(); ++pattern) {
            const DropperSpec& d = section.droppers[pattern];
            const int up = wireIndexInSection(s, d.upperWire);
            const int lo = wireIndexInSection(s, d.lowerWire);
            std::vector<int> spans = d.spans;
            if (spans.empty()) {
                spans.resize(section.spanLengths.size());
                std::iota(spans.begin(), spans.end(), 0);
            }
            for (int span : spans) {
                const double length = section.spanLengths[static_cast<std::size_t>(span)];
                for (std::size_t k = 0; k < d.positions.size(); ++k) {
                    const double p = d.positions[k];
                    const double x = supportX[static_cast<std::size_t>(span)] + p;
                    const int upperWire = upperMeshWire(s, up, span, p, x, pattern, k);
                    if (upperWire < 0) {
                        continue; // a stitch dropper beside a support without a stitch wire
                    }
                    breaks[static_cast<std::size_t>(up)].push_back(x);
                    breaks[static_cast<std::size_t>(lo)].push_back(x);
                    const double previous = k > 0 ? p - d.positions[k - 1] : p;
                    const double next = k + 1 < d.positions.size() ? d.positions[k + 1] - p : length - p;
                    points.push_back({upperWire, m_meshWireOf[static_cast<std::size_t>(lo)], span, x, &d,
                                      previous, next});
                }
            }
        }
        // The stitch clamps are nodes of the messenger.
        const WireSpec* messenger = sectionMessenger(section);
        for (std::size_t w = 0; w < section.wires.size() && messenger; ++w) {
            for (const StitchPiece& piece : m_stitches[w]) {
                const auto mw = static_cast<std::size_t>(messenger - section.wires.data());
                breaks[mw].push_back(piece.xFrom);
                breaks[mw].push_back(piece.xTo);
            }
        }
        return points;
    }

    // The node positions of a wire: its break points, subdivided to at most hMax.
    std::vector<double> nodePositions(std::vector<double>& breaks) const {
        std::sort(breaks.begin(), breaks.end());
        std::vector<double> xs;
        for (double x : breaks) {
            if (xs.empty() || x - xs.back() > kMergeTolerance) {
                xs.push_back(x);
            }
        }
        std::vector<double> fine{xs.front()};
        for (std::size_t i = 1; i < xs.size(); ++i) {
            const double gap = xs[i] - xs[i - 1];
            const int n = std::max(1, static_cast<int>(std::ceil(gap / m_hMax - 1e-9)));
            for (int k = 1; k <= n; ++k) {
                fine.push_back(k == n ? xs[i] : xs[i - 1] + gap * k / n);
            }
        }
        return fine;
    }

    void addWire(std::size_t s, std::size_t w, const std::vector<double>& supportX, std::vector<double>& breaks) {
        const SectionSpec& section = m_model.sections[s];
        const WireSpec& spec = section.wires[w];
        MeshWire mw;
        mw.name = spec.name;
        mw.section = static_cast<int>(s);
        mw.role = spec.role;
        mw.spec = &spec;
        mw.xStart = supportX.front();
        mw.xEnd = supportX.back();
        mw.heightAtSupports = wireHeightAtSupports(section, spec);
        // Total weight per length hanging from a messenger, for its initial sag guess only.
        double carriedWeight = 0.0; // N/m
        for (const WireSpec& other : section.wires) {
            carriedWeight += other.massPerLength * m_model.gravity;
        }
        std::vector<std::pair<double, int>> nodesOfWire;
        const bool isMessenger = spec.role == WireRole::Messenger;
        for (double x : nodePositions(breaks)) {
            const SpanLocation loc = findSpan(supportX, x);
            const double xi = std::clamp((x - loc.xLeft) / loc.length, 0.0, 1.0);
            double z = mw.heightAtSupports + offsetAt(spec, supportX, x) - 4.0 * spec.presag * xi * (1.0 - xi);
            if (isMessenger && !section.droppers.empty() && m_model.gravity > 0.0) {
                // Starting guess: parabolic sag of the messenger under everything it carries.
                const double sag = carriedWeight * loc.length * loc.length / (8.0 * spec.tension);
                z -= 4.0 * sag * xi * (1.0 - xi);
            }
            const double y = staggerAt(spec, supportX, x);
            nodesOfWire.emplace_back(x, static_cast<int>(m_raw.size()));
            m_raw.push_back({Eigen::Vector3d(x, y, z), m_meshWireOf[w], 0.0});
            m_rawDz.push_back(0.0);
        }
        m_wireNodes.push_back(std::move(nodesOfWire));
        m_mesh.wires.push_back(std::move(mw));
    }

    // One wire per stitched support of a stitch wire: from clamp to clamp, its ends the
    // messenger's nodes there, its inner nodes straight between them to start with (the static
    // analysis finds its shape; it is cut to its tension like a wire on balance weights).
    void addStitchWires(std::size_t s, std::size_t w, const std::vector<double>& supportX, std::vector<double>& breaks) {
        const SectionSpec& section = m_model.sections[s];
        const WireSpec& spec = section.wires[w];
        const WireSpec* messengerSpec = sectionMessenger(section);
        const int messenger = m_meshWireOf[static_cast<std::size_t>(messengerSpec - section.wires.data())];
        for (const StitchPiece& piece : m_stitches[w]) {
            std::vector<double> own{piece.xFrom, supportX[static_cast<std::size_t>(piece.support)], piece.xTo};
            for (double x : breaks) {
                if (x > piece.xFrom && x < piece.xTo) {
                    own.push_back(x);
                }
            }
            const int first = nodeAt(messenger, piece.xFrom);
            const int last = nodeAt(messenger, piece.xTo);
            const Eigen::Vector3d a = m_raw[static_cast<std::size_t>(first)].position;
            const Eigen::Vector3d b = m_raw[static_cast<std::size_t>(last)].position;
            std::vector<std::pair<double, int>> nodesOfWire{{piece.xFrom, first}};
            const std::vector<double> xs = nodePositions(own);
            for (std::size_t i = 1; i + 1 < xs.size(); ++i) {
                const double xi = (xs[i] - piece.xFrom) / (piece.xTo - piece.xFrom);
                const Eigen::Vector3d p = a + xi * (b - a);
                const double y = staggerAt(*messengerSpec, supportX, xs[i]);
                nodesOfWire.emplace_back(xs[i], static_cast<int>(m_raw.size()));
                m_raw.push_back({Eigen::Vector3d(xs[i], y, p.z()), piece.meshWire, 0.0});
                m_rawDz.push_back(0.0);
            }
            nodesOfWire.emplace_back(piece.xTo, last);
            MeshWire mw;
            mw.name = spec.name;
            mw.section = static_cast<int>(s);
            mw.role = WireRole::Stitch;
            mw.spec = &spec;
            mw.xStart = piece.xFrom;
            mw.xEnd = piece.xTo;
            mw.heightAtSupports = wireHeightAtSupports(section, spec);
            mw.stitchSupport = piece.support;
            m_wireNodes.push_back(std::move(nodesOfWire));
            m_mesh.wires.push_back(std::move(mw));
        }
    }

    // Draws the height deviations of a contact wire at its supports and droppers (along the
    // track) and moves its nodes by them, linearly in between; before droppers and supports
    // take their geometry from the nodes.
    void deviateContactWire(int w, const std::vector<double>& supportX, const std::vector<DropperPoint>& droppers) {
        std::vector<std::pair<double, bool>> points; // x, at a support
        for (double x : supportX) {
            points.emplace_back(x, true);
        }
        for (const DropperPoint& dp : droppers) {
            if (dp.lower == w) {
                points.emplace_back(dp.x, false);
            }
        }
        std::sort(points.begin(), points.end());
        std::vector<double> xs, dzs;
        for (const auto& [x, atSupport] : points) {
            const double dz = m_drawer->contactHeight(x, atSupport);
            const DeviationKind kind = atSupport ? DeviationKind::SupportHeight : DeviationKind::DropperHeight;
            m_mesh.deviations.push_back({kind, w, nodeAt(w, x), x, dz});
            xs.push_back(x);
            dzs.push_back(dz);
        }
        for (const auto& [x, raw] : m_wireNodes[static_cast<std::size_t>(w)]) {
            const auto after = std::upper_bound(xs.begin(), xs.end(), x + kMergeTolerance);
            const std::size_t b = std::clamp<std::size_t>(static_cast<std::size_t>(after - xs.begin()), 1, xs.size() - 1);
            const double xi = std::clamp((x - xs[b - 1]) / (xs[b] - xs[b - 1]), 0.0, 1.0);
            const double dz = dzs[b - 1] + (dzs[b] - dzs[b - 1]) * xi;
            m_raw[static_cast<std::size_t>(raw)].position.z() += dz;
            m_rawDz[static_cast<std::size_t>(raw)] = dz;
        }
    }

    // The raw node of a mesh wire at x.
    int nodeAt(int meshWire, double x) const {
        const auto& list = m_wireNodes[static_cast<std::size_t>(meshWire)];
        const auto it = std::lower_bound(list.begin(), list.end(), x - kMergeTolerance,
                                         [](const std::pair<double, int>& a, double v) { return a.first < v; });
        return it->second;
    }

    void addDropper(std::size_t s, const DropperPoint& dp) {
        const int up = nodeAt(dp.upper, dp.x);
        const int lo = nodeAt(dp.lower, dp.x);
        m_raw[static_cast<std::size_t>(up)].mass += dp.spec->clampMassUpper;
        m_raw[static_cast<std::size_t>(lo)].mass += dp.spec->clampMassLower;
        MeshElement e;
        e.kind = ElementKind::Dropper;
        e.node1 = up;
        e.node2 = lo;
        e.designLength = (m_raw[static_cast<std::size_t>(up)].position - m_raw[static_cast<std::size_t>(lo)].position).norm();
        // Start taut, carrying about its share of the lower wire's weight, so that the first
        // iterations of the static analysis see the droppers' stiffness (form-finding then
        // sets the exact length).
        const double tributary = 0.5 * (dp.nextGap + dp.previousGap);                 // m
        const double load = (m_mesh.wires[static_cast<std::size_t>(dp.lower)].spec->massPerLength * tributary +
                             dp.spec->clampMassLower) * m_model.gravity;               // N
        e.restLength = e.designLength * dp.spec->axialStiffness / (dp.spec->axialStiffness + load);
        e.axialStiffness = dp.spec->axialStiffness;
        e.massPerLength = dp.spec->massPerLength;
        e.tensionOnly = true;
        e.owner = static_cast<int>(m_mesh.droppers.size());
        MeshDropper md;
        md.element = static_cast<int>(m_mesh.elements.size());
        md.section = static_cast<int>(s);
        md.span = dp.span;
        md.x = dp.x;
        md.upperNode = up;
        md.lowerNode = lo;
        md.lowerWire = dp.lower;
        md.heightDeviation = m_rawDz[static_cast<std::size_t>(lo)];
        md.designLowerHeight = m_raw[static_cast<std::size_t>(lo)].position.z() - md.heightDeviation;
        if (m_drawer) {
            md.lengthDeviation = m_drawer->dropperLength();
            m_mesh.deviations.push_back({DeviationKind::DropperLength, md.lowerWire, lo, dp.x, md.lengthDeviation});
        }
        m_mesh.elements.push_back(e);
        m_mesh.droppers.push_back(md);
    }

    void addSupports(std::size_t s, const std::vector<double>& supportX) {
        const SectionSpec& section = m_model.sections[s];
        for (std::size_t k = 0; k < supportX.size(); ++k) {
            const bool isEnd = k == 0 || k + 1 == supportX.size();
            for (std::size_t w = 0; w < section.wires.size(); ++w) {
                if (section.wires[w].role == WireRole::Stitch) {
                    continue; // free at the support, held by its clamps on the messenger
                }
                SupportSpec spec = section.ends;
                if (!isEnd) {
                    spec = SupportSpec{};
                    for (const WireSupportSpec& ws : section.supports) {
                        if (ws.wire == section.wires[w].name) {
                            spec = ws.support;
                        }
                    }
                }
                MeshSupport ms;
                ms.node = nodeAt(m_meshWireOf[w], supportX[k]);
                ms.spec = spec;
                ms.section = static_cast<int>(s);
                ms.index = static_cast<int>(k);
                ms.isEnd = isEnd;
                ms.x = supportX[k];
                m_raw[static_cast<std::size_t>(ms.node)].mass += spec.mass;
                if (spec.kind == SupportKind::Truss) {
                    addTrussMembers(ms, spec);
                }
                m_mesh.supports.push_back(ms);
            }
        }
    }

    void addTrussMembers(const MeshSupport& ms, const SupportSpec& spec) {
        for (const TrussMember& m : spec.members) {
            MeshElement e;
            e.kind = ElementKind::TrussMember;
            e.node1 = ms.node;
            e.node2 = -1;
            e.anchor = m_raw[static_cast<std::size_t>(ms.node)].position + Eigen::Vector3d(m.dx, m.dy, m.dz);
            e.designLength = Eigen::Vector3d(m.dx, m.dy, m.dz).norm();
            e.restLength = e.designLength; // stress-free in the design configuration
            e.axialStiffness = m.axialStiffness;
            e.massPerLength = m.massPerLength;
            e.tensionOnly = false;
            e.owner = static_cast<int>(m_mesh.supports.size());
            m_mesh.elements.push_back(e);
        }
    }

    // Number the nodes along the track so that matrices are banded.
    void numberAlongTrack() {
        std::vector<int> order(m_raw.size());
        std::iota(order.begin(), order.end(), 0);
        std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
            const double xa = m_raw[static_cast<std::size_t>(a)].position.x();
            const double xb = m_raw[static_cast<std::size_t>(b)].position.x();
            if (std::abs(xa - xb) > kMergeTolerance) {
                return xa < xb;
            }
            return m_raw[static_cast<std::size_t>(a)].wire < m_raw[static_cast<std::size_t>(b)].wire;
        });
        m_newIndex.assign(m_raw.size(), 0);
        m_mesh.nodes.resize(m_raw.size());
        for (std::size_t i = 0; i < order.size(); ++i) {
            const RawNode& r = m_raw[static_cast<std::size_t>(order[i])];
            m_newIndex[static_cast<std::size_t>(order[i])] = static_cast<int>(i);
            m_mesh.nodes[i].design = r.position;
            m_mesh.nodes[i].wire = r.wire;
            m_mesh.nodes[i].lumpedMass = r.mass;
        }
        auto remap = [&](int& n) {
            if (n >= 0) {
                n = m_newIndex[static_cast<std::size_t>(n)];
            }
        };
        for (MeshElement& e : m_mesh.elements) {
            remap(e.node1);
            remap(e.node2);
        }
        for (MeshDropper& d : m_mesh.droppers) {
            remap(d.upperNode);
            remap(d.lowerNode);
        }
        for (MeshSupport& sp : m_mesh.supports) {
            remap(sp.node);
        }
        for (MeshDeviation& d : m_mesh.deviations) {
            remap(d.node);
        }
    }

    // Wire segments, created after renumbering.
    void addWireSegments() {
        for (std::size_t w = 0; w < m_mesh.wires.size(); ++w) {
            MeshWire& mw = m_mesh.wires[w];
            for (const auto& [x, rawIndex] : m_wireNodes[w]) {
                (void)x;
                mw.nodes.push_back(m_newIndex[static_cast<std::size_t>(rawIndex)]);
            }
            for (std::size_t i = 0; i + 1 < mw.nodes.size(); ++i) {
                MeshElement e;
                e.kind = ElementKind::WireSegment;
                e.node1 = mw.nodes[i];
                e.node2 = mw.nodes[i + 1];
                e.designLength = (m_mesh.nodes[static_cast<std::size_t>(e.node2)].design -
                                  m_mesh.nodes[static_cast<std::size_t>(e.node1)].design)
                                     .norm();
                const double ea = mw.spec->axialStiffness;
                // Unstretched length that carries the design tension in the design configuration.
                e.restLength = e.designLength * ea / (ea + mw.spec->tension);
                e.axialStiffness = ea;
                e.massPerLength = mw.spec->massPerLength;
                e.tensionOnly = true;
                e.owner = static_cast<int>(w);
                mw.elements.push_back(static_cast<int>(m_mesh.elements.size()));
                m_mesh.elements.push_back(e);
            }
        }
    }

    const Model& m_model;
    double m_hMax;
    Mesh m_mesh;
    std::vector<RawNode> m_raw;
    std::vector<double> m_rawDz; // m, height deviation applied to each raw node
    std::unique_ptr<DeviationDrawer> m_drawer; // with "geometry_deviations" only
    // Per wire: sorted break points x -> raw node index.
    std::vector<std::vector<std::pair<double, int>>> m_wireNodes;
    std::vector<int> m_newIndex; // raw node index -> node number along the track
    // Of the section being added: the mesh wire of each of its wires (-1 for a stitch wire) and
    // the stitch wires of each.
    std::vector<int> m_meshWireOf;
    std::vector<std::vector<StitchPiece>> m_stitches;
};

} // namespace

Mesh buildMesh(const Model& model) {
    const double hMax = elementLength(model);
    if (!(hMax > 0.0)) {
        throw ModelError("/discretization/max_element_length_m", "must be > 0");
    }
    checkMeshSize(model); // before anything is allocated
    return MeshBuilder(model, hMax).build();
}

} // namespace catenary
