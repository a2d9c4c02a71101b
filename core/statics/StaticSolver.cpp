#include "statics/StaticSolver.h"

#include "fem/Assembly.h"
#include "fem/SupportConstraints.h"
#include "io/ModelError.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <cstdio>
#include <cstdlib>

namespace catenary {

namespace {

using Eigen::Vector3d;

// The static analysis runs in two phases. Design: the line under its own weight with the spring
// supports held at their design height (their preload is the reaction found). Loaded (only when
// the model has static loads): the spring supports become springs carrying that preload, and
// the static loads are added, so that the loaded state is consistent with the dynamic model.
enum class Phase { Design, Loaded };

// Slots held (fem/SupportConstraints): in the design phase the spring supports also vertically.
std::vector<std::array<bool, 3>> staticConstraints(const Mesh& mesh, Phase phase) {
    SupportRules rules;
    rules.springsHeldVertically = phase == Phase::Design;
    return supportConstraints(mesh, rules);
}

std::vector<Vector3d> externalForces(const Model& model, const Mesh& mesh, Phase phase) {
    std::vector<Vector3d> f(mesh.nodes.size(), Vector3d::Zero());
    const double g = model.gravity;
    for (std::size_t n = 0; n < mesh.nodes.size(); ++n) {
        f[n].z() -= mesh.nodes[n].lumpedMass * g;
    }
    for (const MeshElement& e : mesh.elements) {
        const double half = 0.5 * e.massPerLength * e.designLength * g;
        f[static_cast<std::size_t>(e.node1)].z() -= half;
        if (e.node2 >= 0) {
            f[static_cast<std::size_t>(e.node2)].z() -= half;
        }
    }
    for (std::size_t i = 0; i < model.loads.size(); ++i) {
        const LoadSpec& load = model.loads[i];
        if (load.kind != LoadKind::StaticPoint || phase == Phase::Design) {
            continue;
        }
        const int w = mesh.findWire(load.wire, load.x);
        int seg = 0;
        double w2 = 0.0;
        if (w < 0 || !mesh.locate(w, load.x, seg, w2)) {
            throw ModelError("/loads/" + std::to_string(i), "load position is not on wire '" + load.wire + "'");
        }
        const MeshWire& wire = mesh.wires[static_cast<std::size_t>(w)];
        const Vector3d force(0.0, load.lateralForce, load.force);
        f[static_cast<std::size_t>(wire.nodes[static_cast<std::size_t>(seg)])] += (1.0 - w2) * force;
        f[static_cast<std::size_t>(wire.nodes[static_cast<std::size_t>(seg) + 1])] += w2 * force;
    }
    return f;
}

class Equilibrium {
public:
    // springPreload: vertical force of each spring support (Mesh::supports order) at its design
    // height, used in the loaded phase.
    Equilibrium(const Model& model, Mesh& mesh, Phase phase, const std::vector<double>& springPreload = {})
        : m_model(model), m_mesh(mesh), m_dofs(numberDofs(mesh, staticConstraints(mesh, phase))),
          m_external(externalForces(model, mesh, phase)) {
        if (phase == Phase::Loaded) {
            for (std::size_t i = 0; i < mesh.supports.size(); ++i) {
                const MeshSupport& sp = mesh.supports[i];
                if (sp.spec.kind == SupportKind::Spring) {
                    m_springs.push_back({sp.node, sp.spec.stiffness});
                    m_external[static_cast<std::size_t>(sp.node)].z() += springPreload[i];
                }
            }
        }
        // Element chords in the design configuration, computed once: the state is the
        // displacement from the design, so element vectors keep full precision far along the
        // track (x of 1000 m would otherwise cost three digits of the axial strain).
        for (const MeshElement& e : mesh.elements) {
            const Vector3d& x1 = mesh.nodes[static_cast<std::size_t>(e.node1)].design;
            const Vector3d x2 = e.node2 >= 0 ? mesh.nodes[static_cast<std::size_t>(e.node2)].design : e.anchor;
            m_chord.push_back(x2 - x1);
        }
    }

