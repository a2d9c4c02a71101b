#include "dynamics/TransientSolver.h"

#include "dynamics/StateCheck.h"

#include "io/ModelError.h"
#include "io/RunBounds.h"
#include "pantograph/PantographDynamics.h"

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <unordered_map>

#include <algorithm>
#include <chrono>
#include <cmath>

namespace catenary {

using Eigen::Matrix3d;
using Eigen::Vector3d;

IntegratorCoefficients coefficientsOf(const IntegratorSpec& spec) {
    return {spec.alphaM, spec.alphaF, spec.beta, spec.gamma};
}

namespace {

// A point on a wire: the vertical DOFs of the two nodes of its segment and their weights.
struct WirePoint {
    int dof1 = -1, dof2 = -1;
    double w1 = 0.0, w2 = 0.0;
    template <class V> double value(const V& u) const {
        double s = 0.0;
        if (dof1 >= 0) {
            s += w1 * u[static_cast<std::size_t>(dof1)];
        }
        if (dof2 >= 0) {
            s += w2 * u[static_cast<std::size_t>(dof2)];
        }
        return s;
    }
    void add(std::vector<double>& f, double force) const {
        if (dof1 >= 0) {
            f[static_cast<std::size_t>(dof1)] += w1 * force;
        }
        if (dof2 >= 0) {
            f[static_cast<std::size_t>(dof2)] += w2 * force;
        }
    }
};

struct DynDropper {
    int node1 = -1, node2 = -1;   // upper, lower
    Vector3d direction;           // static direction, upper -> lower
    double staticForce = 0.0;     // N
    double axialStiffness = 0.0;  // N/m, EA / l0
    Matrix3d block;               // tangent block at the static state
    bool slack = false;
    int lastToggleLayer = -1;     // layer whose step last changed the state
};

// Accumulates the wall time of a scope into a phase counter (s).
class PhaseClock {
public:
    explicit PhaseClock(double& total) : m_total(total), m_start(std::chrono::steady_clock::now()) {}
    ~PhaseClock() { m_total += std::chrono::duration<double>(std::chrono::steady_clock::now() - m_start).count(); }
    PhaseClock(const PhaseClock&) = delete;
    PhaseClock& operator=(const PhaseClock&) = delete;

private:
    double& m_total;
    std::chrono::steady_clock::time_point m_start;
};

// Influence columns S^-1 e_d below this fraction of their largest entry are cut off: they lie
// far below round-off of the contact forces and the updates they feed.
constexpr double kColumnCutoff = 1e-20;

double hermite(double theta, double dt, double y0, double d0, double y1, double d1) {
    const double t2 = theta * theta, t3 = t2 * theta;
    return (2 * t3 - 3 * t2 + 1) * y0 + (t3 - 2 * t2 + theta) * dt * d0 + (-2 * t3 + 3 * t2) * y1 +
           (t3 - t2) * dt * d1;
}

} // namespace

struct TransientSolver::Impl {
    const Model& model;
    const Mesh& mesh;
    const StaticResult& statics;
    IntegratorCoefficients c;
    DofMap dofs;
    int n = 0;
    double dt = 0.0;
    std::int64_t steps = 0;
    int layer = 0; // at most kMaxTimeSteps
    double alphaR = 0.0, betaR = 0.0; // Rayleigh coefficients (1/s, s)

    BandMatrix M, K, S;        // mass, stiffness (current dropper states), effective matrix
    std::vector<double> C;     // diagonal viscous damping, N s/m
    BandCholesky Sfactor;
    LinearSolverKind solverKind = LinearSolverKind::Band;
    std::unique_ptr<Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Upper>> ldlt;
    PhaseTimes times;
    std::vector<DynDropper> droppers;
    std::vector<double> g;     // internal force offset of slack droppers (static force released)

    std::vector<double> U, V, A, P, R; // layer n: displacement, velocity, acceleration, M A, right-hand side
    std::vector<double> Uprev, Vprev, Aprev;
    std::vector<double> Uhat, Vhat, work, rhs, F;

    struct MovingLoad {
        int wire;
        double x0, speed, t0, force;
    };
    struct ReleasedLoad {
        WirePoint point;
        double force, time;
    };
    struct ImpulseLoad {
        WirePoint point;
        double impulse, time;
    };
    std::vector<MovingLoad> moving;
    std::vector<ReleasedLoad> released;
    std::vector<ImpulseLoad> impulses;

    // Pantographs and penalty contact.
    struct ContactPoint {
        int wire = -1;
        WirePoint point;       // vertical DOFs and weights on the contact wire
        double zStatic = 0.0;  // m, static height of the wire there
        double yStatic = 0.0;  // m, static lateral position
        double force = 0.0;    // N, last solved
    };
    struct PantographRun {
        std::string name;
        const PantographModel* model = nullptr;
        double offset = 0.0;   // m
        double zRef = 0.0;     // m, head height at q = 0
        std::unique_ptr<PantographDynamics> dyn;
        std::vector<ContactPoint> points;
        // Step-rate histories (layer 0..steps).
        std::vector<double> force, head, lateral, position, momentum;
        std::vector<std::vector<double>> wireForce; // per contact wire (index into contactWires)
    };
    std::vector<PantographRun> pantographs;
    std::vector<int> contactWires;                  // mesh wires with the contact role
    // S^-1 e_d over its range [first, last] (values[i - first]); valid until the next factorization.
    struct Column {
        int first = 0, last = -1;
        std::vector<double> values;
    };
    std::unordered_map<int, Column> columns;
    std::vector<Column> influence; // per contact point of the step: sum of w S^-1 e_d
    std::vector<double> unit;      // scratch of size n
    std::vector<double> supportUplift;              // m, max vertical displacement per Mesh::supports entry
    std::vector<int> supportDof;

    int factorizations = 0;
    int stateChanges = 0;
    int unsettled = 0;
    int heldSlack = 0;
    int maxSlack = 0;
    std::unique_ptr<StateCheck> stateCheck; // divergence and dropper clearance, every step
    std::vector<double> pantographState;    // contact force (N) and head displacement (m) per pantograph

    Impl(const Model& mo, const Mesh& me, const StaticResult& st, LinearSolverKind kind)
        : model(mo), mesh(me), statics(st), solverKind(kind) {
        PhaseClock clock(times.assembly);
        const DynamicsSpec& spec = model.dynamics;
        c = coefficientsOf(spec.integrator);
        if (model.damping.model == DampingModel::Rayleigh) {
            alphaR = model.damping.alpha;
            betaR = model.damping.beta;
        }
        dofs = numberDofs(mesh, constraints());
        n = dofs.count;
        assemble();
        chooseTimeStep();
        setUpLoads();
        setUpPantographs();
        initialState();
        buildEffective();
        supportDof.assign(mesh.supports.size(), -1);
        supportUplift.assign(mesh.supports.size(), 0.0);
        for (std::size_t i = 0; i < mesh.supports.size(); ++i) {
            const MeshSupport& sp = mesh.supports[i];
            if (mesh.wires[static_cast<std::size_t>(mesh.nodes[static_cast<std::size_t>(sp.node)].wire)].role ==
                WireRole::Contact) {
                supportDof[i] = dofs.dof(sp.node, 2);
            }
        }
        recordPantographs();
        stateCheck = std::make_unique<StateCheck>(model, mesh, statics, dofs, dt);
        stateCheck->estimateCriticalTimeStep(M, K);
    }

