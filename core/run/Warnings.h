#pragma once
// Warnings about input the model accepts but that lies outside its range of validity, and about
// results that leave the small-displacement range of the linear dynamics (docs/theory.md,
// "Range of validity"). The same functions serve the command line, summary.json, the desktop
// application's problems list and its report.

#include "model/Model.h"

#include <string>
#include <vector>

namespace catenary {

struct JobResult;

struct RunWarning {
    std::string key;     // JSON pointer of the model field concerned ("/train/speed_km_h")
    std::string message; // one line: what, how much, against which limit, and why it matters
};

// Speed of a train against the wave speed of a contact wire: EN 50119 limits the line speed to
// 70 % of the wave speed sqrt(T/m) of the contact wire.
constexpr double kWaveSpeedFraction = 0.70;
// Uplift of the contact wire at a support above this fraction of the section's encumbrance
// leaves the small-displacement range of the linear dynamics (tensions and dropper geometry of
// the static state). Typical uplifts are 5-10 % of it. Chosen once.
constexpr double kUpliftEncumbranceFraction = 0.25;

// Plausible ranges of inputs (outside: a warning, not a refusal). Chosen once, wide around the
// values of EN 50318 and EN 50367 so that real studies stay inside.
constexpr double kStaticForceMin_N = 20.0; // EN 50367 static forces: 40-140 N
constexpr double kStaticForceMax_N = 400.0;
constexpr double kContactStiffnessMin_N_per_m = 5e3; // a tenth of EN 50318's 50 000 N/m
constexpr double kContactStiffnessMax_N_per_m = 5e6; // a hundred times it
constexpr double kStageMassMin_kg = 0.5;             // pantograph heads 5-10 kg, frames 5-20 kg
constexpr double kStageMassMax_kg = 200.0;
constexpr double kWireMassMin_kg_per_m = 0.05; // contact wires and messengers 0.3-1.5 kg/m
constexpr double kWireMassMax_kg_per_m = 10.0;

// Spans outside this range of lengths are implausible for an overhead line (m); a catenary's
// span is also too long when its messenger would sag below the contact wire (spanWarnings).
constexpr double kSpanLengthMin_m = 10.0; // the shortest spans of overlaps and tramways: 15-25 m
constexpr double kSpanLengthMax_m = 100.0; // main lines: 45-80 m
// Pantographs closer than this (m) press on the same point of the contact wire.
constexpr double kCoincidentPantographs_m = 0.1;

// The spans of each section against the plausible lengths and, in a catenary, the messenger's
// sag under the weight of the wires q L^2 / (8 T) against the room the encumbrance gives it: a
// longer span cannot be form-found. Part of modelWarnings; also named when the statics fail.
std::vector<RunWarning> spanWarnings(const Model& model);

// Before a run, from the model alone (the desktop application shows them while editing).
// `dynamics` false: only those that concern the static analysis.
std::vector<RunWarning> modelWarnings(const Model& model, bool dynamics = true);

// After a run, from its results: uplift, droppers compressed past their length, contact loss,
// dropper steps that did not settle.
std::vector<RunWarning> resultWarnings(const Model& model, const JobResult& result);

// Throws ModelError (/train/start_m) when a pantograph of a dynamic run never reaches a contact
// wire during the run: its contact force would be zero throughout, which is no result.
void checkTrainOnLine(const Model& model);

} // namespace catenary