    const DofMap& dofs() const { return m_dofs; }

    // Out-of-balance forces at all nodes (external minus internal), and optionally the tangent.
    // u: displacements of the nodes from their design positions (m).
    void evaluate(const std::vector<Vector3d>& u, std::vector<Vector3d>& residual, BandMatrix* tangent,
                  std::vector<double>* forces) const {
        residual = m_external;
        if (tangent) {
            tangent->setZero();
        }
        if (forces) {
            forces->assign(m_mesh.elements.size(), 0.0);
        }
        for (std::size_t i = 0; i < m_mesh.elements.size(); ++i) {
            const MeshElement& e = m_mesh.elements[i];
            Vector3d chord = m_chord[i] - u[static_cast<std::size_t>(e.node1)];
            if (e.node2 >= 0) {
                chord += u[static_cast<std::size_t>(e.node2)];
            }
            const LinkState s = linkState(Vector3d::Zero(), chord, e.restLength, e.axialStiffness, e.tensionOnly);
            const Vector3d f = s.force * s.direction; // force on end 1 towards end 2
            residual[static_cast<std::size_t>(e.node1)] += f;
            if (e.node2 >= 0) {
                residual[static_cast<std::size_t>(e.node2)] -= f;
            }
            if (forces) {
                (*forces)[i] = s.force;
            }
            if (tangent) {
                addLinkBlock(*tangent, m_dofs, e.node1, e.node2, linkTangent(s, e.restLength, e.axialStiffness));
            }
        }
        for (const Spring& sp : m_springs) {
            residual[static_cast<std::size_t>(sp.node)].z() -= sp.stiffness * u[static_cast<std::size_t>(sp.node)].z();
            const int d = m_dofs.dof(sp.node, 2);
            if (tangent && d >= 0) {
                tangent->add(d, d, sp.stiffness);
            }
        }
    }

    double maxFree(const std::vector<Vector3d>& r) const {
        double m = 0.0;
        for (std::size_t n = 0; n < r.size(); ++n) {
            for (int c = 0; c < 3; ++c) {
                if (m_dofs.dof(static_cast<int>(n), c) >= 0) {
                    m = std::max(m, std::abs(r[n][c]));
                }
            }
        }
        return m;
    }

    // Newton (with backtracking line search) or relaxed fixed-point iteration from x.
    bool solve(std::vector<Vector3d>& x, StaticResult& result, std::stop_token stop) const {
        const StaticsSpec& spec = m_model.statics;
        BandMatrix K(m_dofs.count, m_dofs.bandwidth);
        BandCholesky chol;
        std::vector<Vector3d> r, rTrial;
        std::vector<Vector3d> xTrial;
        std::vector<double> rhs(static_cast<std::size_t>(m_dofs.count));
        evaluate(x, r, &K, nullptr);
        double norm = maxFree(r);
        for (int it = 0; it < spec.maxIterations; ++it) {
            if (stop.stop_requested()) {
                throw Cancelled();
            }
            result.residual = norm;
            if (norm <= spec.tolerance) {
                return true;
            }
            ++result.iterations;
            for (std::size_t n = 0; n < x.size(); ++n) {
                for (int c = 0; c < 3; ++c) {
                    const int d = m_dofs.dof(static_cast<int>(n), c);
                    if (d >= 0) {
                        rhs[static_cast<std::size_t>(d)] = r[n][c];
                    }
                }
            }
            const int info = chol.factorize(K);
            if (info != 0) {
                result.message =
                    "stiffness matrix is singular at " + describeDof(info - 1) +
                    " (a direction nothing holds: a slack wire or dropper, e.g. a tension_N too low "
                    "for the weight and loads it carries)";
                return false;
            }
            chol.solveInPlace(rhs.data());
            double step = spec.method == StaticMethod::FixedPoint ? spec.relaxation : 1.0;
            const int maxHalvings = spec.method == StaticMethod::FixedPoint ? 0 : 12;
            for (int h = 0;; ++h) {
                xTrial = x;
                for (std::size_t n = 0; n < x.size(); ++n) {
                    for (int c = 0; c < 3; ++c) {
                        const int d = m_dofs.dof(static_cast<int>(n), c);
                        if (d >= 0) {
                            xTrial[n][c] += step * rhs[static_cast<std::size_t>(d)];
                        }
                    }
                }
                evaluate(xTrial, rTrial, &K, nullptr);
                const double trialNorm = maxFree(rTrial);
                if (trialNorm < norm || h >= maxHalvings) {

                    x.swap(xTrial);
                    r.swap(rTrial);
                    norm = trialNorm;
                    break;
                }
                step *= 0.5;
            }
            if (!std::isfinite(norm)) {
                result.message = "iteration diverged (non-finite residual)";
                return false;
            }
        }
        result.residual = norm;
        if (norm <= spec.tolerance) {
            return true;
        }
        result.message = "no equilibrium within " + std::to_string(spec.maxIterations) +
                         " iterations (residual " + std::to_string(norm) + " N)";
        return false;
    }