    void checkState() {
        pantographState.clear();
        for (const PantographRun& p : pantographs) {
            pantographState.push_back(p.force.back());
            pantographState.push_back(p.dyn->headDisplacement());
        }
        stateCheck->check(layer * dt, U, pantographState);
    }

    double trainPosition(const PantographRun& p, double t) const {
        return model.train.start + p.offset + model.train.speed * t;
    }

    // Contact wires under the pantograph's strip at x.
    void findContacts(PantographRun& p, double x) const {
        p.points.clear();
        for (std::size_t k = 0; k < contactWires.size(); ++k) {
            const int w = contactWires[k];
            int seg = 0;
            double w2 = 0.0;
            if (!mesh.locate(w, x, seg, w2)) {
                continue;
            }
            const MeshWire& wire = mesh.wires[static_cast<std::size_t>(w)];
            const auto& a = statics.positions[static_cast<std::size_t>(wire.nodes[static_cast<std::size_t>(seg)])];
            const auto& b = statics.positions[static_cast<std::size_t>(wire.nodes[static_cast<std::size_t>(seg) + 1])];
            ContactPoint cp;
            cp.wire = static_cast<int>(k);
            cp.zStatic = (1 - w2) * a.z() + w2 * b.z();
            cp.yStatic = (1 - w2) * a.y() + w2 * b.y();
            if (std::abs(cp.yStatic) > p.model->headHalfWidth) {
                continue;
            }
            cp.point = pointOn(w, x);
            p.points.push_back(cp);
        }
    }

    void setUpPantographs() {
        for (std::size_t w = 0; w < mesh.wires.size(); ++w) {
            if (mesh.wires[w].role == WireRole::Contact) {
                contactWires.push_back(static_cast<int>(w));
            }
        }
        for (const PantographSpec& ps : model.train.pantographs) {
            const auto it = std::find_if(model.pantographModels.begin(), model.pantographModels.end(),
                                         [&](const PantographModel& m) { return m.name == ps.model; });
            if (it == model.pantographModels.end()) {
                throw ModelError("/train/pantographs", "unknown pantograph model '" + ps.model + "'");
            }
            PantographRun p;
            p.name = ps.name;
            p.model = &*it;
            p.offset = ps.offset;
            p.dyn = std::make_unique<PantographDynamics>(*it, c, dt, model.train.speed);
            p.wireForce.resize(contactWires.size());
            // The head starts in static equilibrium on the wire(s) under it: its reference
            // height puts the static contact force into the penalty springs.
            findContacts(p, trainPosition(p, 0.0));
            const double fs = p.dyn->staticContactForce();
            if (!p.points.empty()) {
                double z = 0.0;
                for (const ContactPoint& cp : p.points) {
                    z += cp.zStatic;
                }
                const double count = static_cast<double>(p.points.size());
                p.zRef = z / count + fs / (count * it->contactStiffness);
                for (ContactPoint& cp : p.points) {
                    cp.force = it->contactStiffness * (p.zRef - cp.zStatic);
                }
            } else if (!contactWires.empty()) {
                p.zRef = mesh.wires[static_cast<std::size_t>(contactWires.front())].heightAtSupports +
                         fs / it->contactStiffness;
            }
            pantographs.push_back(std::move(p));
        }
    }

    void recordPantographs() {
        for (PantographRun& p : pantographs) {
            double total = 0.0, lateral = 0.0;
            std::vector<double> perWire(contactWires.size(), 0.0);
            for (const ContactPoint& cp : p.points) {
                total += cp.force;
                lateral += cp.force * cp.yStatic;
                perWire[static_cast<std::size_t>(cp.wire)] += cp.force;
            }
            p.force.push_back(total);
            p.lateral.push_back(total > 0.0 ? lateral / total : std::numeric_limits<double>::quiet_NaN());
            p.head.push_back(p.zRef + p.dyn->headDisplacement());
            p.momentum.push_back(p.dyn->momentum());
            p.position.push_back(trainPosition(p, layer * dt));
            for (std::size_t k = 0; k < perWire.size(); ++k) {
                p.wireForce[k].push_back(perWire[k]);
            }
        }
        for (std::size_t i = 0; i < supportDof.size(); ++i) {
            if (supportDof[i] >= 0) {
                supportUplift[i] = std::max(supportUplift[i], U[static_cast<std::size_t>(supportDof[i])]);
            }
        }
    }

    const Column& column(int d) {
        auto it = columns.find(d);
        if (it != columns.end()) {
            return it->second;
        }
        unit.resize(static_cast<std::size_t>(n), 0.0); // all zeros between calls
        Column col;
        if (solverKind == LinearSolverKind::Band) {
            Sfactor.solveUnitInPlace(d, unit.data(), kColumnCutoff, col.first, col.last);
            col.values.assign(unit.begin() + col.first, unit.begin() + col.last + 1);
            std::fill(unit.begin() + col.first, unit.begin() + col.last + 1, 0.0);
            return columns.emplace(d, std::move(col)).first->second;
        } else {
            std::fill(unit.begin(), unit.end(), 0.0);
            unit[static_cast<std::size_t>(d)] = 1.0;
            solveEffective(unit.data());
            double xMax = 0.0;
            for (double v : unit) {
                xMax = std::max(xMax, std::abs(v));
            }
            col.first = 0;
            col.last = n - 1;
            while (col.last > col.first && std::abs(unit[static_cast<std::size_t>(col.last)]) < kColumnCutoff * xMax) {
                --col.last;
            }
            while (col.first < col.last && std::abs(unit[static_cast<std::size_t>(col.first)]) < kColumnCutoff * xMax) {
                ++col.first;
            }
        }
        col.values.assign(unit.begin() + col.first, unit.begin() + col.last + 1);
        std::fill(unit.begin(), unit.end(), 0.0);
        return columns.emplace(d, std::move(col)).first->second;
    }

    static double valueIn(const WirePoint& pt, const Column& col) {
        double s = 0.0;
        for (const auto& [dof, weight] : {std::pair{pt.dof1, pt.w1}, std::pair{pt.dof2, pt.w2}}) {
            if (dof >= col.first && dof <= col.last) {
                s += weight * col.values[static_cast<std::size_t>(dof - col.first)];
            }
        }
        return s;
    }

