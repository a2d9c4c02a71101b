#include "dynamics/TransientSolver.h"

#include "dynamics/DropperSlack.h"
#include "dynamics/ExternalLoads.h"
#include "dynamics/LinearSystem.h"
#include "dynamics/PenaltyContact.h"
#include "dynamics/Recorder.h"
#include "dynamics/StateCheck.h"
#include "dynamics/WirePoint.h"

#include "io/ModelError.h"
#include "io/RunBounds.h"
#include "fem/SplitBandSolver.h"
#include "util/FlushDenormals.h"
#include "util/ThreadChoice.h"

#include <algorithm>
#include <chrono>
#include <utility>

namespace catenary {

namespace {

// The catenary's layers in equation order: n (prev) and n+1, the step's predictors and the
// generalized-alpha balance terms.
struct Layers {
    std::vector<double> U, V, A;             // m, m/s, m/s^2 of the current layer
    std::vector<double> Uprev, Vprev, Aprev; // the layer before
    std::vector<double> P, R;                // N: M A and the whole right-hand side F of the layer
    std::vector<double> Uhat, Vhat;          // predictors of the step
    std::vector<double> F;                   // N, external force at the end of the step
    std::vector<double> work, rhs;           // scratch

    explicit Layers(std::size_t n)
        : U(n, 0.0), V(n, 0.0), A(n, 0.0), Uprev(n, 0.0), Vprev(n, 0.0), Aprev(n, 0.0), P(n, 0.0), R(n, 0.0),
          Uhat(n, 0.0), Vhat(n, 0.0), F(n, 0.0), work(n, 0.0), rhs(n, 0.0) {}