    std::string describeDof(int dof) const {
        for (std::size_t n = 0; n < m_mesh.nodes.size(); ++n) {
            for (int c = 0; c < 3; ++c) {
                if (m_dofs.dof(static_cast<int>(n), c) == dof) {
                    const MeshNode& node = m_mesh.nodes[n];
                    const std::string wire =
                        node.wire >= 0 ? m_mesh.wires[static_cast<std::size_t>(node.wire)].name : "?";
                    return "wire '" + wire + "' x = " + std::to_string(node.design.x()) + " m, direction " +
                           "xyz"[c];
                }
            }
        }
        return "DOF " + std::to_string(dof);
    }

private:
    const Model& m_model;
    Mesh& m_mesh;
    DofMap m_dofs;
    std::vector<Vector3d> m_external;
    std::vector<Vector3d> m_chord;
    struct Spring {
        int node;
        double stiffness; // N/m
    };
    std::vector<Spring> m_springs;
};

} // namespace

namespace {

Vector3d positionOf(const Mesh& mesh, const std::vector<Vector3d>& u, int node) {
    return Vector3d(mesh.nodes[static_cast<std::size_t>(node)].design + u[static_cast<std::size_t>(node)]);
}

// True where a segment of a messenger lies between the clamps of a stitch wire: the stitch wire
// pulls the clamps together, so the messenger carries less than its balance weight there.
bool betweenStitchClamps(const Mesh& mesh, const MeshWire& w, const MeshElement& e) {
    if (w.role != WireRole::Messenger) {
        return false;
    }
    const double x = 0.5 * (mesh.nodes[static_cast<std::size_t>(e.node1)].design.x() +
                            mesh.nodes[static_cast<std::size_t>(e.node2)].design.x());
    return std::any_of(mesh.wires.begin(), mesh.wires.end(), [&](const MeshWire& s) {
        return s.stitchSupport >= 0 && s.section == w.section && x > s.xStart && x < s.xEnd;
    });
}

// N, the mean horizontal tension of a wire over its segments (on a messenger, outside the stitch
// clamps); nullopt when no segment counts.
std::optional<double> meanHorizontalTension(const Mesh& mesh, const MeshWire& w, const std::vector<Vector3d>& u,
                                            const std::vector<double>& forces) {
    double h = 0.0;
    int counted = 0;
    for (int ei : w.elements) {
        const MeshElement& e = mesh.elements[static_cast<std::size_t>(ei)];
        if (betweenStitchClamps(mesh, w, e)) {
            continue;
        }
        const Vector3d d = positionOf(mesh, u, e.node2) - positionOf(mesh, u, e.node1);
        h += forces[static_cast<std::size_t>(ei)] * std::abs(d.x()) / d.norm();
        ++counted;
    }
    if (counted == 0) {
        return std::nullopt;
    }
    return h / static_cast<double>(counted);
}

// Balance weights: the rest-length factor of each automatically tensioned wire whose mean
// horizontal tension misses the design one (a stitch wire is cut to its tension in the same
// way, as it is tensioned when built).
std::vector<std::pair<int, double>> balanceWeightFactors(const Mesh& mesh, const std::vector<Vector3d>& u,
                                                         const std::vector<double>& forces) {
    std::vector<std::pair<int, double>> factors; // wire, rest-length factor
    for (std::size_t wi = 0; wi < mesh.wires.size(); ++wi) {
        const MeshWire& w = mesh.wires[wi];
        if (w.spec->tensioning != Tensioning::Automatic) {
            continue;
        }
        const std::optional<double> mean = meanHorizontalTension(mesh, w, u, forces);
        if (!mean) {
            continue;
        }
        const double h = *mean;
        const double target = w.spec->tension;
        if (std::abs(h - target) > 1e-7 * target) { // 2 mN at 20 kN: above the round-off of H
            const double ea = w.spec->axialStiffness;
            factors.emplace_back(static_cast<int>(wi), (ea + h) / (ea + target));
        }
    }
    return factors;
}

// A dropper only pulls: where a deviated target lies below the shape the lower wire takes by its
// tension between its neighbours, the dropper goes slack and no length reaches the target. Such a
// dropper (lower wire too high, less than 1 mN of force) is cut just taut instead and left out of
// the height error. Only with geometry deviations: a design target out of reach stays an error.
constexpr double kTautForce = 1e-3; // N

bool unreachable(const Mesh& mesh, const MeshDropper& d, const std::vector<Vector3d>& u,
                 const std::vector<double>& forces, double tolerance) {
    return !mesh.deviations.empty() && forces[static_cast<std::size_t>(d.element)] < kTautForce &&
           u[static_cast<std::size_t>(d.lowerNode)].z() > tolerance;
}

// Form-finding: a contact wire hanging too low needs a shorter dropper: the stretched length
// l = l0 (1 + N/EA) changes by the height error (u_z = height - design height).
void correctDropperLengths(Mesh& mesh, const std::vector<Vector3d>& u, const std::vector<double>& forces,
                           double tolerance) {
    for (const MeshDropper& d : mesh.droppers) {
        MeshElement& e = mesh.elements[static_cast<std::size_t>(d.element)];
        if (unreachable(mesh, d, u, forces, tolerance)) {
            e.restLength = (positionOf(mesh, u, d.upperNode) - positionOf(mesh, u, d.lowerNode)).norm();
            continue;
        }
        const double strain = forces[static_cast<std::size_t>(d.element)] / e.axialStiffness;
        const double error = u[static_cast<std::size_t>(d.lowerNode)].z();
        e.restLength = std::max(e.restLength + error / (1.0 + strain), 1e-4);
    }
}

// The outer corrections converge linearly: every error shrinks by about the same ratio per
// iteration. On a stitched line that ratio is near 0.9 (a stitch wire gives way under its
// droppers and its tension follows its length softly, so each correction reaches only a tenth of
// its target), which takes over a hundred iterations. When the ratio has held steady for three
// iterations, the remaining corrections form a geometric series: the rest lengths jump to its
// sum, L + dL rho / (1 - rho) (Aitken's extrapolation), and the plain corrections resume from
// there, so the final state is still an equilibrium of the final rest lengths within the
// tolerances.
struct OuterAcceleration {
    std::vector<double> previous; // rest lengths before the last correction
    double lastError = 0.0, lastRatio = 0.0;
    int steady = 0; // iterations with a steady ratio