    // Penalty contact forces F (N) of all contact points for the trial step: with the catenary's
    // contact-free trial a0, the pantographs' linearized head response and the catenary
    // flexibility G at the contact points, the contact forces solve the small complementarity
    // problem F_j = k_c max(0, penetration_j(F)). Active-set iteration; exact for this step.
    // `a` holds the contact-free trial a0 on entry and the acceleration with contact on return.
    void solveContacts(std::vector<double>& a) {
        // Columns of earlier positions are dropped here, before any is referenced in this step
        // (column() hands out references into the cache).
        if (columns.size() > 64) {
            columns.clear();
        }
        const std::vector<double>& a0 = a; // read before the update at the end
        struct Ref {
            int pantograph;
            ContactPoint* cp;
        };
        std::vector<Ref> refs;
        for (std::size_t i = 0; i < pantographs.size(); ++i) {
            for (ContactPoint& cp : pantographs[i].points) {
                refs.push_back({static_cast<int>(i), &cp});
            }
        }
        if (refs.empty()) {
            for (PantographRun& p : pantographs) {
                p.dyn->trial(0.0);
            }
            return;
        }
        const int m = static_cast<int>(refs.size());
        const double bdt2 = c.beta * dt * dt;
        // Catenary: w_j = w0_j + sum_k G_jk F_k.
        // y_j = sum_d w_d S^-1 e_d over the union of the columns' ranges (the rest is 0).
        if (influence.size() < static_cast<std::size_t>(m)) {
            influence.resize(static_cast<std::size_t>(m));
        }
        Eigen::VectorXd w0(m);
        Eigen::MatrixXd G(m, m);
        for (int j = 0; j < m; ++j) {
            const WirePoint& pt = refs[static_cast<std::size_t>(j)].cp->point;
            Column& yj = influence[static_cast<std::size_t>(j)];
            yj.first = n;
            yj.last = -1;
            const Column* cols[2] = {nullptr, nullptr};
            const double weights[2] = {pt.w1, pt.w2};
            int k = 0;
            for (const auto& [dof, weight] : {std::pair{pt.dof1, pt.w1}, std::pair{pt.dof2, pt.w2}}) {
                if (dof >= 0 && weight != 0.0) {
                    cols[k] = &column(dof);
                    yj.first = std::min(yj.first, cols[k]->first);
                    yj.last = std::max(yj.last, cols[k]->last);
                }
                ++k;
            }
            if (yj.last < yj.first) {
                yj.first = 0;
                yj.last = -1;
            }
            yj.values.assign(static_cast<std::size_t>(yj.last - yj.first + 1), 0.0);
            for (int q = 0; q < 2; ++q) {
                if (cols[q] == nullptr) {
                    continue;
                }
                double* dst = yj.values.data() + (cols[q]->first - yj.first);
                const double* src = cols[q]->values.data();
                const double w = weights[q];
                const std::size_t len = cols[q]->values.size();
                for (std::size_t i = 0; i < len; ++i) {
                    dst[i] += w * src[i];
                }
            }
            w0[j] = pt.value(Uhat) + bdt2 * pt.value(a0);
        }
        for (int j = 0; j < m; ++j) {
            for (int k = 0; k < m; ++k) {
                G(j, k) = (1 - c.alphaF) * bdt2 *
                          valueIn(refs[static_cast<std::size_t>(j)].cp->point, influence[static_cast<std::size_t>(k)]);
            }
        }
        Eigen::VectorXd force = Eigen::VectorXd::Zero(m);
        for (int frictionIter = 0; frictionIter < 30; ++frictionIter) {
            Eigen::VectorXd d(m);
            Eigen::MatrixXd system = G;
            for (int j = 0; j < m; ++j) {
                const Ref& rj = refs[static_cast<std::size_t>(j)];
                const PantographRun& p = pantographs[static_cast<std::size_t>(rj.pantograph)];
                double h0 = 0.0, h1 = 0.0;
                p.dyn->headResponse(h0, h1);
                d[j] = p.zRef + h0 - rj.cp->zStatic - w0[j];
                system(j, j) += 1.0 / p.model->contactStiffness;
                for (int k = 0; k < m; ++k) {
                    if (refs[static_cast<std::size_t>(k)].pantograph == rj.pantograph) {
                        system(j, k) += h1;
                    }
                }
            }
            // Active set: contact where the penetration is positive.
            std::vector<char> active(static_cast<std::size_t>(m));
            for (int j = 0; j < m; ++j) {
                active[static_cast<std::size_t>(j)] = d[j] > 0.0;
            }
            for (int it = 0; it < 4 * m + 4; ++it) {
                std::vector<int> idx;
                for (int j = 0; j < m; ++j) {
                    if (active[static_cast<std::size_t>(j)]) {
                        idx.push_back(j);
                    }
                }
                force.setZero();
                if (!idx.empty()) {
                    const int na = static_cast<int>(idx.size());
                    Eigen::MatrixXd Aa(na, na);
                    Eigen::VectorXd da(na);
                    for (int r = 0; r < na; ++r) {
                        da[r] = d[idx[static_cast<std::size_t>(r)]];
                        for (int q = 0; q < na; ++q) {
                            Aa(r, q) = system(idx[static_cast<std::size_t>(r)], idx[static_cast<std::size_t>(q)]);
                        }
                    }
                    const Eigen::VectorXd fa = Aa.partialPivLu().solve(da);
                    for (int r = 0; r < na; ++r) {
                        force[idx[static_cast<std::size_t>(r)]] = fa[r];
                    }
                }
                // Drop the most negative force, else add the most penetrating free point.
                int worst = -1;
                double worstValue = 0.0;
                for (int j = 0; j < m; ++j) {
                    if (active[static_cast<std::size_t>(j)] && force[j] < worstValue) {
                        worst = j;
                        worstValue = force[j];
                    }
                }
                if (worst >= 0) {
                    active[static_cast<std::size_t>(worst)] = 0;
                    continue;
                }
                const Eigen::VectorXd response = system * force; // free points have force = 0
                for (int j = 0; j < m; ++j) {
                    if (!active[static_cast<std::size_t>(j)]) {
                        // Penetration of a free point under the active forces.
                        const double pen = d[j] - response[j];
                        if (pen > worstValue) {
                            worst = j;
                            worstValue = pen;
                        }
                    }
                }
                if (worst < 0) {
                    break;
                }
                active[static_cast<std::size_t>(worst)] = 1;
            }
            // Pantographs take their head forces; dry friction is relinearized until it settles.
            double change = 0.0;
            for (std::size_t i = 0; i < pantographs.size(); ++i) {
                double total = 0.0;
                for (int j = 0; j < m; ++j) {
                    if (refs[static_cast<std::size_t>(j)].pantograph == static_cast<int>(i)) {
                        total += force[j];
                    }
                }
                change = std::max(change, pantographs[i].dyn->trial(total));
            }
            if (change < 1e-9) {
                break;
            }
        }
        for (int j = 0; j < m; ++j) {
            refs[static_cast<std::size_t>(j)].cp->force = force[j];
            const Column& yj = influence[static_cast<std::size_t>(j)];
            const double scale = (1 - c.alphaF) * force[j];
            double* dst = a.data() + yj.first;
            const std::size_t len = yj.values.size();
            for (std::size_t i = 0; i < len; ++i) {
                dst[i] += scale * yj.values[i];
            }
        }
    }

