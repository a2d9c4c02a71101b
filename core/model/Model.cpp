#include "model/Model.h"

namespace catenary {

IntegratorSpec newmarkIntegrator(double beta, double gamma) {
    IntegratorSpec spec;
    spec.name = "newmark";
    spec.alphaM = 0.0;
    spec.alphaF = 0.0;
    spec.beta = beta;
    spec.gamma = gamma;
    return spec;
}

IntegratorSpec generalizedAlphaIntegrator(double rhoInf) {
    // Chung-Hulbert parameters in the form of the seed's eq. 8 (corrected, see docs/theory.md).
    IntegratorSpec spec;
    spec.name = "generalized-alpha";
    spec.rhoInf = rhoInf;
    spec.alphaM = (2.0 * rhoInf - 1.0) / (rhoInf + 1.0);
    spec.alphaF = rhoInf / (rhoInf + 1.0);
    spec.gamma = 0.5 + spec.alphaF - spec.alphaM;
    spec.beta = 0.25 * (spec.gamma + 0.5) * (spec.gamma + 0.5);
    return spec;
}

std::optional<IntegratorSpec> namedIntegrator(const std::string& name) {
    std::optional<IntegratorSpec> spec;
    if (name == "trapezoidal") {
        spec = newmarkIntegrator(0.25, 0.5);
    } else if (name == "newmark-0.3025-0.6" || name == "newmark-dissipative") {
        spec = newmarkIntegrator(0.3025, 0.6);
    } else if (name == "generalized-alpha-0.1") {
        spec = generalizedAlphaIntegrator(0.1);
    }
    if (spec) {
        spec->name = name;
    }
    return spec;
}

const char* toString(WireRole role) {
    switch (role) {
    case WireRole::Messenger: return "messenger";
    case WireRole::Contact: return "contact";
    case WireRole::Stitch: return "stitch";
    case WireRole::Auxiliary: return "auxiliary";
    }
    return "?";
}

const char* toString(SupportKind kind) {
    switch (kind) {
    case SupportKind::Fixed: return "fixed";
    case SupportKind::Spring: return "spring";
    case SupportKind::Truss: return "truss";
    }
    return "?";
}

const char* toString(LoadKind kind) {
    switch (kind) {
    case LoadKind::StaticPoint: return "static-point";
    case LoadKind::Released: return "released";
    case LoadKind::Impulse: return "impulse";
    case LoadKind::Moving: return "moving";
    }
    return "?";
}

} // namespace catenary