    // a ratio of at most 0.95 (a jump of at most 19 corrections), steady to 2 %
    static constexpr double kMinRatio = 0.5, kMaxRatio = 0.95, kSteady = 0.02;

    void remember(const Mesh& mesh) {
        previous.resize(mesh.elements.size());
        for (std::size_t e = 0; e < mesh.elements.size(); ++e) {
            previous[e] = mesh.elements[e].restLength;
        }
    }

    // After a correction with the error measure `error` before it: extrapolates when steady.
    void extrapolate(Mesh& mesh, double error) {
        const double ratio = lastError > 0.0 ? error / lastError : 0.0;
        const bool steadyNow = ratio > kMinRatio && ratio < kMaxRatio && std::abs(ratio - lastRatio) < kSteady * ratio;
        steady = steadyNow ? steady + 1 : 0;
        lastError = error;
        lastRatio = ratio;
        if (steady < 2) {
            return;
        }
        const double gain = ratio / (1.0 - ratio);
        for (std::size_t e = 0; e < mesh.elements.size(); ++e) {
            double& l = mesh.elements[e].restLength;
            l = std::max(l + gain * (l - previous[e]), 1e-4);
        }
        steady = 0;
        lastError = 0.0; // the next ratios start afresh
    }
};

// The largest relative tension error of the automatically tensioned wires.
double tensionError(const Mesh& mesh, const std::vector<Vector3d>& u, const std::vector<double>& forces) {
    double worst = 0.0;
    for (const MeshWire& w : mesh.wires) {
        if (w.spec->tensioning == Tensioning::Automatic) {
            if (const std::optional<double> h = meanHorizontalTension(mesh, w, u, forces)) {
                worst = std::max(worst, std::abs(*h - w.spec->tension) / w.spec->tension);
            }
        }
    }
    return worst;
}

// Equilibrium with the outer corrections (balance-weight tensions, dropper form-finding).
// Corrections are applied only while some target is missed, so that the final state is an
// equilibrium of the final rest lengths.
bool equilibrate(const Equilibrium& eq, bool formFinding, const StaticsSpec& spec, Mesh& mesh,
                 std::vector<Vector3d>& u, StaticResult& result, ProgressObserver* observer, std::stop_token stop) {
    bool done = false;
    OuterAcceleration acceleration;
    for (int outer = 0; outer < spec.maxFormIterations && !done; ++outer) {
        ++result.formIterations;
        if (observer) {
            observer->progress("statics", std::min(0.95, 0.1 * outer), 0.0);
        }
        if (!eq.solve(u, result, stop)) {
            return false;
        }
        std::vector<Vector3d> r;
        std::vector<double> forces;
        eq.evaluate(u, r, nullptr, &forces);
        const std::vector<std::pair<int, double>> wireFactors = balanceWeightFactors(mesh, u, forces);
        double maxError = 0.0;
        result.unreachedDroppers = 0;
        result.maxUnreachedHeightError = 0.0;
        for (const MeshDropper& d : mesh.droppers) {
            const double error = std::abs(u[static_cast<std::size_t>(d.lowerNode)].z());
            if (formFinding && unreachable(mesh, d, u, forces, spec.heightTolerance)) {
                ++result.unreachedDroppers;
                result.maxUnreachedHeightError = std::max(result.maxUnreachedHeightError, error);
            } else {
                maxError = std::max(maxError, error);
            }
        }
        result.maxHeightError = maxError;
        done = wireFactors.empty() && (!formFinding || maxError <= spec.heightTolerance);
        if (done) {
            break;
        }
        acceleration.remember(mesh);
        for (const auto& [wi, factor] : wireFactors) {
            for (int ei : mesh.wires[static_cast<std::size_t>(wi)].elements) {
                mesh.elements[static_cast<std::size_t>(ei)].restLength *= factor;
            }
        }
        if (formFinding) {
            correctDropperLengths(mesh, u, forces, spec.heightTolerance);
        }
        // the errors in their tolerances' units (that of balanceWeightFactors, 1e-7): both shrink
        // by the same ratio while the series holds
        acceleration.extrapolate(mesh, std::max(tensionError(mesh, u, forces) / 1e-7,
                                                formFinding ? maxError / spec.heightTolerance : 0.0));
    }
    if (!done) {
        result.message = "form-finding did not reach the design heights and tensions within " +
                         std::to_string(spec.maxFormIterations) + " outer iterations (max height error " +
                         std::to_string(result.maxHeightError) + " m)";
    }
    return done;
}

// The cut-length tolerances of the geometry deviations, added to the form-found lengths; true
// when some length changed (the statics must then be solved again).
bool applyLengthDeviations(Mesh& mesh) {
    bool changed = false;
    for (const MeshDropper& d : mesh.droppers) {
        if (d.lengthDeviation != 0.0) {
            MeshElement& e = mesh.elements[static_cast<std::size_t>(d.element)];
            e.restLength = std::max(e.restLength + d.lengthDeviation, 1e-4);
            changed = true;
        }
    }
    return changed;
}

// Tension summary of every wire and the count of slack droppers, from the final forces. The
// stitch wires of one stitch wire's supports make one entry (mean H, extreme forces of all).
void summarize(const Mesh& mesh, const std::vector<Vector3d>& u, StaticResult& result) {
    std::vector<int> pieces; // per entry: wires summed into it
    for (const MeshWire& w : mesh.wires) {
        const auto same = std::find_if(result.wires.begin(), result.wires.end(), [&](const WireTensionSummary& e) {
            return w.stitchSupport >= 0 && e.wire == w.name;
        });
        std::size_t entry = static_cast<std::size_t>(same - result.wires.begin());
        if (same == result.wires.end()) {
            WireTensionSummary ws;
            ws.wire = w.name;
            ws.designTension = w.spec->tension;
            ws.minForce = 1e300;
            ws.maxForce = -1e300;
            result.wires.push_back(ws);
            pieces.push_back(0);
        }
        WireTensionSummary& ws = result.wires[entry];
        for (int ei : w.elements) {
            const double f = result.elementForce[static_cast<std::size_t>(ei)];
            ws.minForce = std::min(ws.minForce, f);
            ws.maxForce = std::max(ws.maxForce, f);
        }
        if (const std::optional<double> h = meanHorizontalTension(mesh, w, u, result.elementForce)) {
            ws.horizontalTension += *h;
            ++pieces[entry];
        }
    }
    for (std::size_t i = 0; i < result.wires.size(); ++i) {
        result.wires[i].horizontalTension /= std::max(1, pieces[i]);
    }
    for (const MeshDropper& d : mesh.droppers) {
        if (result.elementForce[static_cast<std::size_t>(d.element)] <= 0.0) {
            ++result.slackDroppers;
        }
    }
}

} // namespace

StaticResult solveStatics(const Model& model, Mesh& mesh, ProgressObserver* observer, std::stop_token stop) {
    const auto t0 = std::chrono::steady_clock::now();
    StaticResult result;
    std::vector<Vector3d> u(mesh.nodes.size(), Vector3d::Zero()); // m, from the design positions
    const StaticsSpec& spec = model.statics;

    const Equilibrium design(model, mesh, Phase::Design);
    bool ok = equilibrate(design, spec.formFinding && !mesh.droppers.empty(), spec, mesh, u, result, observer, stop);
    if (ok && applyLengthDeviations(mesh)) {
        // The droppers as cut: the same balance, no more form-finding. The reported height error
        // stays the form-finding one: the cut-length tolerance moves the wire on purpose.
        const StaticResult found = result;
        ok = equilibrate(design, false, spec, mesh, u, result, observer, stop);
        result.maxHeightError = found.maxHeightError;
        result.unreachedDroppers = found.unreachedDroppers;
        result.maxUnreachedHeightError = found.maxUnreachedHeightError;
    }
    std::vector<double> preload(mesh.supports.size(), 0.0);
    std::vector<Vector3d> r;
    design.evaluate(u, r, nullptr, nullptr);
    for (std::size_t i = 0; i < mesh.supports.size(); ++i) {
        preload[i] = -r[static_cast<std::size_t>(mesh.supports[i].node)].z();
    }
    const bool loadedPhase = std::any_of(model.loads.begin(), model.loads.end(),
                                         [](const LoadSpec& l) { return l.kind == LoadKind::StaticPoint; });
    std::optional<Equilibrium> loaded;
    if (ok && loadedPhase) {
        const StaticResult designState = result;
        loaded.emplace(model, mesh, Phase::Loaded, preload);
        ok = equilibrate(*loaded, false, spec, mesh, u, result, observer, stop);
        // the design state's errors, not the loaded deflection
        result.maxHeightError = designState.maxHeightError;
        result.unreachedDroppers = designState.unreachedDroppers;
        result.maxUnreachedHeightError = designState.maxUnreachedHeightError;
    }
    const Equilibrium& eq = loaded ? *loaded : design;
    result.converged = ok;

    // Final state.
    eq.evaluate(u, r, nullptr, &result.elementForce);
    result.positions.resize(u.size());
    for (std::size_t n = 0; n < u.size(); ++n) {
        result.positions[n] = positionOf(mesh, u, static_cast<int>(n));
    }
    result.reactionZ.assign(mesh.supports.size(), 0.0);
    for (std::size_t s = 0; s < mesh.supports.size(); ++s) {
        const MeshSupport& sp = mesh.supports[s];
        if (sp.spec.kind == SupportKind::Spring && loaded) {
            result.reactionZ[s] = preload[s] - sp.spec.stiffness * u[static_cast<std::size_t>(sp.node)].z();
        } else if (sp.spec.kind != SupportKind::Truss) {
            result.reactionZ[s] = -r[static_cast<std::size_t>(sp.node)].z();
        }
    }
    summarize(mesh, u, result);
    result.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (observer) {
        observer->progress("statics", 1.0, 0.0);
    }
    return result;
}

std::vector<ElasticityCurve> staticElasticity(const Model& model, Mesh& mesh, const StaticResult& statics,
                                              double spacing, int maxPoints) {
    std::vector<ElasticityCurve> curves;
    const Equilibrium eq(model, mesh, Phase::Loaded, std::vector<double>(mesh.supports.size(), 0.0));
    std::vector<Vector3d> u(mesh.nodes.size());
    for (std::size_t n = 0; n < u.size(); ++n) {
        u[n] = statics.positions[n] - mesh.nodes[n].design;
    }
    BandMatrix K(eq.dofs().count, eq.dofs().bandwidth);
    std::vector<Vector3d> r;
    eq.evaluate(u, r, &K, nullptr);
    BandCholesky chol;
    if (chol.factorize(K) != 0) {
        throw Error("elasticity: the stiffness of the static state is singular");
    }
    std::vector<double> rhs(static_cast<std::size_t>(eq.dofs().count));
    for (std::size_t w = 0; w < mesh.wires.size(); ++w) {
        const MeshWire& wire = mesh.wires[w];
        if (wire.role != WireRole::Contact) {
            continue;
        }
        ElasticityCurve curve;
        curve.wire = wire.name;
        const double length = wire.xEnd - wire.xStart;
        const int points = std::clamp(static_cast<int>(std::ceil(length / std::max(spacing, 1e-3))), 1, maxPoints);
        for (int k = 0; k <= points; ++k) {
            const double x = wire.xStart + length * k / points;
            int seg = 0;
            double w2 = 0.0;
            mesh.locate(static_cast<int>(w), x, seg, w2);
            const int d1 = eq.dofs().dof(wire.nodes[static_cast<std::size_t>(seg)], 2);
            const int d2 = eq.dofs().dof(wire.nodes[static_cast<std::size_t>(seg) + 1], 2);
            std::fill(rhs.begin(), rhs.end(), 0.0);
            if (d1 >= 0) {
                rhs[static_cast<std::size_t>(d1)] += 1.0 - w2;
            }
            if (d2 >= 0) {
                rhs[static_cast<std::size_t>(d2)] += w2;
            }
            chol.solveInPlace(rhs.data());
            double up = 0.0; // m per N
            if (d1 >= 0) {
                up += (1.0 - w2) * rhs[static_cast<std::size_t>(d1)];
            }
            if (d2 >= 0) {
                up += w2 * rhs[static_cast<std::size_t>(d2)];
            }
            curve.x.push_back(x);
            curve.elasticity.push_back(up);
        }
        curves.push_back(std::move(curve));
    }
    return curves;
}

} // namespace catenary