    // Supports in the dynamic analysis: fixed ones hold every direction; spring supports are
    // visco-elastic vertically, held laterally, free along the track; truss supports are held
    // by their linearized members. The vertical-plane option drops every lateral DOF, the
    // transverse formulation every DOF along the track.
    std::vector<std::array<bool, 3>> constraints() const {
        std::vector<std::array<bool, 3>> fixed(mesh.nodes.size(), {false, false, false});
        for (const MeshSupport& s : mesh.supports) {
            auto& f = fixed[static_cast<std::size_t>(s.node)];
            if (s.spec.kind == SupportKind::Fixed) {
                f = {true, true, true};
            } else if (s.spec.kind == SupportKind::Spring) {
                f[1] = true;
            }
        }
        for (auto& f : fixed) {
            f[0] = f[0] || model.dynamics.formulation == Formulation::Transverse;
            f[1] = f[1] || model.dynamics.plane == Plane::Vertical;
        }
        return fixed;
    }

    void addNodalDiagonal(BandMatrix& mat, int node, double value) const {
        for (int k = 0; k < 3; ++k) {
            const int d = dofs.dof(node, k);
            if (d >= 0) {
                mat.add(d, d, value);
            }
        }
    }

    void assemble() {
        const bool lumped = model.discretization.mass == MassMatrix::Lumped;
        M = BandMatrix(n, lumped ? 0 : dofs.bandwidth);
        K = BandMatrix(n, dofs.bandwidth);
        C.assign(static_cast<std::size_t>(n), 0.0);
        const bool viscous = model.damping.model == DampingModel::Viscous;
        const bool transverse = model.dynamics.formulation == Formulation::Transverse;
        for (std::size_t i = 0; i < mesh.nodes.size(); ++i) {
            addNodalDiagonal(M, static_cast<int>(i), mesh.nodes[i].lumpedMass);
        }
        const auto& x = statics.positions;
        for (std::size_t i = 0; i < mesh.elements.size(); ++i) {
            const MeshElement& e = mesh.elements[i];
            const double mass = e.massPerLength * e.designLength; // kg
            const LinkState s = linkState(x[static_cast<std::size_t>(e.node1)], secondEnd(e, x), e.restLength,
                                          e.axialStiffness, e.tensionOnly);
            // Transverse formulation: a wire segment is a string, N/l in y and z. Its axial term
            // EA/l0 e e^T would, without the DOFs along the track that relax it, stiffen every
            // sloped segment by EA sin^2(theta)/l0 (docs/theory.md).
            const bool string = transverse && e.kind == ElementKind::WireSegment;
            const Matrix3d k = string ? Matrix3d(std::max(0.0, s.force) / s.length * Matrix3d::Identity())
                                      : linkTangent(s, e.restLength, e.axialStiffness);
            switch (e.kind) {
            case ElementKind::WireSegment: {
                if (lumped) {
                    addNodalDiagonal(M, e.node1, 0.5 * mass);
                    addNodalDiagonal(M, e.node2, 0.5 * mass);
                } else {
                    for (int comp = 0; comp < 3; ++comp) {
                        const int d1 = dofs.dof(e.node1, comp), d2 = dofs.dof(e.node2, comp);
                        if (d1 >= 0) {
                            M.add(d1, d1, mass / 3.0);
                        }
                        if (d2 >= 0) {
                            M.add(d2, d2, mass / 3.0);
                        }
                        if (d1 >= 0 && d2 >= 0) {
                            M.add(d1, d2, mass / 6.0);
                        }
                    }
                }
                addLinkBlock(K, dofs, e.node1, e.node2, k);
                if (viscous) {
                    const double rate = mesh.wires[static_cast<std::size_t>(e.owner)].spec->viscousDamping; // 1/s
                    for (int node : {e.node1, e.node2}) {
                        for (int comp = 0; comp < 3; ++comp) {
                            const int d = dofs.dof(node, comp);
                            if (d >= 0) {
                                C[static_cast<std::size_t>(d)] += rate * 0.5 * mass;
                            }
                        }
                    }
                }
                break;
            }
            case ElementKind::Dropper: {
                addNodalDiagonal(M, e.node1, 0.5 * mass);
                addNodalDiagonal(M, e.node2, 0.5 * mass);
                DynDropper d;
                d.node1 = e.node1;
                d.node2 = e.node2;
                d.direction = s.direction;
                d.staticForce = s.force;
                d.axialStiffness = e.axialStiffness / e.restLength;
                d.block = s.slack ? linkTangent(LinkState{s.length, s.direction, 0.0, false}, e.restLength,
                                                e.axialStiffness)
                                  : k;
                d.slack = s.slack;
                droppers.push_back(d);
                if (!d.slack) {
                    addLinkBlock(K, dofs, d.node1, d.node2, d.block);
                }
                break;
            }
            case ElementKind::TrussMember:
                addNodalDiagonal(M, e.node1, 0.5 * mass);
                addLinkBlock(K, dofs, e.node1, -1, k);
                break;
            }
        }
        // M couples only neighbours on a wire: its own band is about half of K's, and every step
        // streams it once (docs/performance.md).
        M = M.narrowed(M.occupiedBandwidth());
        addBending();
        for (const MeshSupport& s : mesh.supports) {
            if (s.spec.kind == SupportKind::Spring) {
                const int d = dofs.dof(s.node, 2);
                if (d >= 0) {
                    K.add(d, d, s.spec.stiffness);
                    C[static_cast<std::size_t>(d)] += s.spec.damping;
                }
            }
        }
        g.assign(static_cast<std::size_t>(n), 0.0);
        for (const DynDropper& d : droppers) {
            if (d.slack) {
                addSlackOffset(d, 1.0);
            }
        }
    }

