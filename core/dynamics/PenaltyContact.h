#pragma once
// Pantographs on the line and the penalty contact with the contact wires (docs/theory.md,
// "Pantographs and contact"). Within a step the catenary's acceleration is linear in the
// contact forces, a = a0 + (1 - alpha_f) sum_j F_j S^-1 N_j^T, and so is each pantograph's head;
// the forces solve a small complementarity problem F_j = k_c max(0, penetration_j(F)) exactly
// by an active-set iteration, with the pantographs' dry friction relinearized until it settles.

#include "dynamics/EffectiveMatrix.h"
#include "dynamics/Integrator.h"
#include "dynamics/WirePoint.h"
#include "pantograph/PantographDynamics.h"
#include "statics/StaticSolver.h"

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

namespace catenary {

// A contact of a pantograph's strip with a contact wire.
struct ContactPoint {
    int wire = -1;         // index into PenaltyContact::contactWires()
    WirePoint point;       // vertical DOFs and weights on the contact wire
    double zStatic = 0.0;  // m, static height of the wire there
    double yStatic = 0.0;  // m, static lateral position
    double force = 0.0;    // N, last solved
};

struct PantographOnLine {
    std::string name;
    const PantographModel* model = nullptr;
    double offset = 0.0;   // m, along the train
    double zRef = 0.0;     // m, head height at q = 0
    std::unique_ptr<PantographDynamics> dyn;
    std::vector<ContactPoint> points; // of the current step
};

// Contact forces F (N) of the complementarity problem system F = d on the active points,
// F = 0 and d - system F <= 0 on the others, for the penetrations d (m) of the contact-free
// trial; system (m/N) holds the flexibilities of catenary, penalty springs and heads.
Eigen::VectorXd activeSetForces(const Eigen::MatrixXd& system, const Eigen::VectorXd& d);

class PenaltyContact {
public:
    // `elasticity`: the contact wires' small-force elasticity of `statics` (staticElasticity), for
    // the pantographs' working heights.
    PenaltyContact(const Model& model, const Mesh& mesh, const StaticResult& statics, const DofMap& dofs,
                   const IntegratorCoefficients& c, double timeStep, const std::vector<ElasticityCurve>& elasticity);

    bool empty() const { return m_pantographs.empty(); }
    const std::vector<PantographOnLine>& pantographs() const { return m_pantographs; }
    const std::vector<int>& contactWires() const { return m_contactWires; } // mesh wires, contact role
    double position(const PantographOnLine& p, double t) const; // m, x of the pantograph at t (s)

    // Adds the contact forces of the initial (static) state to f (N).
    void addContactForces(std::vector<double>& f) const;
    // Starts the step that ends at tNext (s): predictors of the pantographs, contact points.
    void beginStep(double tNext);
    // `a` holds the catenary's contact-free trial a0 on entry and the acceleration with contact
    // on return; uHat is the step's displacement predictor.
    void solve(const std::vector<double>& uHat, std::vector<double>& a, EffectiveMatrix& effective);
    void commit();
    // Contact force (N) and head displacement (m) of every pantograph (StateCheck).
    void state(std::vector<double>& out) const;

private:
    struct Ref {
        int pantograph;
        ContactPoint* cp;
    };
    void setUpPantographs(const Model& model, const std::vector<ElasticityCurve>& elasticity);
    double workingUplift(const PantographOnLine& p, double staticForce,
                         const std::vector<ElasticityCurve>& elasticity) const; // m
    void findContacts(PantographOnLine& p, double x) const;
    const SparseColumn& column(int d, EffectiveMatrix& effective);
    // The step's missing columns at once (on two threads where faster), when there are several;
    // with a second thread, together with those the next step's points will need.
    void prefetchColumns(const std::vector<Ref>& refs, EffectiveMatrix& effective);
    Eigen::VectorXd influence(const std::vector<Ref>& refs, const std::vector<double>& uHat,
                              const std::vector<double>& a0, EffectiveMatrix& effective);
    Eigen::MatrixXd flexibility(const std::vector<Ref>& refs) const;
    Eigen::VectorXd forcesWithFriction(const std::vector<Ref>& refs, const Eigen::VectorXd& w0,
                                       const Eigen::MatrixXd& G);

    const Model& m_model;
    const Mesh& m_mesh;
    const StaticResult& m_statics;
    const DofMap& m_dofs;
    IntegratorCoefficients m_c;
    double m_dt = 0.0;    // s
    double m_tNext = 0.0; // s, end of the current step
    std::vector<PantographOnLine> m_pantographs;
    std::vector<int> m_contactWires;
    // S^-1 e_d per DOF d, valid for one factorization of S (m_columnsVersion).
    std::unordered_map<int, SparseColumn> m_columns;
    std::uint64_t m_columnsVersion = 0;
    std::vector<SparseColumn> m_influence; // per contact point of the step: sum of w S^-1 e_d
};

} // namespace catenary
