// writeResults: the output contract of a job (docs/output-format.md), the summary and every CSV.
#include "run/Job.h"

#include "io/ModelError.h"
#include "run/DeviationOutput.h"
#include "run/DynamicsFile.h"
#include "io/ModelIO.h"
#include "model/DiscretizationRule.h"
#include "post/ElasticityUniformity.h"
#include "run/ResultReader.h"
#include "util/AtomicFile.h"
#include "util/Csv.h"
#include "util/ResultFolder.h"
#include "util/Units.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <cstdio>
#include <nlohmann/json.hpp>

namespace catenary {

namespace {

using nlohmann::json;

json integratorJson(const DynamicResult& d) {
    return {{"name", d.integrator},
            {"alpha_m", d.coefficients.alphaM},
            {"alpha_f", d.coefficients.alphaF},
            {"beta", d.coefficients.beta},
            {"gamma", d.coefficients.gamma}};
}

json staticJson(const Model& model, const JobResult& r) {
    const StaticResult& s = r.statics;
    const Mesh& mesh = r.mesh;
    json wires = json::array();
    for (const WireTensionSummary& w : s.wires) {
        wires.push_back({{"name", w.wire},
                         {"design_tension_N", w.designTension},
                         {"horizontal_tension_N", w.horizontalTension},
                         {"min_force_N", w.minForce},
                         {"max_force_N", w.maxForce}});
    }
    json droppers = {{"count", mesh.droppers.size()}, {"slack", s.slackDroppers}};
    if (!mesh.droppers.empty()) {
        double fmin = 1e300, fmax = -1e300, lmin = 1e300, lmax = -1e300;
        for (const MeshDropper& d : mesh.droppers) {
            const double f = s.elementForce[static_cast<std::size_t>(d.element)];
            const double l0 = mesh.elements[static_cast<std::size_t>(d.element)].restLength;
            fmin = std::min(fmin, f);
            fmax = std::max(fmax, f);
            lmin = std::min(lmin, l0);
            lmax = std::max(lmax, l0);
        }
        droppers["min_force_N"] = fmin;
        droppers["max_force_N"] = fmax;
        droppers["min_unstretched_length_m"] = lmin;
        droppers["max_unstretched_length_m"] = lmax;
    }
    (void)model;
    return {{"converged", s.converged},
            {"message", s.message},
            {"iterations", s.iterations},
            {"form_iterations", s.formIterations},
            {"residual_N", s.residual},
            {"max_contact_height_error_m", s.maxHeightError},
            {"wall_s", s.wallSeconds},
            {"wires", wires},
            {"droppers", droppers}};
}

std::string probesCsv(const DynamicResult& d) {
    CsvWriter csv;
    csv.field("t");
    for (const ProbeSeries& p : d.probes) {
        csv.field(p.name).field(p.name + ".v");
    }
    csv.endRow();
    for (std::size_t i = 0; i < d.sampleTimes.size(); ++i) {
        csv.field(d.sampleTimes[i]);
        for (const ProbeSeries& p : d.probes) {
            csv.field(p.displacement[i]).field(p.velocity[i]);
        }
        csv.endRow();
    }
    return csv.take();
}

std::string snapshotsCsv(const DynamicResult& d) {
    CsvWriter csv({"t", "wire", "x", "uz"});
    for (const Snapshot& s : d.snapshots) {
        for (std::size_t i = 0; i < s.x.size(); ++i) {
            csv.field(s.time).field(s.wire).field(s.x[i]).field(s.uz[i]).endRow();
        }
    }
    return csv.take();
}

std::string nodesCsv(const JobResult& r) {
    CsvWriter csv({"wire", "x", "y", "z"});
    for (const MeshWire& w : r.mesh.wires) {
        for (int n : w.nodes) {
            const auto& p = r.statics.positions[static_cast<std::size_t>(n)];
            csv.field(w.name).field(p.x()).field(p.y()).field(p.z()).endRow();
        }
    }
    return csv.take();
}

std::string droppersCsv(const Model& model, const JobResult& r) {
    CsvWriter csv({"section", "span", "x", "upper_wire", "lower_wire", "unstretched_length_m", "length_m", "force_N",
                   "contact_height_m", "design_height_m"});
    for (const MeshDropper& d : r.mesh.droppers) {
        const MeshElement& e = r.mesh.elements[static_cast<std::size_t>(d.element)];
        const auto& p1 = r.statics.positions[static_cast<std::size_t>(d.upperNode)];
        const auto& p2 = r.statics.positions[static_cast<std::size_t>(d.lowerNode)];
        csv.field(model.sections[static_cast<std::size_t>(d.section)].name).field(d.span + 1).field(d.x);
        csv.field(r.mesh.wires[static_cast<std::size_t>(r.mesh.nodes[static_cast<std::size_t>(d.upperNode)].wire)].name);
        csv.field(r.mesh.wires[static_cast<std::size_t>(d.lowerWire)].name);
        csv.field(e.restLength).field((p1 - p2).norm());
        csv.field(r.statics.elementForce[static_cast<std::size_t>(d.element)]);
        csv.field(p2.z()).field(d.designLowerHeight).endRow();
    }
    return csv.take();
}

// Lowest and highest point of each wire in each span.
std::string spansCsv(const Model& model, const JobResult& r) {
    CsvWriter csv({"section", "span", "x_start_m", "length_m", "wire", "min_height_m", "max_height_m",
                   "mid_span_height_m"});
    for (std::size_t wi = 0; wi < r.mesh.wires.size(); ++wi) {
        const MeshWire& w = r.mesh.wires[wi];
        const auto& xs = r.mesh.sectionSupportX[static_cast<std::size_t>(w.section)];
        for (std::size_t k = 0; k + 1 < xs.size(); ++k) {
            double zmin = 1e300, zmax = -1e300;
            for (int n : w.nodes) {
                const auto& p = r.statics.positions[static_cast<std::size_t>(n)];
                if (p.x() >= xs[k] - 1e-9 && p.x() <= xs[k + 1] + 1e-9) {
                    zmin = std::min(zmin, p.z());
                    zmax = std::max(zmax, p.z());
                }
            }
            if (zmin > zmax) {
                continue; // a stitch wire reaches only the spans beside its support
            }
            int seg = 0;
            double w2 = 0.0;
            const double xm = 0.5 * (xs[k] + xs[k + 1]);
            csv.field(model.sections[static_cast<std::size_t>(w.section)].name).field(k + 1);
            csv.field(xs[k]).field(xs[k + 1] - xs[k]).field(w.name);
            csv.field(zmin).field(zmax);
            if (r.mesh.locate(static_cast<int>(wi), xm, seg, w2)) {
                const auto& a = r.statics.positions[static_cast<std::size_t>(w.nodes[static_cast<std::size_t>(seg)])];
                const auto& b = r.statics.positions[static_cast<std::size_t>(w.nodes[static_cast<std::size_t>(seg) + 1])];
                csv.field((1 - w2) * a.z() + w2 * b.z());
            } else {
                csv.emptyField(); // a stitch wire does not reach mid-span
            }
            csv.endRow();
        }
    }
    return csv.take();
}

std::string supportsCsv(const Model& model, const JobResult& r) {
    CsvWriter csv({"section", "support", "x", "wire", "type", "vertical_reaction_N"});
    for (std::size_t i = 0; i < r.mesh.supports.size(); ++i) {
        const MeshSupport& s = r.mesh.supports[i];
        csv.field(model.sections[static_cast<std::size_t>(s.section)].name).field(s.index + 1).field(s.x);
        csv.field(r.mesh.wires[static_cast<std::size_t>(r.mesh.nodes[static_cast<std::size_t>(s.node)].wire)].name);
        csv.field(toString(s.spec.kind)).field(r.statics.reactionZ[i]).endRow();
    }
    return csv.take();
}

double finiteOr(double v, double fallback) { return std::isfinite(v) ? v : fallback; }

json pantographsJson(const post::ContactAnalysis& c) {
    json list = json::array();
    for (const post::PantographAnalysis& p : c.pantographs) {
        const post::ForceStatistics& s = p.statistics;
        json spans = json::array();
        for (const post::SpanStatistics& sp : p.spans) {
            spans.push_back({{"from_m", sp.from},
                             {"to_m", sp.to},
                             {"mean_N", finiteOr(sp.statistics.mean, 0.0)},
                             {"std_N", finiteOr(sp.statistics.std, 0.0)},
                             {"max_N", finiteOr(sp.statistics.max, 0.0)},
                             {"min_N", finiteOr(sp.statistics.min, 0.0)}});
        }
        json bands = json::array(); // every filter band over the section; the first is the assessed one
        for (std::size_t b = 0; b < p.bands.size() && b < p.bandStatistics.size(); ++b) {
            const post::ForceStatistics& bs = p.bandStatistics[b];
            bands.push_back({{"filter_Hz", json::array({p.bands[b].band.low, p.bands[b].band.high})},
                             {"mean_N", bs.mean},
                             {"std_N", bs.std},
                             {"stat_max_N", bs.statMax},
                             {"stat_min_N", bs.statMin},
                             {"max_N", bs.max},
                             {"min_N", bs.min}});
        }
        json hist = {{"start_N", p.histogram.start}, {"bin_N", p.histogram.binWidth}, {"counts", p.histogram.counts}};
        // Where the pantograph's samples in the section lie: less than the section when the run ends
        // (or starts) inside it (a warning says so, run/Warnings).
        std::pair<double, double> covered{std::numeric_limits<double>::quiet_NaN(),
                                          std::numeric_limits<double>::quiet_NaN()};
        for (const double x : p.position) {
            if (x >= p.from && x <= p.to) {
                covered.first = std::isnan(covered.first) ? x : std::min(covered.first, x);
                covered.second = std::isnan(covered.second) ? x : std::max(covered.second, x);
            }
        }
        list.push_back({{"name", p.name},
                        {"mean_N", s.mean},
                        {"std_N", s.std},
                        {"stat_max_N", s.statMax},
                        {"stat_min_N", s.statMin},
                        {"max_N", s.max},
                        {"min_N", s.min},
                        {"contact_loss_percent", p.contactLossPercent},
                        {"contact_losses", p.contactLosses},
                        {"samples", s.samples},
                        {"static_contact_force_N", p.staticContactForce},
                        {"working_uplift_m", p.workingUplift},
                        {"analysis_from_m", p.from},
                        {"analysis_to_m", p.to},
                        {"covered_from_m", finiteOr(covered.first, p.from)},
                        {"covered_to_m", finiteOr(covered.second, p.from)},
                        {"filter_Hz", p.bands.empty() ? json(nullptr)
                                                      : json::array({p.bands.front().band.low,
                                                                     p.bands.front().band.high})},
                        {"bands", bands},
                        {"spans", spans},
                        {"histogram", hist}});
    }
    return list;
}

json errorEstimateJson(const ErrorEstimate& e) {
    json list = json::array();
    for (const PantographError& p : e.pantographs) {
        list.push_back({{"name", p.name},
                        {"mean_N", p.error.mean},
                        {"std_N", p.error.std},
                        {"stat_max_N", p.error.statMax},
                        {"stat_min_N", p.error.statMin},
                        {"max_N", p.error.max},
                        {"min_N", p.error.min},
                        {"contact_loss_percent", p.error.contactLossPercent}});
    }
    return {{"method", "|S(h, dt) - S(2h, 2dt)|, first order"},
            {"coarse_element_m", e.coarseElement_m},
            {"coarse_time_step_s", e.coarseTimeStep_s},
            {"coarse_wall_s", e.coarseWall_s},
            {"pantographs", list},
            {"max_uplift_at_supports_mm", 1000.0 * e.uplift_m},
            {"largest_relative", e.largestRelative},
            {"largest_quantity", e.largestQuantity}};
}

std::string contactCsv(const post::ContactAnalysis& c) {
    CsvWriter csv;
    csv.field("t");
    for (const post::PantographAnalysis& p : c.pantographs) {
        for (const char* column : {".x", ".F_raw", ".F_filtered", ".head_z", ".y"}) {
            csv.field(p.name + column);
        }
        for (std::size_t b = 1; b < p.bands.size(); ++b) {
            char label[64];
            std::snprintf(label, sizeof label, ".F_%g-%gHz", p.bands[b].band.low, p.bands[b].band.high);
            csv.field(p.name + label);
        }
        if (p.wireNames.size() > 1) {
            for (const std::string& w : p.wireNames) {
                csv.field(p.name + ".F." + w);
            }
        }
    }
    csv.endRow();
    for (std::size_t k = 0; k < c.time.size(); ++k) {
        csv.field(c.time[k]);
        for (const post::PantographAnalysis& p : c.pantographs) {
            csv.field(p.position[k]).field(p.rawForce[k]);
            csv.field(p.bands.empty() ? p.meanForce[k] : p.bands.front().force[k]).field(p.headHeight[k]);
            if (std::isfinite(p.lateral[k])) {
                csv.field(p.lateral[k]);
            } else {
                csv.emptyField();
            }
            for (std::size_t b = 1; b < p.bands.size(); ++b) {
                csv.field(p.bands[b].force[k]);
            }
            if (p.wireNames.size() > 1) {
                for (const auto& wf : p.wireForce) {
                    csv.field(wf[k]);
                }
            }
        }
        csv.endRow();
    }
    return csv.take();
}

std::string upliftCsv(const post::ContactAnalysis& c) {
    CsvWriter csv({"section", "support", "x", "wire", "max_uplift_mm"});
    for (const SupportUplift& u : c.supportUplift) {
        csv.field(u.section).field(u.support + 1).field(u.x).field(u.wire).field(1000.0 * u.maxUplift).endRow();
    }
    return csv.take();
}

// Per contact-wire node the largest and smallest uz over every time step of the run.
std::string envelopeCsv(const DynamicResult& d) {
    CsvWriter csv({"wire", "x", "max_uz_m", "min_uz_m"});
    for (const WireEnvelope& e : d.envelopes) {
        for (std::size_t i = 0; i < e.x.size(); ++i) {
            csv.field(e.wire).field(e.x[i]).field(e.maxUz[i]).field(e.minUz[i]).endRow();
        }
    }
    return csv.take();
}

std::string psdCsv(const post::ContactAnalysis& c) {
    CsvWriter csv({"pantograph", "f_Hz", "psd_N2_per_Hz"});
    for (const post::PantographAnalysis& p : c.pantographs) {
        for (std::size_t i = 0; i < p.psd.frequency.size(); ++i) {
            csv.field(p.name).field(p.psd.frequency[i]).field(p.psd.value[i]).endRow();
        }
    }
    return csv.take();
}

std::string elasticityCsv(const JobResult& r) {
    CsvWriter csv({"wire", "x", "elasticity_mm_per_N"});
    for (const ElasticityCurve& c : r.elasticity) {
        for (std::size_t i = 0; i < c.x.size(); ++i) {
            csv.field(c.wire).field(c.x[i]).field(1000.0 * c.elasticity[i]).endRow();
        }
    }
    return csv.take();
}

// Sets key to v when v is finite; summary.json holds no null or non-finite number.
void setFinite(json& j, const char* key, double v) {
    if (std::isfinite(v)) {
        j[key] = v;
    }
}

// The uniformity of the static elasticity per span (post/ElasticityUniformity), e in mm/N.
json uniformityJson(const Model& model, const post::ElasticityUniformity& u) {
    json spans = json::array();
    for (const post::SpanUniformity& s : u.spans) {
        json span = {{"section", s.section},
                     {"wire", s.wire},
                     {"span", s.span},
                     {"x_from_m", s.from},
                     {"x_to_m", s.to},
                     {"e_max_mm_per_N", 1000.0 * s.eMax},
                     {"e_min_mm_per_N", 1000.0 * s.eMin},
                     {"e_mean_mm_per_N", 1000.0 * s.eMean},
                     {"samples", s.samples},
                     {"in_analysis", s.inAnalysis}};
        setFinite(span, "u", s.u);         // absent for a span without elasticity (held all along)
        setFinite(span, "ratio", s.ratio); // absent when e_min = 0
        spans.push_back(std::move(span));
    }
    json j = {{"definition", "u = (e_max - e_min) / (e_max + e_min), ratio = e_max / e_min, per span"},
              {"confidence", "U"},
              {"assessed_spans", u.assessedSpans},
              {"sample_spacing_m", u.sampleSpacing},
              {"supports_sampled", u.supportsSampled},
              {"max_sample_offset_m", u.maxSampleOffset},
              {"spans", spans}};
    if (u.assessedSpans > 0) { // no span with elasticity: nothing to say of its uniformity
        j["worst_u"] = u.worstU;
        j["mean_u"] = u.meanU;
    }
    if (model.analysis.from) {
        j["analysis_from_m"] = *model.analysis.from;
    }
    if (model.analysis.to) {
        j["analysis_to_m"] = *model.analysis.to;
    }
    if (u.assessedSpans > 0) {
        setFinite(j, "worst_ratio", u.worstRatio);
        setFinite(j, "mean_ratio", u.meanRatio);
    }
    return j;
}

std::string uniformityCsv(const post::ElasticityUniformity& u) {
    CsvWriter csv({"section", "wire", "span", "x_from_m", "x_to_m", "e_max_mm_per_N", "e_min_mm_per_N",
                   "e_mean_mm_per_N", "u", "ratio", "in_analysis"});
    for (const post::SpanUniformity& s : u.spans) {
        csv.field(s.section).field(s.wire).field(s.span).field(s.from).field(s.to);
        csv.field(1000.0 * s.eMax).field(1000.0 * s.eMin).field(1000.0 * s.eMean);
        if (std::isfinite(s.u)) {
            csv.field(s.u);
        } else {
            csv.emptyField(); // no elasticity in the span (held all along)
        }
        if (std::isfinite(s.ratio)) {
            csv.field(s.ratio);
        } else {
            csv.emptyField(); // e_min = 0 (a fixed point in the span)
        }
        csv.field(s.inAnalysis ? 1 : 0).endRow();
    }
    return csv.take();
}

// The element length and time step of the run, and where they came from.
json discretizationJson(const Model& model, const DynamicResult& d) {
    json j = {{"element_m", elementLength(model)}, {"time_step_s", d.timeStep}};
    if (model.discretization.accuracy) {
        const DiscretizationChoice c = chooseDiscretization(model, *model.discretization.accuracy);
        j["accuracy"] = c.accuracy;
        j["rule"] = {{"wave_speed_m_per_s", c.waveSpeed_m_s}, {"band_top_Hz", c.bandTop_Hz},
                     {"wavelength_m", c.wavelength_m},        {"wire_frequency_Hz", c.wireFrequency_Hz},
                     {"mesh_error", c.meshError},             {"integrator_error", c.integratorError},
                     {"combined_error", c.combinedError},     {"time_step_capped", c.timeStepCapped}};
    }
    return j;
}

json runJson(const Model& model, const DynamicResult& d) {
    return {{"dofs", d.dofs},
            {"discretization", discretizationJson(model, d)},
            {"bandwidth", d.bandwidth},
            {"steps", d.steps},
            {"time_step_s", d.timeStep},
            {"simulated_s", d.simulated},
            {"wall_s", d.wallSeconds},
            {"real_time_factor", d.wallSeconds > 0 ? d.simulated / d.wallSeconds : 0.0},
            {"integrator", integratorJson(d)},
            {"plane", model.dynamics.plane == Plane::Vertical ? "vertical" : "3d"},
            {"formulation", model.dynamics.formulation == Formulation::Transverse ? "transverse" : "full"},
            {"factorizations", d.factorizations},
            {"solves", {{"total", d.solves}, {"on_two_threads", d.parallelSolves}}},
            {"dropper_state_changes", d.dropperStateChanges},
            {"unsettled_steps", d.unsettledSteps},
            {"held_slack", d.heldSlack},
            {"max_slack_droppers", d.maxSlackDroppers},
            {"output_rate_Hz", model.dynamics.outputRate},
            {"phases_s", {{"assembly", d.phases.assembly},
                          {"right_hand_side", d.phases.rightHandSide},
                          {"solve", d.phases.solve},
                          {"droppers", d.phases.droppers},
                          {"contact", d.phases.contact},
                          {"output", d.phases.output}}}};
}

// A survey profile of more points than this goes to a file beside model.json: inlined, a survey of
// 57 MB made a model.json beyond the model reader's 64 MiB, and the folder could not reopen.
constexpr std::size_t kInlineProfilePoints = 10000;
constexpr char kSurveyFileName[] = "contact_height_profile.csv";

// model.json; a long survey profile as contact_height_file (read from the folder by the reader).
std::string modelJson(const Model& model, std::vector<FolderFile>& files) {
    if (!model.geometryDeviations || model.geometryDeviations->contactHeightProfile.size() <= kInlineProfilePoints) {
        return serializeModel(model);
    }
    CsvWriter csv({"x_m", "dz_m"});
    for (const HeightProfilePoint& p : model.geometryDeviations->contactHeightProfile) {
        csv.field(p.x).field(p.dz).endRow();
    }
    files.push_back({kSurveyFileName, csv.take()});
    nlohmann::ordered_json j = nlohmann::ordered_json::parse(serializeModel(model));
    nlohmann::ordered_json& g = j["geometry_deviations"];
    g.erase("contact_height_profile");
    g["contact_height_file"] = kSurveyFileName;
    return j.dump(2) + "\n";
}

// The output contract: every file a result folder may hold (docs/output-format.md).
constexpr std::array<std::string_view, 21> kResultFiles = {
    "summary.json",        "model.json",            "static_nodes.csv",    "static_droppers.csv",
    "static_spans.csv",
    "static_supports.csv", "static_elasticity.csv", "probes.csv",          "snapshots.csv",
    "contact.csv",         "uplift.csv",            "psd.csv",             "assessment.json",
    "assessment.md",       "uplift_envelope.csv",   "deviations.csv",      "elasticity_uniformity.csv",
    "design_assessment.json", "design_assessment.csv", kDynamicsFileName, kSurveyFileName};

// Data rows of a CSV text written by CsvWriter (records end with LF; a quoted field may hold
// line breaks, so the records are counted outside quotes).
std::size_t csvRows(const std::string& text) {
    std::size_t records = 0;
    bool quoted = false;
    for (char c : text) {
        if (c == '"') {
            quoted = !quoted;
        } else if (c == '\n' && !quoted) {
            ++records;
        }
    }
    return records > 0 ? records - 1 : 0; // without the header
}

} // namespace

bool isResultFile(std::string_view name) {
    return std::find(kResultFiles.begin(), kResultFiles.end(), name) != kResultFiles.end();
}

void checkResultFolder(const std::filesystem::path& dir) {
    checkReplaceableFolder(dir, isResultFile);
}

void writeResults(const Model& model, const JobResult& result, const std::filesystem::path& dir,
                  const std::vector<FolderFile>& extraFiles) {
    json summary;
    summary["program"] = {{"name", "catenary-studio"}, {"version", CATENARY_VERSION}};
    summary["format"] = kResultFormat; // readResultFolder refuses a newer one
    summary["model"] = model.name;
    summary["mesh"] = {{"nodes", result.mesh.nodes.size()},
                       {"elements", result.mesh.elements.size()},
                       {"wires", result.mesh.wires.size()},
                       {"droppers", result.mesh.droppers.size()}};
    summary["static"] = staticJson(model, result);
    // The model the results were computed from: the folder reopens on its own (run/ResultReader).
    std::vector<FolderFile> files;
    files.push_back({"model.json", modelJson(model, files)});
    files.insert(files.end(), {{"static_nodes.csv", nodesCsv(result)},
                                     {"static_droppers.csv", droppersCsv(model, result)},
                                     {"static_spans.csv", spansCsv(model, result)},
                                     {"static_supports.csv", supportsCsv(model, result)},
                                     {"static_elasticity.csv", elasticityCsv(result)}});
    const post::ElasticityUniformity uniformity =
        result.uniformity ? *result.uniformity
                          : post::uniformityOfStatics(model, result.mesh, result.statics, result.elasticity);
    summary["elasticity_uniformity"] = uniformityJson(model, uniformity);
    files.push_back({"elasticity_uniformity.csv", uniformityCsv(uniformity)});
    if (model.geometryDeviations) {
        summary["geometry_deviations"] = deviationsSummary(model, result);
        files.push_back({"deviations.csv", deviationsCsv(model, result)});
    }
    if (result.dynamics) {
        const DynamicResult& d = *result.dynamics;
        summary["run"] = runJson(model, d);
        json probes = json::array();
        for (const ProbeSeries& p : d.probes) {
            const auto [mn, mx] = std::minmax_element(p.displacement.begin(), p.displacement.end());
            probes.push_back({{"name", p.name},
                              {"min_uz_m", p.displacement.empty() ? 0.0 : *mn},
                              {"max_uz_m", p.displacement.empty() ? 0.0 : *mx}});
        }
        summary["probes"] = probes;
        if (result.contact) {
            summary["pantographs"] = pantographsJson(*result.contact);
            summary["max_uplift_at_supports_mm"] = 1000.0 * result.contact->maxUpliftAtSupports;
            if (result.errorEstimate) {
                summary["error_estimate"] = errorEstimateJson(*result.errorEstimate);
            }
            summary["train"] = {{"speed_km_h", kmPerHourFromMetresPerSecond(model.train.speed)}, {"pantographs", model.train.pantographs.size()}};
            files.push_back({"contact.csv", contactCsv(*result.contact)});
            files.push_back({"uplift.csv", upliftCsv(*result.contact)});
            files.push_back({"psd.csv", psdCsv(*result.contact)});
        }
        files.push_back({"probes.csv", probesCsv(d)});
        files.push_back({"snapshots.csv", snapshotsCsv(d)});
        files.push_back({"uplift_envelope.csv", envelopeCsv(d)});
        files.push_back({kDynamicsFileName, dynamicsFileContent(d)}); // the run reopens without running it again
    }
    summary["warnings"] = json::array(); // always present: an empty list says none was found
    for (const RunWarning& w : result.warnings) {
        summary["warnings"].push_back({{"key", w.key}, {"message", w.message}});
    }
    for (const FolderFile& f : extraFiles) {
        if (!isResultFile(f.name) || f.name == "summary.json") {
            throw IoError("not a file of the result folder: " + f.name);
        }
        if (f.name == "design_assessment.json") {
            summary["design_criteria"] = json::parse(f.content); // the same block, in the summary too
        }
        files.push_back(f);
    }
    // The size of every file, so that a reader refuses a file cut at a row boundary.
    json sizes = json::object();
    for (const FolderFile& f : files) {
        sizes[f.name] = f.name.ends_with(".csv") ? json{{"bytes", f.content.size()}, {"rows", csvRows(f.content)}}
                                                 : json{{"bytes", f.content.size()}};
    }
    summary["files"] = sizes;
    // The summary goes last: its presence marks a complete set of results. Result files of an
    // earlier job that this one does not write are not carried into the new folder.
    files.push_back({"summary.json", summary.dump(2) + "\n"});
    replaceFolder(dir, files, isResultFile, "summary.json");
}

} // namespace catenary