    // Bending stiffness EI of a wire, rotation-free: the curvature at each inner node is the
    // second difference of the transverse displacement, kappa = b . (w_prev, w, w_next) with
    // b = 2/(h1+h2) (1/h1, -(1/h1+1/h2), 1/h2), and the bending energy EI kappa^2 (h1+h2)/4
    // adds EI (h1+h2)/2 b b^T to K in both transverse directions. This keeps the band of K.
    void addBending() {
        const auto& x = statics.positions;
        for (const MeshWire& w : mesh.wires) {
            const double ei = w.spec->bendingStiffness; // N m^2
            if (ei <= 0.0) {
                continue;
            }
            for (std::size_t i = 1; i + 1 < w.nodes.size(); ++i) {
                const int nodes[3] = {w.nodes[i - 1], w.nodes[i], w.nodes[i + 1]};
                const double h1 = x[static_cast<std::size_t>(nodes[1])].x() - x[static_cast<std::size_t>(nodes[0])].x();
                const double h2 = x[static_cast<std::size_t>(nodes[2])].x() - x[static_cast<std::size_t>(nodes[1])].x();
                const double scale = 2.0 / (h1 + h2);
                const double b[3] = {scale / h1, -scale * (1.0 / h1 + 1.0 / h2), scale / h2};
                const double weight = ei * 0.5 * (h1 + h2);
                for (int comp : {1, 2}) {
                    for (int a = 0; a < 3; ++a) {
                        const int da = dofs.dof(nodes[a], comp);
                        for (int c2 = a; c2 < 3 && da >= 0; ++c2) {
                            const int db = dofs.dof(nodes[c2], comp);
                            if (db >= 0) {
                                K.add(da, db, weight * b[a] * b[c2]);
                            }
                        }
                    }
                }
            }
        }
    }

    void addSlackOffset(const DynDropper& d, double sign) {
        // A slack dropper no longer pulls: relative to the static state its internal force is
        // +N e at the upper node and -N e at the lower one.
        for (int comp = 0; comp < 3; ++comp) {
            const double f = sign * d.staticForce * d.direction[comp];
            const int d1 = dofs.dof(d.node1, comp), d2 = dofs.dof(d.node2, comp);
            if (d1 >= 0) {
                g[static_cast<std::size_t>(d1)] += f;
            }
            if (d2 >= 0) {
                g[static_cast<std::size_t>(d2)] -= f;
            }
        }
    }

    void chooseTimeStep() {
        // time_step_s, or the Courant number c dt / h with the fastest wave and the maximum
        // element length; counted in 64 bits and refused beyond kMaxTimeSteps (io/RunBounds).
        dt = dynamicTimeStep(model);
        steps = dynamicStepCount(model);
    }

    WirePoint pointOn(int wire, double x) const {
        WirePoint p;
        int seg = 0;
        double w2 = 0.0;
        if (!mesh.locate(wire, x, seg, w2)) {
            return p;
        }
        const MeshWire& w = mesh.wires[static_cast<std::size_t>(wire)];
        p.dof1 = dofs.dof(w.nodes[static_cast<std::size_t>(seg)], 2);
        p.dof2 = dofs.dof(w.nodes[static_cast<std::size_t>(seg) + 1], 2);
        p.w1 = 1.0 - w2;
        p.w2 = w2;
        return p;
    }

    void setUpLoads() {
        for (std::size_t i = 0; i < model.loads.size(); ++i) {
            const LoadSpec& l = model.loads[i];
            const int w = mesh.findWire(l.wire);
            if (w < 0) {
                throw ModelError("/loads/" + std::to_string(i) + "/wire", "unknown wire '" + l.wire + "'");
            }
            switch (l.kind) {
            case LoadKind::StaticPoint: break; // part of the static state
            case LoadKind::Released: released.push_back({pointOn(w, l.x), l.force, l.time}); break;
            case LoadKind::Impulse: impulses.push_back({pointOn(w, l.x), l.impulse, l.time}); break;
            case LoadKind::Moving: moving.push_back({w, l.x, l.speed, l.time, l.force}); break;
            }
        }
    }

    // External force vector at time t (impulses at t > 0 are spread over the step that ends at t).
    void externalForce(double t, std::vector<double>& f) const {
        std::fill(f.begin(), f.end(), 0.0);
        for (const ReleasedLoad& r : released) {
            if (t < r.time) {
                r.point.add(f, r.force);
            }
        }
        for (const MovingLoad& m : moving) {
            if (t < m.t0) {
                continue;
            }
            const double x = m.x0 + m.speed * (t - m.t0);
            const MeshWire& w = mesh.wires[static_cast<std::size_t>(m.wire)];
            if (x < w.xStart || x > w.xEnd) {
                continue;
            }
            pointOn(m.wire, x).add(f, m.force);
        }
        for (const ImpulseLoad& im : impulses) {
            if (im.time > 0.0 && im.time > t - dt && im.time <= t) {
                im.point.add(f, im.impulse / dt);
            }
        }
    }

    void internalForce(const std::vector<double>& u, const std::vector<double>& v, std::vector<double>& out) {
        // out = B v + K u + g, with B = alpha M + beta K + C; K and M in one pass over the band.
        for (std::size_t i = 0; i < out.size(); ++i) {
            work[i] = u[i] + betaR * v[i];
            out[i] = C[i] * v[i] + g[i];
        }
        if (alphaR != 0.0) {
            K.multiplyAddPair(1.0, work.data(), alphaR, M, v.data(), out.data());
        } else {
            K.multiplyAdd(1.0, work.data(), out.data());
        }
    }

    void initialState() {
        const std::size_t sz = static_cast<std::size_t>(n);
        U.assign(sz, 0.0);
        V.assign(sz, 0.0);
        A.assign(sz, 0.0);
        P.assign(sz, 0.0);
        R.assign(sz, 0.0);
        work.assign(sz, 0.0);
        rhs.assign(sz, 0.0);
        F.assign(sz, 0.0);
        Uhat.assign(sz, 0.0);
        Vhat.assign(sz, 0.0);
        Uprev.assign(sz, 0.0);
        Vprev.assign(sz, 0.0);
        Aprev.assign(sz, 0.0);
        // Held forces: the initial state is their (linear) static response.
        std::vector<double> held(sz, 0.0);
        bool anyHeld = false;
        for (const ReleasedLoad& r : released) {
            r.point.add(held, r.force);
            anyHeld = true;
        }
        if (anyHeld) {
            BandCholesky kf;
            if (kf.factorize(K) != 0) {
                throw Error("the stiffness matrix is singular: cannot apply the held (released) load");
            }
            U = held;
            kf.solveInPlace(U.data());
        }
        BandCholesky mf;
        if (mf.factorize(M) != 0) {
            throw Error("the mass matrix is not positive definite (a DOF without mass)");
        }
        for (const ImpulseLoad& im : impulses) {
            if (im.time <= 0.0) {
                im.point.add(V, im.impulse); // momentum; converted to velocity below
            }
        }
        mf.solveInPlace(V.data());
        externalForce(0.0, F);
        internalForce(U, V, rhs);
        for (std::size_t i = 0; i < sz; ++i) {
            R[i] = F[i] - rhs[i];
        }
        for (const PantographRun& p : pantographs) {
            for (const ContactPoint& cp : p.points) {
                cp.point.add(R, cp.force);
            }
        }
        A = R;
        mf.solveInPlace(A.data());
        M.multiply(A.data(), P.data());
    }

