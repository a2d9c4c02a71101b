#include "post/ContactAnalysis.h"

#include "io/ModelError.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace catenary::post {

namespace {

std::string shortNumber(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

// Value of a step-rate signal (layer j at j dt) at time t, linearly interpolated.
double at(const std::vector<double>& v, double dt, double t) {
    const double s = t / dt;
    const auto j = static_cast<std::size_t>(std::floor(s));
    if (j + 1 >= v.size()) {
        return v.back();
    }
    const double f = s - static_cast<double>(j);
    return (1 - f) * v[j] + f * v[j + 1];
}

// Mean of a step-rate signal over [t - h, t + h] (trapezoidal over the layers inside).
double meanAround(const std::vector<double>& v, double dt, double t, double h) {
    const double a = std::max(0.0, t - h), b = std::min(dt * static_cast<double>(v.size() - 1), t + h);
    if (b <= a) {
        return at(v, dt, t);
    }
    const int n = std::max(2, static_cast<int>(std::ceil((b - a) / dt)) + 1);
    double sum = 0.0;
    for (int i = 0; i < n; ++i) {
        const double ti = a + (b - a) * i / (n - 1);
        sum += (i == 0 || i == n - 1 ? 0.5 : 1.0) * at(v, dt, ti);
    }
    return sum / (n - 1);
}

// The pantograph's signals at the analysis sample times, and the filtered bands.
PantographAnalysis sampled(const PantographHistory& h, const AnalysisSpec& spec, const std::vector<double>& time,
                           double dt) {
    PantographAnalysis a;
    a.name = h.name;
    a.staticContactForce = h.staticContactForce;
    a.workingUplift = h.workingUplift;
    a.wireNames = h.wireNames;
    a.wireForce.resize(h.wireForce.size());
    for (double t : time) {
        a.position.push_back(at(h.position, dt, t));
        a.rawForce.push_back(at(h.force, dt, t));
        a.meanForce.push_back(meanAround(h.force, dt, t, 0.5 / spec.sampleRate));
        a.headHeight.push_back(at(h.headHeight, dt, t));
        a.lateral.push_back(at(h.lateral, dt, t));
        for (std::size_t w = 0; w < h.wireForce.size(); ++w) {
            a.wireForce[w].push_back(at(h.wireForce[w], dt, t));
        }
    }
    for (const FilterSpec& f : spec.filters) {
        FilterBand band;
        band.low = f.low;
        band.high = f.high;
        a.bands.push_back({band, filterZeroPhase(a.meanForce, spec.sampleRate, band)});
    }
    return a;
}

// Contact loss from the raw force at every time step in the section: the share of steps and
// the number of separate losses.
void countContactLoss(const PantographHistory& h, PantographAnalysis& a) {
    int steps = 0, lost = 0;
    bool wasLost = false;
    for (std::size_t j = 0; j < h.force.size(); ++j) {
        if (h.position[j] < a.from || h.position[j] > a.to) {
            continue;
        }
        ++steps;
        const bool isLost = h.force[j] <= 0.0;
        lost += isLost ? 1 : 0;
        a.contactLosses += (isLost && !wasLost) ? 1 : 0;
        wasLost = isLost;
    }
    a.contactLossPercent = steps > 0 ? 100.0 * lost / steps : 0.0;
    a.statistics.contactLossPercent = a.contactLossPercent;
    for (ForceStatistics& b : a.bandStatistics) {
        b.contactLossPercent = a.contactLossPercent; // of the raw force: the same in every band
    }
}

// The supports inside the analysis section of the first section the pantograph runs on.
std::vector<double> supportsInSection(const Model& model, double from, double to) {
    std::vector<double> supports;
    for (const SectionSpec& s : model.sections) {
        double x = s.start;
        std::vector<double> xs{x};
        for (double l : s.spanLengths) {
            xs.push_back(x += l);
        }
        if (xs.front() <= from + 1e-9 && from < xs.back()) {
            for (double v : xs) {
                if (v >= from - 1e-9 && v <= to + 1e-9) {
                    supports.push_back(v);
                }
            }
            break;
        }
    }
    return supports;
}

// The statistics of one pantograph over its analysis section.
void analyseSection(const Model& model, const PantographHistory& h, PantographAnalysis& a) {
    const AnalysisSpec& spec = model.analysis;
    a.from = spec.from.value_or(h.position.front());
    a.to = spec.to.value_or(h.position.back());
    const std::vector<double>& main = a.bands.empty() ? a.meanForce : a.bands.front().force;
    const std::vector<double> inSection = select(main, a.position, a.from, a.to);
    if (inSection.size() < 2) {
        throw Error("analysis section " + shortNumber(a.from) + ".." + shortNumber(a.to) +
                    " m holds fewer than 2 samples of pantograph '" + h.name +
                    "' (analysis.from_m/to_m, dynamics.duration_s)");
    }
    a.statistics = forceStatistics(inSection);
    for (const BandSignal& band : a.bands) {
        a.bandStatistics.push_back(forceStatistics(select(band.force, a.position, a.from, a.to)));
    }
    countContactLoss(h, a);
    a.histogram = histogram(inSection, spec.histogramBin);
    const std::vector<double> supports = supportsInSection(model, a.from, a.to);
    if (supports.size() >= 2) {
        a.spans = spanStatistics(main, a.position, supports);
    }
    const std::vector<double> rawSection = select(a.rawForce, a.position, a.from, a.to);
    const std::size_t segment = std::min<std::size_t>(rawSection.size(), 256);
    if (segment >= 8) {
        a.psd = welchPsd(rawSection, spec.sampleRate, segment);
    }
}

} // namespace

ContactAnalysis analyseContact(const Model& model, const DynamicResult& result) {
    ContactAnalysis out;
    const AnalysisSpec& spec = model.analysis;
    out.sampleRate = spec.sampleRate;
    out.supportUplift = result.supportUplift;
    if (result.pantographs.empty()) {
        return out;
    }
    const double dt = result.timeStep;
    // never beyond duration_s: the last step may end up to one step after it
    const double duration = std::min(dt * static_cast<double>(result.steps), model.dynamics.duration);
    const int samples = static_cast<int>(std::floor(duration * spec.sampleRate + 1e-9)) + 1;
    for (int k = 0; k < samples; ++k) {
        out.time.push_back(k / spec.sampleRate);
    }
    double sectionFrom = std::numeric_limits<double>::infinity(), sectionTo = -sectionFrom;
    for (const PantographHistory& h : result.pantographs) {
        PantographAnalysis a = sampled(h, spec, out.time, dt);
        analyseSection(model, h, a);
        sectionFrom = std::min(sectionFrom, a.from);
        sectionTo = std::max(sectionTo, a.to);
        out.pantographs.push_back(std::move(a));
    }
    for (const SupportUplift& u : out.supportUplift) {
        if (u.x >= sectionFrom - 1e-9 && u.x <= sectionTo + 1e-9) {
            out.maxUpliftAtSupports = std::max(out.maxUpliftAtSupports, u.maxUplift);
        }
    }
    return out;
}

void checkAnalysisSection(const Model& model) {
    const double fs = model.analysis.sampleRate; // Hz
    if (model.train.pantographs.empty() || !(fs > 0.0) || !(model.dynamics.duration > 0.0)) {
        return; // other checks name those fields
    }
    const double speed = model.train.speed; // m/s
    const long samples = static_cast<long>(std::floor(model.dynamics.duration * fs + 1e-9)) + 1;
    for (const PantographSpec& p : model.train.pantographs) {
        const double x0 = model.train.start + p.offset; // m at t = 0
        const double x1 = x0 + speed * model.dynamics.duration;
        const double from = model.analysis.from.value_or(std::min(x0, x1));
        const double to = model.analysis.to.value_or(std::max(x0, x1));
        long inside = 0;
        for (long k = 0; k < samples && inside < 2; ++k) {
            const double x = x0 + speed * static_cast<double>(k) / fs;
            inside += (x >= from && x <= to) ? 1 : 0;
        }
        if (inside < 2) {
            throw ModelError("/analysis", "pantograph '" + p.name + "' travels " + shortNumber(x0) + ".." +
                                              shortNumber(x1) + " m in dynamics.duration_s = " +
                                              shortNumber(model.dynamics.duration) +
                                              " s and so never covers the analysis section " + shortNumber(from) +
                                              ".." + shortNumber(to) +
                                              " m; lengthen the run or move analysis.from_m/to_m");
        }
    }
}

} // namespace catenary::post