    StepView view(double tPrev, double tNow, const std::vector<char>& slack) const {
        return {tPrev, tNow, Uprev, Vprev, Aprev, U, V, A, slack};
    }
    // The current layer as both ends of a step (the initial state).
    StepView current(const std::vector<char>& slack) const { return {0.0, 0.0, U, V, A, U, V, A, slack}; }
};

// The load part of the trial right-hand side at one entry: f - c v^ - g, weighted with the
// previous layer's balance terms for generalized-alpha (see solveTrial).
template <bool GeneralizedAlphaScheme>
inline double loadTerm(const GeneralizedAlpha& integ, double f, double c, double vHat, double g, double r, double p) {
    const double load = f - c * vHat - g;
    return GeneralizedAlphaScheme ? integ.weightedForce(load, r, p) : load;
}

// The fused passes below are compiled for x86-64-v3 (AVX2) and the baseline, picked at load
// time as the band kernels; without contraction to FMA, so that both round as the scalar
// formulas of GeneralizedAlpha (the results stay those of the baseline build).
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && defined(__linux__)
#define CATENARY_PASS_CLONES __attribute__((target_clones("arch=x86-64-v3", "default"), optimize("fp-contract=off")))
#else
#define CATENARY_PASS_CLONES
#endif

// The vectors of the fused passes below (no two overlap).
struct PassVectors {
    const double *u, *v, *a;         // previous layer
    const double *f, *c, *g, *r, *p; // external force, damping, slack offset, balance terms
    double *uHat, *vHat, *w, *rhs;   // predictors, stiffness argument, right-hand side
};

// The same vectors from element k on (a part of a pass; a vector a scheme does not use stays null).
PassVectors shifted(const PassVectors& v, std::size_t k) {
    auto at = [k](auto* p) { return p != nullptr ? p + k : p; };
    return {at(v.u), at(v.v), at(v.a), at(v.f), at(v.c), at(v.g), at(v.r), at(v.p),
            at(v.uHat), at(v.vHat), at(v.w), at(v.rhs)};
}

// The step's first pass, each vector streamed once: the predictors U^, V^ from the previous
// layer, the stiffness argument w = U^ + beta_R V^ and the load part of the right-hand side.
// ivdep: the vectors do not overlap (twelve of them are beyond the compiler's alias checks).
template <bool GeneralizedAlphaScheme>
CATENARY_PASS_CLONES void predictPass(const GeneralizedAlpha& integrator, double betaR, std::size_t n, const PassVectors& x) {
    const GeneralizedAlpha integ = integrator;
    const double *u = x.u, *v = x.v, *a = x.a, *f = x.f, *c = x.c, *g = x.g, *r = x.r, *p = x.p;
    double *uHat = x.uHat, *vHat = x.vHat, *w = x.w, *rhs = x.rhs;
#pragma GCC ivdep
    for (std::size_t i = 0; i < n; ++i) {
        const double uh = integ.predictU(u[i], v[i], a[i]);
        const double vh = integ.predictV(v[i], a[i]);
        uHat[i] = uh;
        vHat[i] = vh;
        w[i] = uh + betaR * vh;
        rhs[i] = loadTerm<GeneralizedAlphaScheme>(integ, f[i], c[i], vh, g[i], r[i], p[i]);
    }
}

// The load part alone, for a solve again after dropper changes (the slack offsets g changed).
template <bool GeneralizedAlphaScheme>
CATENARY_PASS_CLONES void loadPass(const GeneralizedAlpha& integrator, std::size_t n, const PassVectors& x) {
    const GeneralizedAlpha integ = integrator;
    const double *f = x.f, *c = x.c, *vHat = x.vHat, *g = x.g, *r = x.r, *p = x.p;
    double* rhs = x.rhs;
#pragma GCC ivdep
    for (std::size_t i = 0; i < n; ++i) {
        rhs[i] = loadTerm<GeneralizedAlphaScheme>(integ, f[i], c[i], vHat[i], g[i], r[i], p[i]);
    }
}

// U(n+1), V(n+1) from the predictors and A(n+1) = a. Returns false when a displacement is not
// finite or beyond kDivergedDisplacement_m (StateCheck; here, not in a pass of its own, because
// the vectors are streamed anyway: `!(|u| <= bound)` is also true for NaN).
CATENARY_PASS_CLONES bool correctPass(const GeneralizedAlpha& integrator, std::size_t n, const double* __restrict uHat,
                 const double* __restrict vHat, const double* __restrict a, double* __restrict u,
                 double* __restrict v) {
    const GeneralizedAlpha integ = integrator;
    bool bad = false;
#pragma GCC ivdep
    for (std::size_t i = 0; i < n; ++i) {
        const double ui = integ.correctU(uHat[i], a[i]);
        u[i] = ui;
        v[i] = integ.correctV(vHat[i], a[i]);
        bad |= !(std::abs(ui) <= kDivergedDisplacement_m);
    }
    return !bad;
}

// The static elasticity the pantographs' working heights need: the given curves, else computed
// when a pantograph pushes at its working height against a roof spring.
std::vector<ElasticityCurve> elasticityFor(const Model& model, const Mesh& mesh, const StaticResult& statics,
                                           const std::vector<ElasticityCurve>* given) {
    if (given) {
        return *given;
    }
    const bool needed = !model.train.pantographs.empty() &&
                        std::any_of(model.pantographModels.begin(), model.pantographModels.end(), [](const auto& p) {
                            return p.staticForceAt == StaticForceHeight::Working && !p.stages.empty() &&
                                   p.stages.back().stiffness > 0.0;
                        });
    if (!needed) {
        return {};
    }
    Mesh copy = mesh; // staticElasticity works on a mesh it may touch
    return staticElasticity(model, copy, statics);
}

} // namespace

struct TransientSolver::Impl {
    const Model& model;
    const Mesh& mesh;
    const StaticResult& statics;
    PhaseTimes times;
    LinearSystem system;
    GeneralizedAlpha integrator;
    std::int64_t steps = 0; // for the model's duration, at most kMaxTimeSteps
    int layer = 0;
    ExternalLoads loads;
    std::vector<ElasticityCurve> elasticity;
    PenaltyContact contact;
    DropperSlack slack;
    EffectiveMatrix effective;
    Layers x;
    StepHistory history;
    StateCheck stateCheck;
    bool displacementsBounded = true; // of the latest corrector pass (StateCheck)
    std::vector<double> pantographState; // contact force (N) and head displacement (m) per pantograph
    // The right-hand side's band product and the element-wise passes on one thread or two
    // (large models only, as the solve).
    ThreadChoice productThreads, predictThreads, loadThreads, correctThreads;
    bool largeModel = false;

