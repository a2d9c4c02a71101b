#include "dynamics/StateCheck.h"

#include "io/ModelError.h"

#include <cmath>
#include <cstdio>
#include <limits>

namespace catenary {

namespace {

std::string number(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.4g", v);
    return buf;
}

} // namespace

std::string conditionalStability(const IntegratorCoefficients& c) {
    const double gammaMin = 0.5 - c.alphaM + c.alphaF;
    if (c.alphaM > c.alphaF) {
        return "alpha_m = " + number(c.alphaM) + " > alpha_f = " + number(c.alphaF);
    }
    if (c.alphaF > 0.5) {
        return "alpha_f = " + number(c.alphaF) + " > 1/2";
    }
    if (c.gamma < gammaMin - 1e-12) {
        return "gamma = " + number(c.gamma) + " < " + number(gammaMin);
    }
    if (c.beta < 0.5 * c.gamma - 1e-12) {
        return "beta = " + number(c.beta) + " < gamma/2 = " + number(0.5 * c.gamma);
    }
    return {};
}

std::string integratorKey(const Model& model) {
    const IntegratorSpec& spec = model.dynamics.integrator;
    if (spec.rhoInf) {
        return "/dynamics/integrator/rho_inf";
    }
    if (spec.name == "newmark") {
        const IntegratorCoefficients c = coefficientsOf(spec);
        return c.gamma < 0.5 ? "/dynamics/integrator/gamma" : "/dynamics/integrator/beta";
    }
    return "/dynamics/integrator";
}

double largestFrequency(const BandMatrix& M, const BandMatrix& K, int iterations) {
    const int n = M.size();
    BandCholesky mf;
    if (n == 0 || mf.factorize(M) != 0) {
        return 0.0;
    }
    const std::size_t sz = static_cast<std::size_t>(n);
    std::vector<double> x(sz), kx(sz), mx(sz);
    for (std::size_t i = 0; i < sz; ++i) {
        x[i] = 1.0 + 0.5 * std::sin(1.7 * static_cast<double>(i)); // not orthogonal to the top modes
    }
    double lambda = 0.0; // omega^2, the Rayleigh quotient x'Kx / x'Mx
    for (int k = 0; k < iterations; ++k) {
        K.multiply(x.data(), kx.data());
        M.multiply(x.data(), mx.data());
        double xKx = 0.0, xMx = 0.0;
        for (std::size_t i = 0; i < sz; ++i) {
            xKx += x[i] * kx[i];
            xMx += x[i] * mx[i];
        }
        if (!(xMx > 0.0)) {
            return 0.0;
        }
        lambda = xKx / xMx;
        x = kx; // x <- M^-1 K x, scaled to a largest entry of 1
        mf.solveInPlace(x.data());
        double largest = 0.0;
        for (const double v : x) {
            largest = std::max(largest, std::abs(v));
        }
        if (!(largest > 0.0) || !std::isfinite(largest)) {
            break;
        }
        for (double& v : x) {
            v /= largest;
        }
    }
    return std::sqrt(std::max(lambda, 0.0));
}

void StateCheck::estimateCriticalTimeStep(const BandMatrix& M, const BandMatrix& K) {
    const IntegratorCoefficients c = coefficientsOf(m_model.dynamics.integrator);
    const bool newmark = c.alphaM == 0.0 && c.alphaF == 0.0;
    if (!newmark || conditionalStability(c).empty() || !(c.gamma / 2 - c.beta > 0.0)) {
        return;
    }
    const double omegaMax = largestFrequency(M, K); // rad/s
    if (omegaMax > 0.0) {
        m_criticalTimeStep = 1.0 / std::sqrt(c.gamma / 2 - c.beta) / omegaMax;
    }
}

StateCheck::StateCheck(const Model& model, const Mesh& mesh, const StaticResult& statics, const DofMap& dofs,
                       double timeStep)
    : m_model(model), m_mesh(mesh), m_dofs(dofs), m_timeStep(timeStep) {
    for (const MeshDropper& d : mesh.droppers) {
        DropperEnds e;
        e.upperDof = dofs.dof(d.upperNode, 2);
        e.lowerDof = dofs.dof(d.lowerNode, 2);
        e.staticGap = statics.positions[static_cast<std::size_t>(d.upperNode)].z() -
                      statics.positions[static_cast<std::size_t>(d.lowerNode)].z();
        e.x = d.x;
        m_droppers.push_back(e);
    }
}

void StateCheck::check(double t, const std::vector<double>& u, bool uBounded, const std::vector<double>& pantograph) {
    if (!uBounded) {
        diverged(t, u, 0);
    }
    for (std::size_t k = 0; k < pantograph.size(); ++k) {
        if (!(std::abs(pantograph[k]) < 1e300)) { // non-finite contact force or head position
            const std::string& name = m_model.train.pantographs[k / 2].name;
            throw Error("the dynamic run stopped at t = " + number(t) + " s: the " +
                        (k % 2 == 0 ? "contact force" : "head position") + " of pantograph '" + name +
                        "' is not finite; likely cause: " + likelyCause());
        }
    }
    for (const DropperEnds& e : m_droppers) {
        const double up = e.upperDof >= 0 ? u[static_cast<std::size_t>(e.upperDof)] : 0.0;
        const double low = e.lowerDof >= 0 ? u[static_cast<std::size_t>(e.lowerDof)] : 0.0;
        const double gap = e.staticGap + up - low;
        if (gap < m_clearance.minimum) {
            m_clearance = {gap, e.staticGap, e.x, t};
        }
    }
}

void StateCheck::diverged(double t, const std::vector<double>& u, std::size_t worst) const {
    // The largest displacement (the first non-finite one wins) and where it is.
    for (std::size_t i = 1; i < u.size() && std::isfinite(u[worst]); ++i) {
        if (!std::isfinite(u[i]) || std::abs(u[i]) > std::abs(u[worst])) {
            worst = i;
        }
    }
    std::string axis, place = " at an unknown DOF";
    static const char* const kAxes[] = {"longitudinal ", "lateral ", "vertical "};
    for (std::size_t node = 0; node < m_mesh.nodes.size(); ++node) {
        for (int comp = 0; comp < 3; ++comp) {
            if (m_dofs.dof(static_cast<int>(node), comp) == static_cast<int>(worst)) {
                const MeshNode& mn = m_mesh.nodes[node];
                axis = kAxes[comp];
                place = " on wire " + m_mesh.wires[static_cast<std::size_t>(mn.wire)].name +
                        " at x = " + number(mn.design.x()) + " m";
            }
        }
    }
    const double v = u[worst];
    const std::string size = std::isfinite(v) ? "a " + axis + "displacement of " + number(v) + " m" + place +
                                                    ", beyond " + number(kDivergedDisplacement_m) +
                                                    " m (diverging, or far outside the model)"
                                              : "a non-finite " + axis + "displacement" + place;
    throw Error("the dynamic run stopped at t = " + number(t) + " s: " + size +
                "; likely cause: " + likelyCause());
}

std::string StateCheck::likelyCause() const {
    const IntegratorCoefficients c = coefficientsOf(m_model.dynamics.integrator);
    if (const std::string why = conditionalStability(c); !why.empty()) {
        const std::string critical =
            m_criticalTimeStep > 0.0 ? " of about " + number(m_criticalTimeStep) + " s" : std::string();
        return "the integrator is only conditionally stable (" + why + ") and the time step " +
               number(m_timeStep) + " s is above its critical step" + critical + "; change " +
               integratorKey(m_model) + " to meet the condition or reduce /dynamics/time_step_s";
    }
    // A point force larger than the tension of the wire it acts on kinks the wire by more than
    // 26 degrees: far outside the small displacements of the linear dynamics.
    double smallestTension = std::numeric_limits<double>::infinity();
    for (const SectionSpec& s : m_model.sections) {
        for (const WireSpec& w : s.wires) {
            smallestTension = std::min(smallestTension, w.tension);
        }
    }
    std::string key;
    double largest = 0.0;
    for (std::size_t i = 0; i < m_model.loads.size(); ++i) {
        const LoadSpec& l = m_model.loads[i];
        const double f = std::max(std::abs(l.force), std::abs(l.lateralForce));
        if (f > largest) {
            largest = f;
            key = "/loads/" + std::to_string(i) +
                  (std::abs(l.force) >= std::abs(l.lateralForce) ? "/force_N" : "/lateral_force_N");
        }
    }
    for (std::size_t i = 0; i < m_model.pantographModels.size(); ++i) {
        const double f = std::abs(m_model.pantographModels[i].staticForce);
        if (f > largest) {
            largest = f;
            key = "/pantograph_models/" + std::to_string(i) + "/static_force_N";
        }
    }
    if (largest > smallestTension) {
        return "the force " + key + " = " + number(largest) + " N exceeds the smallest wire tension (" +
               number(smallestTension) + " N), far beyond the small displacements of the linear dynamics";
    }
    return "the static state (look for slack or compressed wires in the static results) or too large a "
           "time step (/dynamics/time_step_s = " +
           number(m_timeStep) + " s)";
}

} // namespace catenary
