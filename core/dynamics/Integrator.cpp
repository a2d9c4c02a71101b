#include "dynamics/Integrator.h"

namespace catenary {

IntegratorCoefficients coefficientsOf(const IntegratorSpec& spec) {
    return {spec.alphaM, spec.alphaF, spec.beta, spec.gamma};
}

void GeneralizedAlpha::predict(const std::vector<double>& u, const std::vector<double>& v,
                               const std::vector<double>& a, std::vector<double>& uHat,
                               std::vector<double>& vHat) const {
    for (std::size_t i = 0; i < u.size(); ++i) {
        uHat[i] = predictU(u[i], v[i], a[i]);
        vHat[i] = predictV(v[i], a[i]);
    }
}

void GeneralizedAlpha::correct(const std::vector<double>& uHat, const std::vector<double>& vHat,
                               const std::vector<double>& a, std::vector<double>& u,
                               std::vector<double>& v) const {
    for (std::size_t i = 0; i < u.size(); ++i) {
        u[i] = correctU(uHat[i], a[i]);
        v[i] = correctV(vHat[i], a[i]);
    }
}

void GeneralizedAlpha::advanceBalance(const std::vector<double>& pNew, std::vector<double>& r,
                                      std::vector<double>& p) const {
    // (1 - alpha_m) P(n+1) + alpha_m P(n) = (1 - alpha_f) F(n+1) + alpha_f F(n), solved for F(n+1).
    for (std::size_t i = 0; i < r.size(); ++i) {
        r[i] = ((1 - m_c.alphaM) * pNew[i] + m_c.alphaM * p[i] - m_c.alphaF * r[i]) / (1 - m_c.alphaF);
        p[i] = pNew[i];
    }
}

} // namespace catenary
