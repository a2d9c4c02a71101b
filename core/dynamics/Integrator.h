#pragma once
// The generalized-alpha family in the Chung-Hulbert form (docs/theory.md, "Time integration"):
//     (1 - alpha_m) M A(n+1) + alpha_m M A(n) = (1 - alpha_f) F(n+1) + alpha_f F(n)
//     U(n+1) = U^ + beta tau^2 A(n+1),   U^ = U(n) + tau V(n) + tau^2 (1/2 - beta) A(n)
//     V(n+1) = V^ + gamma tau A(n+1),    V^ = V(n) + tau (1 - gamma) A(n)
// Newmark when alpha_m = alpha_f = 0. The catenary (TransientSolver) and the pantographs
// (PantographDynamics) step with the same coefficients.

#include "model/Model.h"

#include <vector>

namespace catenary {

struct IntegratorCoefficients {
    double alphaM = 0.0, alphaF = 0.0, beta = 0.25, gamma = 0.5;
};

IntegratorCoefficients coefficientsOf(const IntegratorSpec& spec);

// Predictor and corrector of one time step tau (s) on vectors in equation order.
class GeneralizedAlpha {
public:
    GeneralizedAlpha() = default;
    GeneralizedAlpha(const IntegratorCoefficients& c, double timeStep) : m_c(c), m_dt(timeStep) {}

    const IntegratorCoefficients& coefficients() const { return m_c; }
    double timeStep() const { return m_dt; } // s
    // False for Newmark (alpha_m = alpha_f = 0), which needs no M A(n) and no F(n).
    bool generalizedAlpha() const { return m_c.alphaF != 0.0 || m_c.alphaM != 0.0; }

    // One entry of the predictors and the corrector: the vector forms below and the fused
    // loops of TransientSolver use these, so both round alike.
    double predictU(double u, double v, double a) const { return u + m_dt * v + m_dt * m_dt * (0.5 - m_c.beta) * a; }
    double predictV(double v, double a) const { return v + m_dt * (1 - m_c.gamma) * a; }
    double correctU(double uHat, double a) const { return uHat + m_c.beta * m_dt * m_dt * a; }
    double correctV(double vHat, double a) const { return vHat + m_c.gamma * m_dt * a; }

    // U^ and V^ from the layer (u, v, a).
    void predict(const std::vector<double>& u, const std::vector<double>& v, const std::vector<double>& a,
                 std::vector<double>& uHat, std::vector<double>& vHat) const;
    // U(n+1) and V(n+1) from the predictors and A(n+1).
    void correct(const std::vector<double>& uHat, const std::vector<double>& vHat, const std::vector<double>& a,
                 std::vector<double>& u, std::vector<double>& v) const;

    // Factors of M, K and C in the effective matrix S = cM M + cK K + cC C, with the Rayleigh
    // coefficients alphaR (1/s) and betaR (s) of B = alphaR M + betaR K + C.
    double massFactor(double alphaR) const { return (1 - m_c.alphaM) + (1 - m_c.alphaF) * m_c.gamma * m_dt * alphaR; }
    double stiffnessFactor(double betaR) const {
        return (1 - m_c.alphaF) * (m_c.gamma * m_dt * betaR + m_c.beta * m_dt * m_dt);
    }
    double dampingFactor() const { return (1 - m_c.alphaF) * m_c.gamma * m_dt; }

    // The weighted balance (1 - alpha_f) F(n+1) + alpha_f R(n) - alpha_m P(n) without the
    // stiffness and Rayleigh-mass products, which the caller adds: f is the force of the step
    // (external minus damping and slack offsets) at n+1, r = F(n), p = M A(n).
    double weightedForce(double f, double r, double p) const {
        return (1 - m_c.alphaF) * f + m_c.alphaF * r - m_c.alphaM * p;
    }
    // New layer of generalized-alpha: F(n+1) from the balance equation itself, given
    // pNew = M A(n+1); r and p then hold F(n+1) and M A(n+1).
    void advanceBalance(const std::vector<double>& pNew, std::vector<double>& r, std::vector<double>& p) const;

private:
    IntegratorCoefficients m_c;
    double m_dt = 0.0; // s
};

} // namespace catenary
