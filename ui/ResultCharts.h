#pragma once
// The result charts, filled from a model and its results: used by the results panel and by the
// report writer (which renders them off screen).

#include <QString>

namespace catenary {
struct JobResult;
struct Model;
}

namespace catenary::ui {

class ChartView;

enum class ResultChart {
    ProbeDisplacement, ProbeVelocity, WireHeights, DropperLengths, DropperForces,
    Elasticity,     // static uplift per unit force along the contact wires
    ContactForce,   // raw and 0-20 Hz filtered contact force along the track, analysis section shaded
    ForceHistogram, // of the filtered force in the analysis section, statistics on the chart
    ForceSpectrum,  // Welch PSD of the contact force, log scale
    SupportUplift,  // largest uplift at each contact-wire support
    Count
};

QString chartTabName(ResultChart which);
// Replaces the content of `chart` (result may be null: empty chart with titles).
void fillChart(ChartView* chart, ResultChart which, const Model& model, const JobResult* result);
// True when the result has data for the chart (static charts: always; probes: a dynamic run with
// probes; contact charts: a run with pantographs).
bool chartHasData(ResultChart which, const JobResult& result);
// The statistics of the analysis section, one line per pantograph (also used in the report).
QString contactStatisticsText(const JobResult& result);

} // namespace catenary::ui