    Impl(const Model& mo, const Mesh& me, const StaticResult& st, LinearSolverKind kind,
         const std::vector<ElasticityCurve>* givenElasticity)
        : model(mo), mesh(me), statics(st), system(mo, me, st),
          // time_step_s, or the Courant number c dt / h with the fastest wave and the maximum
          // element length; counted in 64 bits and refused beyond kMaxTimeSteps (io/RunBounds).
          integrator(coefficientsOf(mo.dynamics.integrator), dynamicTimeStep(mo)), steps(dynamicStepCount(mo)),
          loads(mo, me, system.dofs(), dt()),
          elasticity(elasticityFor(mo, me, st, givenElasticity)),
          contact(mo, me, st, system.dofs(), integrator.coefficients(), dt(), elasticity),
          slack(system.dofs(), system.droppers(), mo.dynamics.dropperSlack, mo.dynamics.maxSlackIterations),
          effective(system.size(), system.dofs().bandwidth, kind), x(static_cast<std::size_t>(system.size())),
          history(mo, me, system.dofs(), contact), stateCheck(mo, me, st, system.dofs(), dt()) {
        largeModel = system.size() >= SplitBandSolver::kMinRows;
        initialState();
        effective.assemble(system.mass(), integrator.massFactor(system.rayleighMass()), system.stiffness(),
                           integrator.stiffnessFactor(system.rayleighStiffness()), system.damping(),
                           integrator.dampingFactor());
        history.record(0.0, x.U, contact);
        stateCheck.estimateCriticalTimeStep(system.mass(), system.stiffness());
    }

    double dt() const { return integrator.timeStep(); }
    double time() const { return layer * dt(); }

    // U(0): the static response to the held (released) loads; V(0) = M^-1 impulses at t = 0;
    // A(0) = M^-1 F(0) with the static contact forces.
    void initialState() {
        std::vector<double> held(x.U.size(), 0.0);
        if (loads.addHeldForces(held)) {
            BandCholesky kf;
            if (kf.factorize(system.stiffness()) != 0) {
                throw Error("the stiffness matrix is singular: cannot apply the held (released) load");
            }
            x.U = held;
            kf.solveInPlace(x.U.data());
        }
        BandCholesky mf;
        if (mf.factorize(system.mass()) != 0) {
            throw Error("the mass matrix is not positive definite (a DOF without mass)");
        }
        loads.addInitialImpulses(x.V); // momentum; converted to velocity here
        mf.solveInPlace(x.V.data());
        loads.force(0.0, x.F);
        system.internalForce(x.U, x.V, slack.offset(), x.work, x.rhs);
        for (std::size_t i = 0; i < x.R.size(); ++i) {
            x.R[i] = x.F[i] - x.rhs[i];
        }
        contact.addContactForces(x.R);
        x.A = x.R;
        mf.solveInPlace(x.A.data());
        system.mass().multiply(x.A.data(), x.P.data());
    }

    // An element-wise pass over [0, n) on the threads `choice` picks (large models only).
    template <class Pass> void onOneOrTwo(ThreadChoice& choice, std::size_t n, Pass&& pass) {
        if (!largeModel) {
            pass(std::size_t{0}, n);
            return;
        }
        choice.run([&](bool two) { forHalves(two, n, pass); });
    }

    // The raw views of the fused passes; a is the trial acceleration (solved in place).
    PassVectors passVectors(std::vector<double>& a) {
        return {x.Uprev.data(), x.Vprev.data(), x.Aprev.data(),      x.F.data(),
                system.damping().data(), slack.offset().data(), x.R.data(), x.P.data(),
                x.Uhat.data(), x.Vhat.data(), x.work.data(),      a.data()};
    }

    // F(n+1), the predictors U^, V^, the argument of K and the load part of the trial right-hand
    // side into a, in one pass (the previous layer moves to *prev without copies; U, V, A are
    // rewritten in full by the step); then the contact points at the end of the step.
    void predict(double tNext, std::vector<double>& a) {
        std::swap(x.Uprev, x.U);
        std::swap(x.Vprev, x.V);
        std::swap(x.Aprev, x.A);
        {
            PhaseClock clock(times.rightHandSide);
            if (!loads.none()) { // else F stays the zeros written at t = 0
                loads.force(tNext, x.F);
            }
            const PassVectors pv = passVectors(a);
            const double betaR = system.rayleighStiffness();
            onOneOrTwo(predictThreads, x.U.size(), [&](std::size_t begin, std::size_t end) {
                if (integrator.generalizedAlpha()) {
                    predictPass<true>(integrator, betaR, end - begin, shifted(pv, begin));
                } else {
                    predictPass<false>(integrator, betaR, end - begin, shifted(pv, begin));
                }
            });
        }
        PhaseClock clock(times.contact);
        contact.beginStep(tNext);
    }

