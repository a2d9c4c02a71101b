#pragma once
// The result charts, filled from a model and its results: used by the results panel and by the
// report writer (which renders them off screen).

#include <QString>

#include <string>
#include <vector>

namespace catenary {
struct JobResult;
struct Mesh;
struct Model;
}

namespace catenary::ui {

class ChartView;

enum class ResultChart {
    ProbeDisplacement, ProbeVelocity, WireHeights, DropperLengths, DropperForces,
    Elasticity,     // static uplift per unit force along the contact wires
    ContactForce,   // filtered (and raw) contact force along the track: supports, span numbers, droppers,
                    // analysis section shaded; y range of the analysis section, not of an end spike
    ForceHistogram, // of the filtered force in the analysis section, statistics on the chart
    ForceSpectrum,  // Welch PSD of the contact force, log scale, 0-30 Hz, span and dropper passing marked
    SupportUplift,  // largest uplift at each contact-wire support
    Count
};

// What the user chose to see in the contact-force chart.
struct ChartOptions {
    bool rawForce = false; // the unfiltered contact force behind the filtered one
    int pantograph = -1;   // index into the train's pantographs; -1: all
};

QString chartTabName(ResultChart which);
// Replaces the content of `chart` (result may be null: empty chart with titles).
void fillChart(ChartView* chart, ResultChart which, const Model& model, const JobResult* result,
               const ChartOptions& options = {});
// True when the result has data for the chart (static charts: always; probes: a dynamic run with
// probes; contact charts: a run with pantographs).
bool chartHasData(ResultChart which, const JobResult& result);
// The marks of the line on a chart along the track: support lines with the span numbers (from 1)
// between them, dropper ticks along the bottom, and the x range from the first to the last support.
void markLine(ChartView* chart, const Mesh& mesh);

// The uplift of the contact wire at each contact-wire support as one pantograph passes it: the
// head's height there less its penetration F/k_c and the wire's static height (the line's own
// uplift at a support is the largest over all pantographs, JobResult::contact->supportUplift).
struct SupportPassUplift {
    std::string wire;
    double x = 0.0;      // m, the support
    double uplift = 0.0; // m, from the static state; supports passed without contact are left out
    bool inSection = false; // inside the analysis section
};
struct PantographSupportUplift {
    std::string pantograph;
    std::vector<SupportPassUplift> supports;
    double maxInSection = 0.0; // m, the largest inside the analysis section
};
std::vector<PantographSupportUplift> supportUpliftPerPantograph(const Model& model, const JobResult& result);

// The statistics of the analysis section, one line per pantograph (also used in the report).
QString contactStatisticsText(const JobResult& result);

} // namespace catenary::ui
