#include "run/Warnings.h"

#include "dynamics/StateCheck.h"
#include "io/ModelError.h"
#include "io/RunBounds.h"
#include "run/Job.h"
#include "util/Units.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

namespace catenary {

namespace {

std::string number(double v, const char* format = "%.4g") {
    char buf[48];
    std::snprintf(buf, sizeof buf, format, v);
    return buf;
}

std::string sectionKey(std::size_t s) {
    return "/sections/" + std::to_string(s);
}

// x range of the section's wires (m).
std::pair<double, double> sectionExtent(const SectionSpec& s) {
    return {s.start, s.start + std::accumulate(s.spanLengths.begin(), s.spanLengths.end(), 0.0)};
}

bool hasContactWire(const SectionSpec& s) {
    return std::any_of(s.wires.begin(), s.wires.end(),
                       [](const WireSpec& w) { return w.role == WireRole::Contact; });
}

// The train against the wave speed of every wire, and moving loads against that of their wire.
void speedWarnings(const Model& model, std::vector<RunWarning>& out) {
    const double v = model.train.speed;               // m/s
    std::vector<std::pair<std::string, double>> seen; // a wire repeated in every section: one warning
    for (std::size_t s = 0; s < model.sections.size(); ++s) {
        const SectionSpec& section = model.sections[s];
        for (std::size_t w = 0; w < section.wires.size(); ++w) {
            const WireSpec& wire = section.wires[w];
            if (!(wire.tension > 0.0) || !(wire.massPerLength > 0.0)) {
                continue;
            }
            const double c = std::sqrt(wire.tension / wire.massPerLength); // m/s
            if (std::find(seen.begin(), seen.end(), std::make_pair(wire.name, c)) != seen.end()) {
                continue;
            }
            seen.emplace_back(wire.name, c);
            const std::string wave = "the wave speed sqrt(T/m) = " + number(kmPerHourFromMetresPerSecond(c), "%.0f") +
                                     " km/h of wire " + wire.name + " (section " + section.name + ")";
            const bool contact = wire.role == WireRole::Contact;
            if (!model.train.pantographs.empty() && v >= c) {
                out.push_back({"/train/speed_km_h",
                               "the train speed " + number(kmPerHourFromMetresPerSecond(v), "%.0f") + " km/h exceeds " + wave +
                                   ": the pantograph outruns the waves it excites, a regime the model is not "
                                   "validated for (EN 50119 allows 70 % of the contact wire's wave speed)"});
            } else if (!model.train.pantographs.empty() && contact && v > kWaveSpeedFraction * c) {
                out.push_back({"/train/speed_km_h",
                               "the train speed " + number(kmPerHourFromMetresPerSecond(v), "%.0f") + " km/h is " +
                                   number(100.0 * v / c, "%.0f") + " % of " + wave +
                                   ", above the 70 % EN 50119 allows: expect large uplift and contact loss"});
            }
            for (std::size_t i = 0; i < model.loads.size(); ++i) {
                const LoadSpec& l = model.loads[i];
                if (l.kind == LoadKind::Moving && l.wire == wire.name && l.speed >= c) {
                    out.push_back({"/loads/" + std::to_string(i) + "/speed_m_per_s",
                                   "the moving load's speed " + number(l.speed) + " m/s exceeds " + wave});
                }
            }
        }
    }
}

void rangeWarning(std::vector<RunWarning>& out, const std::string& key, const std::string& what, double value,
                  double low, double high, const char* unit) {
    if (value >= low && value <= high) {
        return;
    }
    out.push_back({key, what + " " + number(value) + " " + unit + " is outside the plausible range " +
                            number(low) + "-" + number(high) + " " + unit +
                            " of real lines and pantographs; check the value and "
                            "its unit"});
}

void plausibilityWarnings(const Model& model, bool dynamics, std::vector<RunWarning>& out) {
    for (std::size_t s = 0; s < model.sections.size(); ++s) {
        for (std::size_t w = 0; w < model.sections[s].wires.size(); ++w) {
            const WireSpec& wire = model.sections[s].wires[w];
            rangeWarning(out, sectionKey(s) + "/wires/" + std::to_string(w) + "/mass_kg_per_m",
                         "the mass per length of wire " + wire.name, wire.massPerLength,
                         kWireMassMin_kg_per_m, kWireMassMax_kg_per_m, "kg/m");
        }
    }
    if (!dynamics) {
        return;
    }
    for (std::size_t i = 0; i < model.pantographModels.size(); ++i) {
        const PantographModel& p = model.pantographModels[i];
        const bool used = std::any_of(model.train.pantographs.begin(), model.train.pantographs.end(),
                                      [&](const PantographSpec& ps) { return ps.model == p.name; });
        if (!used) {
            continue;
        }
        const std::string key = "/pantograph_models/" + std::to_string(i);
        rangeWarning(out, key + "/static_force_N", "the static force of pantograph model " + p.name,
                     p.staticForce, kStaticForceMin_N, kStaticForceMax_N, "N");
        rangeWarning(out, key + "/contact_stiffness_N_per_m",
                     "the contact stiffness of pantograph model " + p.name, p.contactStiffness,
                     kContactStiffnessMin_N_per_m, kContactStiffnessMax_N_per_m, "N/m");
        for (std::size_t k = 0; k < p.stages.size(); ++k) {
            rangeWarning(out, key + "/stages/" + std::to_string(k) + "/mass_kg",
                         "the mass of stage " + std::to_string(k) + " of pantograph model " + p.name,
                         p.stages[k].mass, kStageMassMin_kg, kStageMassMax_kg, "kg");
        }
    }
}

// A surveyed height profile that lies entirely off the contact wires changes nothing: most often
// its x is a chainage and not the model's position along the line.
void surveyWarnings(const Model& model, std::vector<RunWarning>& out) {
    if (!model.geometryDeviations) {
        return;
    }
    const std::vector<HeightProfilePoint>& profile = model.geometryDeviations->contactHeightProfile;
    if (profile.size() < 2) {
        return;
    }
    const double a = profile.front().x, b = profile.back().x; // m, increasing
    double lo = 0.0, hi = 0.0;
    bool any = false;
    for (const SectionSpec& s : model.sections) {
        if (!hasContactWire(s)) {
            continue;
        }
        const auto [s0, s1] = sectionExtent(s);
        if (b >= s0 && a <= s1) {
            return; // it reaches a contact wire
        }
        lo = any ? std::min(lo, s0) : s0;
        hi = any ? std::max(hi, s1) : s1;
        any = true;
    }
    if (any) {
        out.push_back({"/geometry_deviations",
                       "the surveyed contact-wire height profile lies at x = " + number(a, "%.10g") + ".." +
                           number(b, "%.10g") + " m, entirely off the contact wires at x = " + number(lo, "%.10g") +
                           ".." + number(hi, "%.10g") +
                           " m: it changes no height. Its x is the position along the model's line (the "
                           "origin of the sections' start_m), not a chainage"});
    }
}

// The messenger's mid-span sag in a span of `length` m of section `s` (m): the weight of all the
// section's wires hangs from it; 0 without a messenger.
double messengerSag(const Model& model, const SectionSpec& s, double length) {
    const WireSpec* messenger = nullptr;
    double weight = 0.0; // N/m
    for (const WireSpec& w : s.wires) {
        weight += w.massPerLength * model.gravity;
        if (w.role == WireRole::Messenger) {
            messenger = &w;
        }
    }
    if (messenger == nullptr || !(messenger->tension > 0.0) || s.droppers.empty()) {
        return 0.0;
    }
    return weight * length * length / (8.0 * messenger->tension);
}

// The room the messenger has to sag in at mid-span (m): the encumbrance plus the contact wire's presag.
double sagRoom(const SectionSpec& s) {
    double presag = 0.0;
    for (const WireSpec& w : s.wires) {
        if (w.role == WireRole::Contact) {
            presag = std::max(presag, w.presag);
        }
    }
    return s.encumbrance + presag;
}

// Pantographs at one position, and stages held by no spring.
void pantographWarnings(const Model& model, std::vector<RunWarning>& out) {
    const std::vector<PantographSpec>& ps = model.train.pantographs;
    for (std::size_t j = 1; j < ps.size(); ++j) {
        for (std::size_t i = 0; i < j; ++i) {
            if (std::abs(ps[j].offset - ps[i].offset) < kCoincidentPantographs_m) {
                out.push_back({"/train/pantographs/" + std::to_string(j) + "/offset_m",
                               "pantographs '" + ps[i].name + "' and '" + ps[j].name + "' are at the same position (" +
                                   "offset_m " + number(ps[i].offset) + " and " + number(ps[j].offset) +
                                   "): both press on one point of the contact wire, which then carries the sum "
                                   "of their forces; give each its own offset_m"});
                break;
            }
        }
    }
    for (std::size_t i = 0; i < model.pantographModels.size(); ++i) {
        const PantographModel& p = model.pantographModels[i];
        const bool used = std::any_of(ps.begin(), ps.end(), [&](const PantographSpec& s) { return s.model == p.name; });
        for (std::size_t k = 0; used && k < p.stages.size(); ++k) {
            if (!(p.stages[k].stiffness > 0.0)) {
                const bool last = k + 1 == p.stages.size();
                out.push_back({"/pantograph_models/" + std::to_string(i) + "/stages/" + std::to_string(k) +
                                   "/stiffness_N_per_m",
                               "stage " + std::to_string(k) + " of pantograph model " + p.name +
                                   " has no spring (0 N/m) to the " + (last ? "roof" : "stage below") +
                                   ": only damping and friction hold it, so it has no position of rest and "
                                   "drifts under any force; give it a stiffness"});
            }
        }
    }
}

// The analysis section against the pantographs' paths: statistics over the part travelled only.
void analysisCoverWarnings(const Model& model, std::vector<RunWarning>& out) {
    const AnalysisSpec& a = model.analysis;
    if (!a.from && !a.to) {
        return;
    }
    for (const PantographSpec& p : model.train.pantographs) {
        const double x0 = model.train.start + p.offset; // m at t = 0
        const double x1 = x0 + model.train.speed * model.dynamics.duration;
        const double lo = std::min(x0, x1), hi = std::max(x0, x1);
        const double from = a.from.value_or(lo), to = a.to.value_or(hi);
        const double coveredFrom = std::max(from, lo), coveredTo = std::min(to, hi);
        const double tolerance = 1e-6 * std::max(1.0, to - from);
        if (!(coveredTo > coveredFrom) || (coveredFrom <= from + tolerance && coveredTo >= to - tolerance)) {
            continue; // not covered at all: checkAnalysisSection refuses the run
        }
        std::string fix = "move analysis.from_m or train.start_m";
        const char* key = "/analysis/from_m";
        if (coveredTo < to - tolerance) {
            key = "/analysis/to_m";
            fix = model.train.speed > 0.0
                      ? "a run of dynamics.duration_s = " + number((to - x0) / model.train.speed) + " s reaches " +
                            number(to) + " m, or shorten analysis.to_m"
                      : "shorten analysis.to_m";
        }
        out.push_back({key, "the analysis section " + number(from) + ".." + number(to) + " m is travelled only over " +
                                number(coveredFrom) + ".." + number(coveredTo) + " m by pantograph '" + p.name +
                                "' (its path in the run): its statistics are over " + number(coveredFrom) + ".." +
                                number(coveredTo) + " m; " + fix});
    }
}

// Pantograph path during the run and the parts of it under no contact wire (m).
struct PathCover {
    double from = 0.0, to = 0.0; // m, travelled
    double covered = 0.0;        // m of it under a contact wire
};

PathCover pathCover(const Model& model, const PantographSpec& p) {
    PathCover c;
    c.from = model.train.start + p.offset;
    c.to = c.from + model.train.speed * model.dynamics.duration;
    std::vector<std::pair<double, double>> extents;
    for (const SectionSpec& s : model.sections) {
        if (hasContactWire(s)) {
            extents.push_back(sectionExtent(s));
        }
    }
    std::sort(extents.begin(), extents.end());
    double reached = c.from; // union of the extents clipped to the path
    for (const auto& [a, b] : extents) {
        const double lo = std::max(a, reached), hi = std::min(b, c.to);
        if (hi > lo) {
            c.covered += hi - lo;
            reached = hi;
        }
    }
    return c;
}

void pathWarnings(const Model& model, std::vector<RunWarning>& out) {
    for (std::size_t i = 0; i < model.train.pantographs.size(); ++i) {
        const PantographSpec& p = model.train.pantographs[i];
        const PathCover c = pathCover(model, p);
        const double travelled = c.to - c.from;
        if (travelled > 0.0 && c.covered > 0.0 && c.covered < travelled - 1e-9) {
            out.push_back({"/train/start_m", "pantograph '" + p.name + "' is under no contact wire for " +
                                                 number(travelled - c.covered) + " m of its path " +
                                                 number(c.from) + ".." + number(c.to) +
                                                 " m: no contact there"});
        }
    }
}

} // namespace

std::vector<RunWarning> spanWarnings(const Model& model) {
    std::vector<RunWarning> out;
    for (std::size_t s = 0; s < model.sections.size(); ++s) {
        const SectionSpec& section = model.sections[s];
        std::vector<double> seen; // one warning per distinct length
        for (std::size_t i = 0; i < section.spanLengths.size(); ++i) {
            const double length = section.spanLengths[i];
            if (std::find(seen.begin(), seen.end(), length) != seen.end()) {
                continue;
            }
            seen.push_back(length);
            const long count = std::count(section.spanLengths.begin(), section.spanLengths.end(), length);
            const std::string which = "span " + number(length) + " m (" +
                                      (count == 1 ? "span " + std::to_string(i + 1)
                                                  : std::to_string(count) + " spans") +
                                      " of section " + section.name + ")";
            const double sag = messengerSag(model, section, length), room = sagRoom(section);
            if (sag > room) {
                out.push_back({sectionKey(s) + "/spans",
                               which + ": the messenger would sag " + number(sag, "%.2g") +
                                   " m under the weight of the wires, the encumbrance is " + number(section.encumbrance) +
                                   (room > section.encumbrance
                                        ? " m (" + number(room) + " m with the contact wire's presag)"
                                        : std::string(" m")) +
                                   ": the droppers at mid-span would need a length below zero, so the "
                                   "form-finding cannot hold the contact wire; shorten the span or raise the "
                                   "messenger tension or the encumbrance"});
            } else if (length < kSpanLengthMin_m || length > kSpanLengthMax_m) {
                out.push_back({sectionKey(s) + "/spans",
                               which + " is outside the plausible span lengths " + number(kSpanLengthMin_m) + "-" +
                                   number(kSpanLengthMax_m) + " m of real lines; check the value and its unit"});
            }
        }
    }
    return out;
}

void checkTrainOnLine(const Model& model) {
    const auto standsOnLine = [&](double x) { // a train at rest
        return std::any_of(model.sections.begin(), model.sections.end(), [&](const SectionSpec& s) {
            const auto [a, b] = sectionExtent(s);
            return hasContactWire(s) && x >= a && x <= b;
        });
    };
    for (const PantographSpec& p : model.train.pantographs) {
        const PathCover c = pathCover(model, p);
        const bool onLine = c.covered > 0.0 || (c.to == c.from && standsOnLine(c.from));
        if (!onLine) {
            throw ModelError("/train/start_m",
                             "pantograph '" + p.name + "' travels " + number(c.from) + ".." + number(c.to) +
                                 " m during the run and never reaches a contact "
                                 "wire: move train.start_m or the pantograph's offset_m onto the line");
        }
    }
}

std::vector<RunWarning> modelWarnings(const Model& model, bool dynamics) {
    std::vector<RunWarning> out = spanWarnings(model);
    plausibilityWarnings(model, dynamics, out);
    surveyWarnings(model, out);
    if (!dynamics || !model.dynamics.enabled) {
        return out;
    }
    speedWarnings(model, out);
    pathWarnings(model, out);
    pantographWarnings(model, out);
    analysisCoverWarnings(model, out);
    if (model.discretization.accuracy && model.train.pantographs.size() > 1) {
        // The errors of the waves between the pantographs grow over their travel (docs/validation.md,
        // "Two pantographs: the trailing one"); a dissipative scheme's damping grows most.
        const double gamma = coefficientsOf(model.dynamics.integrator).gamma;
        const std::string measured =
            gamma > 0.5 + 1e-9
                ? "This integrator damps the waves between the pantographs (gamma " + number(gamma, "%.3g") +
                      " > 1/2): a trailing pantograph was 5-10 % off for a 2 % tolerance, against 2.2-3 % with the "
                      "trapezoidal rule and the consistent mass"
                : "A trailing pantograph was 2.2-3 % off for a 2 % tolerance with the consistent mass, 8.5 % with "
                  "the averaged mass";
        out.push_back({"/discretization/accuracy",
                       "the accuracy rule bounds the error of a leading pantograph, not of a trailing one. " + measured +
                           " (docs/validation.md). Check the trailing pantographs with catenary-cli converge or "
                           "run --error-estimate"});
    }
    if (model.discretization.accuracy && model.dynamics.timeStep) {
        out.push_back({"/dynamics/time_step_s", "not used: discretization.accuracy chooses the time step (" +
                                                    number(dynamicTimeStep(model), "%.4g") + " s)"});
    }
    const std::string why = conditionalStability(coefficientsOf(model.dynamics.integrator));
    if (!why.empty()) {
        out.push_back(
            {integratorKey(model), "the integrator is only conditionally stable (" + why +
                                       "): it diverges above a critical time step; the run stops if it "
                                       "does. Unconditionally stable: beta >= gamma/2, gamma >= 1/2"});
    }
    return out;
}

std::vector<RunWarning> resultWarnings(const Model& model, const JobResult& result) {
    std::vector<RunWarning> out;
    if (result.statics.unreachedDroppers > 0) {
        // Droppers only pull: a deviated height below the wire's free shape cannot be held.
        out.push_back({"/geometry_deviations",
                       std::to_string(result.statics.unreachedDroppers) +
                           " dropper(s) cannot hold the contact wire at its deviated height (below the wire's "
                           "free shape between its neighbours): cut just taut, height error up to " +
                           number(1000.0 * result.statics.maxUnreachedHeightError, "%.1f") + " mm"});
    }
    if (!result.dynamics) {
        return out;
    }
    const DynamicResult& d = *result.dynamics;
    // Uplift at the supports against the section's encumbrance: the worst support of each section.
    for (std::size_t s = 0; s < model.sections.size(); ++s) {
        const SectionSpec& section = model.sections[s];
        const SupportUplift* worst = nullptr;
        for (const SupportUplift& u : d.supportUplift) {
            if (u.section == section.name && (!worst || u.maxUplift > worst->maxUplift)) {
                worst = &u;
            }
        }
        if (worst && worst->maxUplift > kUpliftEncumbranceFraction * section.encumbrance) {
            out.push_back({sectionKey(s) + "/encumbrance_m",
                           "the uplift of wire " + worst->wire + " at the support at x = " +
                               number(worst->x) + " m reaches " + number(1000.0 * worst->maxUplift, "%.0f") +
                               " mm, more than " + number(100.0 * kUpliftEncumbranceFraction, "%.0f") +
                               " % of the encumbrance " + number(section.encumbrance) +
                               " m: outside the small displacements the linear "
                               "dynamics assume"});
        }
    }
    const DropperClearance& c = d.dropperClearance;
    if (c.minimum < 0.0) {
        std::size_t s = 0;
        for (std::size_t i = 0; i < model.sections.size(); ++i) {
            const auto [a, b] = sectionExtent(model.sections[i]);
            if (c.x >= a && c.x <= b) {
                s = i;
                break;
            }
        }
        out.push_back({sectionKey(s) + "/droppers",
                       "at t = " + number(c.time) + " s the contact wire rises " + number(-c.minimum) +
                           " m above the messenger at the dropper at x = " + number(c.x) +
                           " m (static height " + number(c.staticGap) +
                           " m): droppers compressed past their length, outside the "
                           "small displacements the linear dynamics assume"});
    }
    if (d.unsettledSteps > 0) {
        out.push_back({"/dynamics/max_slack_iterations",
                       std::to_string(d.unsettledSteps) + " of " + std::to_string(d.steps) +
                           " steps did not settle within max_slack_iterations = " +
                           std::to_string(model.dynamics.maxSlackIterations) +
                           ": their last dropper state changes took effect one step late"});
    }
    if (result.contact) {
        for (std::size_t i = 0; i < result.contact->pantographs.size(); ++i) {
            const post::PantographAnalysis& p = result.contact->pantographs[i];
            if (p.contactLossPercent > 0.0) {
                out.push_back({"/train/pantographs/" + std::to_string(i),
                               "pantograph '" + p.name + "' loses contact " +
                                   (p.contactLosses == 1 ? std::string("once")
                                                         : std::to_string(p.contactLosses) + " times") +
                                   ", " + number(p.contactLossPercent, "%.2f") +
                                   " % of the time in the analysis section " + number(p.from) + ".." +
                                   number(p.to) + " m"});
            }
        }
    }
    return out;
}

} // namespace catenary