    // The contact-free trial: a = S^-1 [(1 - alpha_f)(F - C v^ - g - K (u^ + beta_R v^)
    // - alpha_R M v^) + alpha_f R - alpha_m P], then the contact forces added to it. The load
    // part is in a already for the first solve of a step (predict); later solves recompute it.
    void solveTrial(std::vector<double>& a, bool loadReady) {
        {
            PhaseClock clock(times.rightHandSide);
            if (!loadReady) {
                const PassVectors pv = passVectors(a);
                onOneOrTwo(loadThreads, a.size(), [&](std::size_t begin, std::size_t end) {
                    if (integrator.generalizedAlpha()) {
                        loadPass<true>(integrator, end - begin, shifted(pv, begin));
                    } else {
                        loadPass<false>(integrator, end - begin, shifted(pv, begin));
                    }
                });
            }
            const double af = 1 - integrator.coefficients().alphaF;
            const double alphaR = system.rayleighMass();
            auto product = [&](bool twoThreads) {
                if (alphaR != 0.0) {
                    system.stiffness().multiplyAddPair(-af, x.work.data(), -af * alphaR, system.mass(),
                                                       x.Vhat.data(), a.data(), twoThreads);
                } else {
                    system.stiffness().multiplyAdd(-af, x.work.data(), a.data(), twoThreads);
                }
            };
            if (largeModel) {
                productThreads.run(product);
            } else {
                product(false);
            }
        }
        {
            PhaseClock clock(times.solve);
            effective.solveInPlace(a.data());
        }
        if (!contact.empty()) {
            PhaseClock clock(times.contact);
            contact.solve(x.Uhat, a, effective);
        }
    }

    // After a solve: true when dropper states changed and the step is to be solved again.
    bool resolveForDroppers(int solve) {
        PhaseClock clock(times.droppers);
        const std::vector<int> changed = slack.settle(x.U, layer);
        if (changed.empty()) {
            return false;
        }
        const double cK = integrator.stiffnessFactor(system.rayleighStiffness());
        for (int i : changed) {
            // Taut -> slack removes the dropper's stiffness from K and S, slack -> taut adds it.
            const double sign = slack.slack(i) ? -1.0 : 1.0;
            const DropperLink& d = slack.link(i);
            system.addDropperStiffness(d, sign);
            effective.addLinkBlock(system.dofs(), d.node1, d.node2, d.block, sign * cK);
        }
        const auto [lowest, highest] = slack.dofRange(changed);
        effective.factorize(lowest, highest);
        if (solve >= slack.maxSolves()) {
            // The step keeps the last solve; the new states act from the next step on
            // (max_slack_iterations = 1: every change one step late, docs/theory.md).
            slack.markUnsettled();
            return false;
        }
        return true;
    }

