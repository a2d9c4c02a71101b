#include "dynamics/PenaltyContact.h"

#include "io/ModelError.h"
#include "pantograph/WorkingHeight.h"
#include "util/ThreadChoice.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace catenary {

namespace {

// Influence columns S^-1 e_d below this fraction of their largest entry are cut off: below the
// round-off of that entry (2.2e-16), and what they add to an acceleration is below 1e-16 of the
// largest the contact force adds.
constexpr double kColumnCutoff = 1e-16;

// Columns of earlier positions are dropped beyond this many (moving along the wire needs about
// one new column per node).
constexpr std::size_t kMaxCachedColumns = 64;

// Dry friction is relinearized at most this often per step, until the head velocities change
// by less than kFrictionTolerance (m/s).
constexpr int kMaxFrictionIterations = 30;
constexpr double kFrictionTolerance = 1e-9;

double valueIn(const WirePoint& pt, const SparseColumn& col) {
    double s = 0.0;
    for (const auto& [dof, weight] : {std::pair{pt.dof1, pt.w1}, std::pair{pt.dof2, pt.w2}}) {
        if (dof >= col.first && dof <= col.last) {
            s += weight * col.values[static_cast<std::size_t>(dof - col.first)];
        }
    }
    return s;
}

// Forces of the active points (F = 0 elsewhere).
void solveActive(const Eigen::MatrixXd& system, const Eigen::VectorXd& d, const std::vector<char>& active,
                 Eigen::VectorXd& force) {
    std::vector<int> idx;
    for (int j = 0; j < static_cast<int>(active.size()); ++j) {
        if (active[static_cast<std::size_t>(j)]) {
            idx.push_back(j);
        }
    }
    force.setZero();
    if (idx.empty()) {
        return;
    }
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

} // namespace

Eigen::VectorXd activeSetForces(const Eigen::MatrixXd& system, const Eigen::VectorXd& d) {
    const int m = static_cast<int>(d.size());
    Eigen::VectorXd force = Eigen::VectorXd::Zero(m);
    // Start: contact where the trial penetrates.
    std::vector<char> active(static_cast<std::size_t>(m));
    for (int j = 0; j < m; ++j) {
        active[static_cast<std::size_t>(j)] = d[j] > 0.0;
    }
    for (int it = 0; it < 4 * m + 4; ++it) {
        solveActive(system, d, active, force);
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
    return force;
}

PenaltyContact::PenaltyContact(const Model& model, const Mesh& mesh, const StaticResult& statics, const DofMap& dofs,
                               const IntegratorCoefficients& c, double timeStep,
                               const std::vector<ElasticityCurve>& elasticity)
    : m_model(model), m_mesh(mesh), m_statics(statics), m_dofs(dofs), m_c(c), m_dt(timeStep) {
    for (std::size_t w = 0; w < mesh.wires.size(); ++w) {
        if (mesh.wires[w].role == WireRole::Contact) {
            m_contactWires.push_back(static_cast<int>(w));
        }
    }
    setUpPantographs(model, elasticity);
}

double PenaltyContact::position(const PantographOnLine& p, double t) const {
    return m_model.train.start + p.offset + m_model.train.speed * t;
}

// The mean static uplift under the strip over the pantograph's analysis section (the whole run
// when the model names none), pushing with F_s (pantograph/WorkingHeight).
double PenaltyContact::workingUplift(const PantographOnLine& p, double staticForce,
                                     const std::vector<ElasticityCurve>& elasticity) const {
    if (p.model->staticForceAt != StaticForceHeight::Working || p.model->stages.back().stiffness <= 0.0) {
        return 0.0; // no roof spring: the push does not depend on the height
    }
    const double start = position(p, 0.0), end = position(p, m_model.dynamics.duration);
    const double from = m_model.analysis.from.value_or(std::min(start, end));
    const double to = m_model.analysis.to.value_or(std::max(start, end));
    const auto wiresAt = [&](double x) {
        PantographOnLine probe;
        probe.model = p.model;
        findContacts(probe, x);
        std::vector<WireUnderStrip> wires;
        for (const ContactPoint& cp : probe.points) {
            const MeshWire& wire = m_mesh.wires[static_cast<std::size_t>(m_contactWires[static_cast<std::size_t>(cp.wire)])];
            wires.push_back({wire.name, cp.zStatic});
        }
        return wires;
    };
    return staticForce * meanStripElasticity(elasticity, wiresAt, from, to, staticForce);
}

void PenaltyContact::setUpPantographs(const Model& model, const std::vector<ElasticityCurve>& elasticity) {
    for (const PantographSpec& ps : model.train.pantographs) {
        const auto it = std::find_if(model.pantographModels.begin(), model.pantographModels.end(),
                                     [&](const PantographModel& m) { return m.name == ps.model; });
        if (it == model.pantographModels.end()) {
            throw ModelError("/train/pantographs", "unknown pantograph model '" + ps.model + "'");
        }
        PantographOnLine p;
        p.name = ps.name;
        p.model = &*it;
        p.offset = ps.offset;
        const double staticForce = it->staticForce + aerodynamicLift(*it, model.train.speed);
        p.dyn = std::make_unique<PantographDynamics>(*it, m_c, m_dt, model.train.speed,
                                                     workingUplift(p, staticForce, elasticity));
        // The head starts in static equilibrium on the wire(s) under it: its reference
        // height puts the static contact force into the penalty springs.
        findContacts(p, position(p, 0.0));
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
        } else if (!m_contactWires.empty()) {
            p.zRef = m_mesh.wires[static_cast<std::size_t>(m_contactWires.front())].heightAtSupports +
                     fs / it->contactStiffness;
        }
        m_pantographs.push_back(std::move(p));
    }
}

// Contact wires under the pantograph's strip at x.
void PenaltyContact::findContacts(PantographOnLine& p, double x) const {
    p.points.clear();
    for (std::size_t k = 0; k < m_contactWires.size(); ++k) {
        const int w = m_contactWires[k];
        int seg = 0;
        double w2 = 0.0;
        if (!m_mesh.locate(w, x, seg, w2)) {
            continue;
        }
        const MeshWire& wire = m_mesh.wires[static_cast<std::size_t>(w)];
        const auto& a = m_statics.positions[static_cast<std::size_t>(wire.nodes[static_cast<std::size_t>(seg)])];
        const auto& b = m_statics.positions[static_cast<std::size_t>(wire.nodes[static_cast<std::size_t>(seg) + 1])];
        ContactPoint cp;
        cp.wire = static_cast<int>(k);
        cp.zStatic = (1 - w2) * a.z() + w2 * b.z();
        cp.yStatic = (1 - w2) * a.y() + w2 * b.y();
        if (std::abs(cp.yStatic) > p.model->headHalfWidth) {
            continue;
        }
        cp.point = wirePoint(m_mesh, m_dofs, w, x);
        p.points.push_back(cp);
    }
}

void PenaltyContact::addContactForces(std::vector<double>& f) const {
    for (const PantographOnLine& p : m_pantographs) {
        for (const ContactPoint& cp : p.points) {
            cp.point.add(f, cp.force);
        }
    }
}

void PenaltyContact::beginStep(double tNext) {
    m_tNext = tNext;
    for (PantographOnLine& p : m_pantographs) {
        p.dyn->beginStep();
        findContacts(p, position(p, tNext));
    }
}

void PenaltyContact::commit() {
    for (PantographOnLine& p : m_pantographs) {
        p.dyn->commit();
    }
}

void PenaltyContact::state(std::vector<double>& out) const {
    out.clear();
    for (const PantographOnLine& p : m_pantographs) {
        double total = 0.0;
        for (const ContactPoint& cp : p.points) {
            total += cp.force;
        }
        out.push_back(total);
        out.push_back(p.dyn->headDisplacement());
    }
}

const SparseColumn& PenaltyContact::column(int d, EffectiveMatrix& effective) {
    auto it = m_columns.find(d);
    if (it != m_columns.end()) {
        return it->second;
    }
    return m_columns.emplace(d, effective.unitColumn(d, kColumnCutoff)).first->second;
}

void PenaltyContact::prefetchColumns(const std::vector<Ref>& refs, EffectiveMatrix& effective) {
    std::vector<int> missing;
    const auto want = [&](const WirePoint& pt) {
        for (const auto& [dof, weight] : {std::pair{pt.dof1, pt.w1}, std::pair{pt.dof2, pt.w2}}) {
            if (dof >= 0 && weight != 0.0 && m_columns.find(dof) == m_columns.end() &&
                std::find(missing.begin(), missing.end(), dof) == missing.end()) {
                missing.push_back(dof);
            }
        }
    };
    for (const Ref& ref : refs) {
        want(ref.cp->point);
    }
    if (missing.empty()) {
        return;
    }
    // The train's positions are known ahead: a column the next step will need is solved now,
    // beside this step's, when a second thread may take it (with one it would be lost whenever
    // a dropper change refactorizes S in between; the columns are the same bits either way).
    if (stepThreads() != StepThreads::One && secondThreadAvailable()) {
        for (const PantographOnLine& p : m_pantographs) {
            PantographOnLine ahead;
            ahead.model = p.model;
            findContacts(ahead, position(p, m_tNext + m_dt));
            for (const ContactPoint& cp : ahead.points) {
                want(cp.point);
            }
        }
    }
    if (missing.size() < 2) {
        return; // column() solves a single one
    }
    std::vector<SparseColumn> columns = effective.unitColumns(missing, kColumnCutoff);
    for (std::size_t i = 0; i < missing.size(); ++i) {
        m_columns.emplace(missing[i], std::move(columns[i]));
    }
}

// Influence columns y_j = sum_d w_d S^-1 e_d of the step's contact points (over the union of
// the columns' ranges; the rest is 0) and the contact-free wire displacements w0 (m).
Eigen::VectorXd PenaltyContact::influence(const std::vector<Ref>& refs, const std::vector<double>& uHat,
                                          const std::vector<double>& a0, EffectiveMatrix& effective) {
    const int m = static_cast<int>(refs.size());
    const int n = m_dofs.count;
    const double bdt2 = m_c.beta * m_dt * m_dt;
    if (m_influence.size() < static_cast<std::size_t>(m)) {
        m_influence.resize(static_cast<std::size_t>(m));
    }
    Eigen::VectorXd w0(m);
    for (int j = 0; j < m; ++j) {
        const WirePoint& pt = refs[static_cast<std::size_t>(j)].cp->point;
        SparseColumn& yj = m_influence[static_cast<std::size_t>(j)];
        yj.first = n;
        yj.last = -1;
        const SparseColumn* cols[2] = {nullptr, nullptr};
        const double weights[2] = {pt.w1, pt.w2};
        int k = 0;
        for (const auto& [dof, weight] : {std::pair{pt.dof1, pt.w1}, std::pair{pt.dof2, pt.w2}}) {
            if (dof >= 0 && weight != 0.0) {
                cols[k] = &column(dof, effective);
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
            const std::size_t len = cols[q]->values.size();
            for (std::size_t i = 0; i < len; ++i) {
                dst[i] += weights[q] * src[i];
            }
        }
        w0[j] = pt.value(uHat) + bdt2 * pt.value(a0);
    }
    return w0;
}

// Step flexibility G_jk = (1 - alpha_f) beta tau^2 N_j S^-1 N_k^T (m/N).
Eigen::MatrixXd PenaltyContact::flexibility(const std::vector<Ref>& refs) const {
    const int m = static_cast<int>(refs.size());
    const double bdt2 = m_c.beta * m_dt * m_dt;
    Eigen::MatrixXd G(m, m);
    for (int j = 0; j < m; ++j) {
        for (int k = 0; k < m; ++k) {
            G(j, k) = (1 - m_c.alphaF) * bdt2 *
                      valueIn(refs[static_cast<std::size_t>(j)].cp->point, m_influence[static_cast<std::size_t>(k)]);
        }
    }
    return G;
}

// Contact forces with the heads' response q_head = h0 - h1 sum F of the current friction
// linearization, relinearized until the pantographs' velocities settle.
Eigen::VectorXd PenaltyContact::forcesWithFriction(const std::vector<Ref>& refs, const Eigen::VectorXd& w0,
                                                   const Eigen::MatrixXd& G) {
    const int m = static_cast<int>(refs.size());
    Eigen::VectorXd force = Eigen::VectorXd::Zero(m);
    for (int frictionIter = 0; frictionIter < kMaxFrictionIterations; ++frictionIter) {
        Eigen::VectorXd d(m);
        Eigen::MatrixXd system = G;
        for (int j = 0; j < m; ++j) {
            const Ref& rj = refs[static_cast<std::size_t>(j)];
            const PantographOnLine& p = m_pantographs[static_cast<std::size_t>(rj.pantograph)];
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
        force = activeSetForces(system, d);
        double change = 0.0;
        for (std::size_t i = 0; i < m_pantographs.size(); ++i) {
            double total = 0.0;
            for (int j = 0; j < m; ++j) {
                if (refs[static_cast<std::size_t>(j)].pantograph == static_cast<int>(i)) {
                    total += force[j];
                }
            }
            change = std::max(change, m_pantographs[i].dyn->trial(total));
        }
        if (change < kFrictionTolerance) {
            break;
        }
    }
    return force;
}

void PenaltyContact::solve(const std::vector<double>& uHat, std::vector<double>& a, EffectiveMatrix& effective) {
    // Stale columns are dropped here, before any is referenced in this step (column() hands
    // out references into the cache).
    if (m_columnsVersion != effective.version() || m_columns.size() > kMaxCachedColumns) {
        m_columns.clear();
        m_columnsVersion = effective.version();
    }
    std::vector<Ref> refs;
    for (std::size_t i = 0; i < m_pantographs.size(); ++i) {
        for (ContactPoint& cp : m_pantographs[i].points) {
            refs.push_back({static_cast<int>(i), &cp});
        }
    }
    if (refs.empty()) {
        for (PantographOnLine& p : m_pantographs) {
            p.dyn->trial(0.0);
        }
        return;
    }
    prefetchColumns(refs, effective);
    const Eigen::VectorXd w0 = influence(refs, uHat, a, effective);
    const Eigen::VectorXd force = forcesWithFriction(refs, w0, flexibility(refs));
    // a = a0 + (1 - alpha_f) sum_j F_j y_j
    for (std::size_t j = 0; j < refs.size(); ++j) {
        const auto jj = static_cast<Eigen::Index>(j);
        refs[j].cp->force = force[jj];
        const SparseColumn& yj = m_influence[j];
        const double scale = (1 - m_c.alphaF) * force[jj];
        double* dst = a.data() + yj.first;
        const std::size_t len = yj.values.size();
        for (std::size_t i = 0; i < len; ++i) {
            dst[i] += scale * yj.values[i];
        }
    }
}

} // namespace catenary