    bool generalizedAlpha() const { return c.alphaF != 0.0 || c.alphaM != 0.0; }

    double effectiveCoefficientM() const { return (1 - c.alphaM) + (1 - c.alphaF) * c.gamma * dt * alphaR; }
    double effectiveCoefficientK() const { return (1 - c.alphaF) * (c.gamma * dt * betaR + c.beta * dt * dt); }
    double effectiveCoefficientC() const { return (1 - c.alphaF) * c.gamma * dt; }

    void buildEffective() {
        S = BandMatrix(n, dofs.bandwidth);
        S.addScaled(effectiveCoefficientM(), M);
        S.addScaled(effectiveCoefficientK(), K);
        const double cc = effectiveCoefficientC();
        for (int i = 0; i < n; ++i) {
            S.add(i, i, cc * C[static_cast<std::size_t>(i)]);
        }
        factorize();
    }

    // firstColumn > 0: S changed only from that row/column on (dropper toggles), and the band
    // factor is recomputed from there; the columns before it are unchanged.
    void factorize(int firstColumn = 0) {
        columns.clear();
        bool ok = false;
        if (solverKind == LinearSolverKind::Band) {
            ok = (firstColumn > 0 ? Sfactor.refactorize(S, firstColumn) : Sfactor.factorize(S)) == 0;
        } else {
            // Baseline: the same matrix as a general sparse one (upper triangle), AMD ordering.
            std::vector<Eigen::Triplet<double>> entries;
            entries.reserve(static_cast<std::size_t>(n) * static_cast<std::size_t>(S.superDiagonals() + 1));
            for (int j = 0; j < n; ++j) {
                for (int i = std::max(0, j - S.superDiagonals()); i <= j; ++i) {
                    const double v = S.at(i, j);
                    if (v != 0.0) {
                        entries.emplace_back(i, j, v);
                    }
                }
            }
            Eigen::SparseMatrix<double> sparse(n, n);
            sparse.setFromTriplets(entries.begin(), entries.end());
            ldlt = std::make_unique<Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Upper>>();
            ldlt->compute(sparse);
            ok = ldlt->info() == Eigen::Success && (ldlt->vectorD().array() > 0.0).all();
        }
        if (!ok) {
            throw Error("the effective matrix of the time integration is not positive definite");
        }
        ++factorizations;
    }

    void solveEffective(double* b) const {
        if (solverKind == LinearSolverKind::Band) {
            Sfactor.solveInPlace(b);
            return;
        }
        Eigen::Map<Eigen::VectorXd> x(b, n);
        x = ldlt->solve(x).eval();
    }

    void toggleDropper(DynDropper& d) {
        // Taut -> slack removes the dropper's stiffness and releases its static force.
        const double sign = d.slack ? 1.0 : -1.0;
        addLinkBlock(K, dofs, d.node1, d.node2, d.block, sign);
        addLinkBlock(S, dofs, d.node1, d.node2, d.block, sign * effectiveCoefficientK());
        addSlackOffset(d, -sign);
        d.slack = !d.slack;
        ++stateChanges;
    }

    int lowestDof(const DynDropper& d) const {
        int lowest = n;
        for (int comp = 0; comp < 3; ++comp) {
            for (const int node : {d.node1, d.node2}) {
                const int dof = node >= 0 ? dofs.dof(node, comp) : -1;
                if (dof >= 0) {
                    lowest = std::min(lowest, dof);
                }
            }
        }
        return lowest;
    }

    double dropperForce(const DynDropper& d, const std::vector<double>& u) const {
        double elongation = 0.0; // m, lower minus upper along the static direction
        for (int comp = 0; comp < 3; ++comp) {
            const int d1 = dofs.dof(d.node1, comp), d2 = dofs.dof(d.node2, comp);
            const double u1 = d1 >= 0 ? u[static_cast<std::size_t>(d1)] : 0.0;
            const double u2 = d2 >= 0 ? u[static_cast<std::size_t>(d2)] : 0.0;
            elongation += (u2 - u1) * d.direction[comp];
        }
        return d.staticForce + d.axialStiffness * elongation;
    }