    void step() {
        const double tNext = (layer + 1) * dt();
        std::vector<double>& a = x.A; // solved in place
        predict(tNext, a);
        for (int solve = 1;; ++solve) {
            solveTrial(a, solve == 1);
            {
                PhaseClock clock(times.rightHandSide);
                bool bounded[2] = {true, true}; // per half
                onOneOrTwo(correctThreads, a.size(), [&](std::size_t begin, std::size_t end) {
                    bounded[begin == 0 ? 0 : 1] =
                        correctPass(integrator, end - begin, x.Uhat.data() + begin, x.Vhat.data() + begin,
                                    a.data() + begin, x.U.data() + begin, x.V.data() + begin);
                });
                displacementsBounded = bounded[0] && bounded[1];
            }
            if (!slack.enabled() || !resolveForDroppers(solve)) {
                break;
            }
        }
        if (integrator.generalizedAlpha()) {
            // New layer: P = M A, and F from the balance equation itself (Newmark needs neither).
            PhaseClock clock(times.rightHandSide);
            system.mass().multiply(a.data(), x.rhs.data());
            integrator.advanceBalance(x.rhs, x.R, x.P);
        }
        ++layer;
        {
            PhaseClock clock(times.contact);
            contact.commit();
        }
        {
            PhaseClock clock(times.output);
            history.record(time(), x.U, contact);
            contact.state(pantographState);
            stateCheck.check(time(), x.U, displacementsBounded, pantographState);
        }
        slack.endStep();
    }
};

TransientSolver::TransientSolver(const Model& model, const Mesh& mesh, const StaticResult& statics,
                                 LinearSolverKind solver, const std::vector<ElasticityCurve>* elasticity) {
    const auto start = std::chrono::steady_clock::now();
    m_impl = std::make_unique<Impl>(model, mesh, statics, solver, elasticity);
    m_impl->times.assembly += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

TransientSolver::~TransientSolver() = default;

void TransientSolver::setLinearSolver(LinearSolverKind kind) { m_impl->effective.setKind(kind); }
LinearSolverKind TransientSolver::linearSolver() const { return m_impl->effective.kind(); }
const PhaseTimes& TransientSolver::phaseTimes() const { return m_impl->times; }
int TransientSolver::dofCount() const { return m_impl->system.size(); }
int TransientSolver::bandwidth() const { return m_impl->system.dofs().bandwidth; }
double TransientSolver::timeStep() const { return m_impl->dt(); }
std::int64_t TransientSolver::stepCount() const { return m_impl->steps; }
double TransientSolver::time() const { return m_impl->time(); }
void TransientSolver::step() { m_impl->step(); }
const std::vector<double>& TransientSolver::displacement() const { return m_impl->x.U; }
const DofMap& TransientSolver::dofs() const { return m_impl->system.dofs(); }
const BandMatrix& TransientSolver::massMatrix() const { return m_impl->system.mass(); }
const BandMatrix& TransientSolver::stiffnessMatrix() const { return m_impl->system.stiffness(); }
const std::vector<double>& TransientSolver::dampingDiagonal() const { return m_impl->system.damping(); }
int TransientSolver::slackDropperCount() const { return m_impl->slack.slackCount(); }

std::vector<double> TransientSolver::dropperForces() const {
    const DropperSlack& slack = m_impl->slack;
    std::vector<double> f;
    f.reserve(slack.slackStates().size());
    for (std::size_t i = 0; i < slack.slackStates().size(); ++i) {
        const int k = static_cast<int>(i);
        f.push_back(slack.slack(k) ? 0.0 : slack.force(k, m_impl->x.U));
    }
    return f;
}

double TransientSolver::verticalDisplacement(int wire, double x) const {
    return wirePoint(m_impl->mesh, m_impl->system.dofs(), wire, x).value(m_impl->x.U);
}

double TransientSolver::verticalVelocity(int wire, double x) const {
    return wirePoint(m_impl->mesh, m_impl->system.dofs(), wire, x).value(m_impl->x.V);
}

DynamicResult TransientSolver::run(ProgressObserver* observer, std::stop_token stop) {
    const FlushDenormals flush; // the quiet parts of the line underflow (util/FlushDenormals.h)
    Impl& s = *m_impl;
    const auto t0 = std::chrono::steady_clock::now();
    DynamicResult result;
    result.dofs = s.system.size();
    result.bandwidth = s.system.dofs().bandwidth;
    result.massBandwidth = s.system.mass().superDiagonals();
    result.productBytes = static_cast<double>(s.system.stiffness().productBytes() + s.system.mass().productBytes());
    result.timeStep = s.dt();
    result.integrator = s.model.dynamics.integrator.name;
    result.coefficients = s.integrator.coefficients();

    Recorder recorder(s.model, s.mesh, s.statics, s.system.dofs(), s.dt());
    recorder.begin(s.x.current(s.slack.slackStates()));
    auto lastReport = std::chrono::steady_clock::now();
    auto lastPartial = lastReport;
    const bool partial = observer && observer->wantsPartialContact();
    std::size_t partialFrom = 0; // first layer not yet offered
    for (std::int64_t k = 0; k < s.steps; ++k) {
        if (stop.stop_requested()) {
            throw Cancelled();
        }
        const double tPrev = s.time();
        s.step();
        PhaseClock clock(s.times.output);
        recorder.afterStep(s.x.view(tPrev, s.time(), s.slack.slackStates()));
        if (observer) {
            const auto now = std::chrono::steady_clock::now();
            const bool last = k + 1 == s.steps;
            if (now - lastReport > std::chrono::milliseconds(100) || last) {
                lastReport = now;
                observer->progress("dynamics", static_cast<double>(k + 1) / static_cast<double>(s.steps), s.time());
            }
            // display rate: copies only the layers since the last call
            if (partial && (now - lastPartial > std::chrono::milliseconds(50) || last)) {
                lastPartial = now;
                ProgressObserver::PartialContact out;
                s.history.copyContact(partialFrom, s.dt(), s.contact, out);
                partialFrom = s.history.layers();
                observer->partialContact(out);
            }
        }
    }
    s.history.finish(result, s.contact);
    recorder.finish(result);
    result.dropperClearance = s.stateCheck.clearance();
    result.steps = s.steps;
    result.simulated = static_cast<double>(s.steps) * s.dt();
    result.factorizations = s.effective.factorizations();
    result.solves = s.effective.solves();
    result.parallelSolves = s.effective.parallelSolves();
    result.dropperStateChanges = s.slack.stateChanges();
    result.unsettledSteps = s.slack.unsettledSteps();
    result.heldSlack = s.slack.heldSlack();
    result.maxSlackDroppers = s.slack.maxSlack();
    result.phases = s.times;
    result.linearSolver = s.effective.kind() == LinearSolverKind::Band ? "band" : "sparse-ldlt";
    result.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return result;
}

} // namespace catenary
