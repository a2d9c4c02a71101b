#pragma once
// The seed paper's model problems 1-3 (section 3) run with the finite element solver and
// compared with the closed-form solutions: mid-span histories and wave shapes, with error norms.
// Used by the verification tests, the accuracy table in docs/verification.md and the GUI's
// integrator-comparison page.

#include "model/Model.h"

#include <vector>

namespace catenary::analytic {

struct StudySettings {
    int problem = 1;                     // 1 released force, 2 impulse, 3 moving force
    IntegratorSpec integrator;
    DampingModel damping = DampingModel::Viscous; // Viscous (2D/m of the wire) or Rayleigh
    double rayleighAlpha = 1.25e-2;      // 1/s, EN 50318 (seed eq. 5, corrected)
    double rayleighBeta = 1e-4;          // s
    double elementLength = 0.25;         // m
    double timeStep = 1e-3;              // s
    double duration = 0.0;               // s; 0 = the base model's duration
};

struct StudyResult {
    std::vector<double> times;           // s
    std::vector<double> displacement;    // m, FE mid-span
    std::vector<double> velocity;        // m/s, FE mid-span
    std::vector<double> exactDisplacement;
    std::vector<double> exactVelocity;
    double shapeTime = 0.0;              // s: 0.1 (problem 2), L / 2V (problem 3), none (problem 1)
    std::vector<double> shapeX;          // m
    std::vector<double> shape;           // m, FE wave shape at shapeTime
    std::vector<double> exactShape;
    double displacementError = 0.0;      // relative L2 error of the mid-span displacement history
    double velocityError = 0.0;          // relative L2 error of the mid-span velocity history
    double shapeError = 0.0;             // relative L2 error of the wave shape (problems 2, 3)
    double velocityRmsError = 0.0;       // m/s, RMS of the velocity error; for problem 2 only away from
                                         // the wave passages (the exact velocity is a pulse train there)
    int dofs = 0;
    int steps = 0;
    double wallSeconds = 0.0;
};

// `base` is the model-problem sample (samples/model-problem-N.json): one wire, the load of the
// problem and a probe at mid-span; the settings override integrator, damping and discretization.
StudyResult runModelProblem(const Model& base, const StudySettings& settings);

// sqrt(sum (a - b)^2 / sum b^2)
double relativeL2(const std::vector<double>& a, const std::vector<double>& b);
// sqrt(sum (a - b)^2 / n)
double rmsDifference(const std::vector<double>& a, const std::vector<double>& b);

} // namespace catenary::analytic