    void step() {
        const std::size_t sz = static_cast<std::size_t>(n);
        // The previous layer moves to *prev without copies; U, V, A are rewritten in full below.
        std::swap(Uprev, U);
        std::swap(Vprev, V);
        std::swap(Aprev, A);
        const double tNext = (layer + 1) * dt;
        const double b = c.beta, gm = c.gamma;
        {
            PhaseClock clock(times.rightHandSide);
            externalForce(tNext, F);
            for (std::size_t i = 0; i < sz; ++i) {
                Uhat[i] = Uprev[i] + dt * Vprev[i] + dt * dt * (0.5 - b) * Aprev[i];
                Vhat[i] = Vprev[i] + dt * (1 - gm) * Aprev[i];
                work[i] = Uhat[i] + betaR * Vhat[i];
            }
        }
        {
            PhaseClock clock(times.contact);
            for (PantographRun& p : pantographs) {
                p.dyn->beginStep();
                findContacts(p, trainPosition(p, tNext));
            }
        }
        const int maxIter = model.dynamics.dropperSlack ? model.dynamics.maxSlackIterations : 1;
        std::vector<double>& a = A; // solved in place
        for (int iter = 0;; ++iter) {
            {
                PhaseClock clock(times.rightHandSide);
                // a = (1 - alpha_f)(F - C v^ - g - K (u^ + beta_R v^) - alpha_R M v^)
                //     + alpha_f R - alpha_m P, the products accumulated into a in one pass.
                const double af = 1 - c.alphaF;
                if (generalizedAlpha()) {
                    for (std::size_t i = 0; i < sz; ++i) {
                        a[i] = af * (F[i] - C[i] * Vhat[i] - g[i]) + c.alphaF * R[i] - c.alphaM * P[i];
                    }
                } else {
                    for (std::size_t i = 0; i < sz; ++i) {
                        a[i] = F[i] - C[i] * Vhat[i] - g[i];
                    }
                }
                if (alphaR != 0.0) {
                    K.multiplyAddPair(-af, work.data(), -af * alphaR, M, Vhat.data(), a.data());
                } else {
                    K.multiplyAdd(-af, work.data(), a.data());
                }
            }
            {
                PhaseClock clock(times.solve);
                solveEffective(a.data());
            }
            if (!pantographs.empty()) {
                PhaseClock clock(times.contact);
                solveContacts(a);
            }
            {
                PhaseClock clock(times.rightHandSide);
                for (std::size_t i = 0; i < sz; ++i) {
                    U[i] = Uhat[i] + b * dt * dt * a[i];
                    V[i] = Vhat[i] + gm * dt * a[i];
                }
            }
            if (!model.dynamics.dropperSlack) {
                break;
            }
            PhaseClock clock(times.droppers);
            const bool lastTry = iter + 1 >= maxIter;
            bool changed = false;
            int firstChanged = n; // lowest DOF of a toggled dropper
            for (DynDropper& d : droppers) {
                const bool slackNow = dropperForce(d, U) < 0.0;
                if (slackNow == d.slack) {
                    continue;
                }
                // A dropper that went slack during this step stays slack for the rest of it:
                // otherwise a dropper at the verge of slackening could flip for ever. It is then
                // marginally longer than its rest length while carrying no force.
                if (!slackNow && d.lastToggleLayer == layer) {
                    ++heldSlack;
                    continue;
                }
                changed = true;
                toggleDropper(d);
                d.lastToggleLayer = layer;
                firstChanged = std::min(firstChanged, lowestDof(d));
            }
            if (!changed) {
                break;
            }
            factorize(firstChanged);
            if (lastTry) {
                // The step keeps the last solve; the new states act from the next step on
                // (max_slack_iterations = 1: every change one step late, docs/theory.md).
                ++unsettled;
                break;
            }
        }
        if (generalizedAlpha()) {
            // New layer: P = M A, and the right-hand side from the balance equation itself.
            // (Newmark, alpha_m = alpha_f = 0, needs neither.)
            PhaseClock clock(times.rightHandSide);
            std::vector<double>& pNew = rhs;
            M.multiply(a.data(), pNew.data());
            for (std::size_t i = 0; i < sz; ++i) {
                const double rNew = ((1 - c.alphaM) * pNew[i] + c.alphaM * P[i] - c.alphaF * R[i]) / (1 - c.alphaF);
                R[i] = rNew;
                P[i] = pNew[i];
            }
        }
        ++layer;
        {
            PhaseClock clock(times.contact);
            for (PantographRun& p : pantographs) {
                p.dyn->commit();
            }
        }
        {
            PhaseClock clock(times.output);
            recordPantographs();
            checkState();
        }
        int slack = 0;
        for (const DynDropper& d : droppers) {
            slack += d.slack ? 1 : 0;
        }
        maxSlack = std::max(maxSlack, slack);
    }
};

TransientSolver::TransientSolver(const Model& model, const Mesh& mesh, const StaticResult& statics,
                                 LinearSolverKind solver)
    : m_impl(std::make_unique<Impl>(model, mesh, statics, solver)) {}

void TransientSolver::setLinearSolver(LinearSolverKind kind) {
    if (kind == m_impl->solverKind) {
        return;
    }
    m_impl->solverKind = kind;
    m_impl->factorize();
    --m_impl->factorizations; // the same matrix again: not a factorization of the run
}

LinearSolverKind TransientSolver::linearSolver() const { return m_impl->solverKind; }
const PhaseTimes& TransientSolver::phaseTimes() const { return m_impl->times; }
TransientSolver::~TransientSolver() = default;

int TransientSolver::dofCount() const { return m_impl->n; }
int TransientSolver::bandwidth() const { return m_impl->dofs.bandwidth; }
double TransientSolver::timeStep() const { return m_impl->dt; }
std::int64_t TransientSolver::stepCount() const { return m_impl->steps; }
double TransientSolver::time() const { return m_impl->layer * m_impl->dt; }
void TransientSolver::step() { m_impl->step(); }
const std::vector<double>& TransientSolver::displacement() const { return m_impl->U; }
const DofMap& TransientSolver::dofs() const { return m_impl->dofs; }
const BandMatrix& TransientSolver::massMatrix() const { return m_impl->M; }
const BandMatrix& TransientSolver::stiffnessMatrix() const { return m_impl->K; }
const std::vector<double>& TransientSolver::dampingDiagonal() const { return m_impl->C; }

int TransientSolver::slackDropperCount() const {
    int s = 0;
    for (const DynDropper& d : m_impl->droppers) {
        s += d.slack ? 1 : 0;
    }
    return s;
}

std::vector<double> TransientSolver::dropperForces() const {
    std::vector<double> f;
    f.reserve(m_impl->droppers.size());
    for (const DynDropper& d : m_impl->droppers) {
        f.push_back(d.slack ? 0.0 : m_impl->dropperForce(d, m_impl->U));
    }
    return f;
}

double TransientSolver::verticalDisplacement(int wire, double x) const {
    return m_impl->pointOn(wire, x).value(m_impl->U);
}

double TransientSolver::verticalVelocity(int wire, double x) const {
    return m_impl->pointOn(wire, x).value(m_impl->V);
}

DynamicResult TransientSolver::run(ProgressObserver* observer, std::stop_token stop) {
    Impl& s = *m_impl;
    const auto t0 = std::chrono::steady_clock::now();
    const Model& model = s.model;
    DynamicResult result;
    result.dofs = s.n;
    result.bandwidth = s.dofs.bandwidth;
    result.massBandwidth = s.M.superDiagonals();
    result.timeStep = s.dt;
    result.integrator = model.dynamics.integrator.name;
    result.coefficients = s.c;

    std::vector<WirePoint> probes;
    for (const ProbeSpec& p : model.probes) {
        const int w = s.mesh.findWire(p.wire);
        if (w < 0) {
            throw ModelError("/probes", "unknown wire '" + p.wire + "'");
        }
        probes.push_back(s.pointOn(w, p.x));
        result.probes.push_back({p.name, {}, {}});
    }
    const double duration = model.dynamics.duration;
    const double rate = model.dynamics.outputRate;
    // 64-bit counts; the work estimate (run/WorkEstimate) has bounded them before the run
    const auto samples = static_cast<std::int64_t>(std::floor(duration * rate + 1e-9)) + 1;
    result.sampleTimes.reserve(static_cast<std::size_t>(samples));
    auto record = [&](double t, double theta) {
        result.sampleTimes.push_back(t);
        for (std::size_t i = 0; i < probes.size(); ++i) {
            const WirePoint& p = probes[i];
            if (theta >= 1.0) {
                result.probes[i].displacement.push_back(p.value(s.U));
                result.probes[i].velocity.push_back(p.value(s.V));
            } else {
                result.probes[i].displacement.push_back(
                    hermite(theta, s.dt, p.value(s.Uprev), p.value(s.Vprev), p.value(s.U), p.value(s.V)));
                result.probes[i].velocity.push_back(
                    hermite(theta, s.dt, p.value(s.Vprev), p.value(s.Aprev), p.value(s.V), p.value(s.A)));
            }
        }
    };
    record(0.0, 1.0);
    std::int64_t nextSample = 1;

    std::vector<double> snapTimes = model.snapshots.times;
    std::sort(snapTimes.begin(), snapTimes.end());
    std::size_t nextSnap = 0;
    std::vector<int> snapWires;
    for (std::size_t w = 0; w < s.mesh.wires.size(); ++w) {
        const auto& names = model.snapshots.wires;
        if (names.empty() || std::find(names.begin(), names.end(), s.mesh.wires[w].name) != names.end()) {
            snapWires.push_back(static_cast<int>(w));
        }
    }
    auto snapshot = [&](double t, double theta) {
        for (int w : snapWires) {
            const MeshWire& wire = s.mesh.wires[static_cast<std::size_t>(w)];
            Snapshot snap;
            snap.time = t;
            snap.wire = wire.name;
            for (int node : wire.nodes) {
                snap.x.push_back(s.statics.positions[static_cast<std::size_t>(node)].x());
                const int d = s.dofs.dof(node, 2);
                double u = 0.0;
                if (d >= 0) {
                    const auto k = static_cast<std::size_t>(d);
                    u = theta >= 1.0 ? s.U[k] : hermite(theta, s.dt, s.Uprev[k], s.Vprev[k], s.U[k], s.V[k]);
                }
                snap.uz.push_back(u);
            }
            result.snapshots.push_back(std::move(snap));
        }
    };
    while (nextSnap < snapTimes.size() && snapTimes[nextSnap] <= 0.0) {
        snapshot(snapTimes[nextSnap++], 1.0);
    }

    // Animation frames.
    const double frameRate = model.dynamics.frameRate;
    const std::int64_t frameCount =
        frameRate > 0.0 ? static_cast<std::int64_t>(std::floor(duration * frameRate + 1e-9)) + 1 : 0;
    result.frameNodes = frameCount > 0 ? static_cast<int>(s.mesh.nodes.size()) : 0;
    result.frameUz.reserve(static_cast<std::size_t>(frameCount) * static_cast<std::size_t>(result.frameNodes));
    std::vector<int> zDof(s.mesh.nodes.size());
    for (std::size_t node = 0; node < zDof.size(); ++node) {
        zDof[node] = s.dofs.dof(static_cast<int>(node), 2);
    }
    auto frame = [&](double t, double theta) {
        result.frameTimes.push_back(t);
        for (int d : zDof) {
            double u = 0.0;
            if (d >= 0) {
                const auto k = static_cast<std::size_t>(d);
                u = theta >= 1.0 ? s.U[k] : hermite(theta, s.dt, s.Uprev[k], s.Vprev[k], s.U[k], s.V[k]);
            }
            result.frameUz.push_back(static_cast<float>(u));
        }
        for (const DynDropper& d : s.droppers) {
            result.frameSlack.push_back(d.slack ? 1 : 0);
        }
    };
    std::int64_t nextFrame = 0;
    if (frameCount > 0) {
        frame(0.0, 1.0);
        nextFrame = 1;
    }

    std::vector<double> staticX;
    for (const Vector3d& p : s.statics.positions) {
        staticX.push_back(p.x());
    }
    UpliftEnvelope envelope(s.mesh, s.dofs, staticX);
    auto lastReport = std::chrono::steady_clock::now();
    for (std::int64_t k = 0; k < s.steps; ++k) {
        if (stop.stop_requested()) {
            throw Cancelled();
        }
        const double tPrev = s.layer * s.dt;
        s.step();
        const double tNow = s.layer * s.dt;
        PhaseClock clock(s.times.output);
        envelope.update(s.U);
        while (nextSample < samples) {
            const double ts = static_cast<double>(nextSample) / rate;
            if (ts > tNow + 1e-12 * s.dt) {
                break;
            }
            record(ts, std::min(1.0, (ts - tPrev) / s.dt));
            ++nextSample;
        }
        while (nextFrame < frameCount) {
            const double tf = static_cast<double>(nextFrame) / frameRate;
            if (tf > tNow + 1e-12 * s.dt) {
                break;
            }
            frame(tf, std::min(1.0, (tf - tPrev) / s.dt));
            ++nextFrame;
        }
        while (nextSnap < snapTimes.size() && snapTimes[nextSnap] <= tNow + 1e-12) {
            const double ts = snapTimes[nextSnap++];
            snapshot(ts, std::min(1.0, (ts - tPrev) / s.dt));
        }
        if (observer) {
            const auto now = std::chrono::steady_clock::now();
            if (now - lastReport > std::chrono::milliseconds(100) || k + 1 == s.steps) {
                lastReport = now;
                observer->progress("dynamics", static_cast<double>(k + 1) / static_cast<double>(s.steps), tNow);
            }
        }
    }
    for (Impl::PantographRun& p : s.pantographs) {
        PantographHistory h;
        h.name = p.name;
        h.staticContactForce = p.dyn->staticContactForce();
        h.aerodynamicLift = p.dyn->aerodynamicLift();
        h.position = std::move(p.position);
        h.force = std::move(p.force);
        h.headHeight = std::move(p.head);
        h.lateral = std::move(p.lateral);
        h.momentum = std::move(p.momentum);
        for (int w : s.contactWires) {
            h.wireNames.push_back(s.mesh.wires[static_cast<std::size_t>(w)].name);
        }
        h.wireForce = std::move(p.wireForce);
        result.pantographs.push_back(std::move(h));
    }
    for (std::size_t i = 0; i < s.supportDof.size(); ++i) {
        if (s.supportDof[i] < 0) {
            continue;
        }
        const MeshSupport& sp = s.mesh.supports[i];
        SupportUplift u;
        u.wire = s.mesh.wires[static_cast<std::size_t>(s.mesh.nodes[static_cast<std::size_t>(sp.node)].wire)].name;
        u.section = model.sections[static_cast<std::size_t>(sp.section)].name;
        u.support = sp.index;
        u.x = sp.x;
        u.maxUplift = s.supportUplift[i];
        result.supportUplift.push_back(u);
    }
    result.envelopes = envelope.result();
    result.dropperClearance = s.stateCheck->clearance();
    result.steps = s.steps;
    result.simulated = static_cast<double>(s.steps) * s.dt;
    result.factorizations = s.factorizations;
    result.dropperStateChanges = s.stateChanges;
    result.unsettledSteps = s.unsettled;
    result.heldSlack = s.heldSlack;
    result.maxSlackDroppers = s.maxSlack;
    result.phases = s.times;
    result.linearSolver = s.solverKind == LinearSolverKind::Band ? "band" : "sparse-ldlt";
    result.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return result;
}

} // namespace catenary
