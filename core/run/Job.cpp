#include "run/Job.h"

#include "io/ModelError.h"
#include "run/WorkEstimate.h"
#include "util/AtomicFile.h"
#include "util/Csv.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

namespace catenary {

JobResult runJob(const Model& model, bool withDynamics, ProgressObserver* observer, std::stop_token stop,
                 bool allowLarge) {
    JobResult result;
    checkWork(estimateWork(model, withDynamics), allowLarge); // before anything large is allocated
    if (withDynamics && model.dynamics.enabled) {
        post::checkAnalysisSection(model); // before minutes of computing, not after
    }
    result.mesh = buildMesh(model);
    result.statics = solveStatics(model, result.mesh, observer, stop);
    if (!result.statics.converged) {
        throw Error("static analysis failed: " + result.statics.message);
    }
    result.elasticity = staticElasticity(model, result.mesh, result.statics);
    if (withDynamics && model.dynamics.enabled) {
        TransientSolver solver(model, result.mesh, result.statics);
        result.dynamics = solver.run(observer, stop);
        if (!result.dynamics->pantographs.empty()) {
            result.contact = post::analyseContact(model, *result.dynamics);
        }
    }
    return result;
}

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
    std::string out = "t";
    for (const ProbeSeries& p : d.probes) {
        out += "," + p.name + "," + p.name + ".v";
    }
    out += '\n';
    for (std::size_t i = 0; i < d.sampleTimes.size(); ++i) {
        appendNumber(out, d.sampleTimes[i]);
        for (const ProbeSeries& p : d.probes) {
            out += ',';
            appendNumber(out, p.displacement[i]);
            out += ',';
            appendNumber(out, p.velocity[i]);
        }
        out += '\n';
    }
    return out;
}

std::string snapshotsCsv(const DynamicResult& d) {
    std::string out = "t,wire,x,uz\n";
    for (const Snapshot& s : d.snapshots) {
        for (std::size_t i = 0; i < s.x.size(); ++i) {
            appendNumber(out, s.time);
            out += ',' + s.wire + ',';
            appendNumber(out, s.x[i]);
            out += ',';
            appendNumber(out, s.uz[i]);
            out += '\n';
        }
    }
    return out;
}

std::string nodesCsv(const JobResult& r) {
    std::string out = "wire,x,y,z\n";
    for (const MeshWire& w : r.mesh.wires) {
        for (int n : w.nodes) {
            const auto& p = r.statics.positions[static_cast<std::size_t>(n)];
            out += w.name + ',';
            appendNumber(out, p.x());
            out += ',';
            appendNumber(out, p.y());
            out += ',';
            appendNumber(out, p.z());
            out += '\n';
        }
    }
    return out;
}

std::string droppersCsv(const Model& model, const JobResult& r) {
    std::string out = "section,span,x,upper_wire,lower_wire,unstretched_length_m,length_m,force_N,"
                      "contact_height_m,design_height_m\n";
    for (const MeshDropper& d : r.mesh.droppers) {
        const MeshElement& e = r.mesh.elements[static_cast<std::size_t>(d.element)];
        const auto& p1 = r.statics.positions[static_cast<std::size_t>(d.upperNode)];
        const auto& p2 = r.statics.positions[static_cast<std::size_t>(d.lowerNode)];
        out += model.sections[static_cast<std::size_t>(d.section)].name + ',' + std::to_string(d.span + 1) + ',';
        appendNumber(out, d.x);
        out += ',' + r.mesh.wires[static_cast<std::size_t>(r.mesh.nodes[static_cast<std::size_t>(d.upperNode)].wire)].name;
        out += ',' + r.mesh.wires[static_cast<std::size_t>(d.lowerWire)].name + ',';
        appendNumber(out, e.restLength);
        out += ',';
        appendNumber(out, (p1 - p2).norm());
        out += ',';
        appendNumber(out, r.statics.elementForce[static_cast<std::size_t>(d.element)]);
        out += ',';
        appendNumber(out, p2.z());
        out += ',';
        appendNumber(out, d.designLowerHeight);
        out += '\n';
    }
    return out;
}

// Lowest and highest point of each wire in each span.
std::string spansCsv(const Model& model, const JobResult& r) {
    std::string out = "section,span,x_start_m,length_m,wire,min_height_m,max_height_m,mid_span_height_m\n";
    for (const MeshWire& w : r.mesh.wires) {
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
            int seg = 0;
            double w2 = 0.0;
            const double xm = 0.5 * (xs[k] + xs[k + 1]);
            double zmid = 0.0;
            if (r.mesh.locate(r.mesh.findWire(w.name), xm, seg, w2)) {
                const auto& a = r.statics.positions[static_cast<std::size_t>(w.nodes[static_cast<std::size_t>(seg)])];
                const auto& b = r.statics.positions[static_cast<std::size_t>(w.nodes[static_cast<std::size_t>(seg) + 1])];
                zmid = (1 - w2) * a.z() + w2 * b.z();
            }
            out += model.sections[static_cast<std::size_t>(w.section)].name + ',' + std::to_string(k + 1) + ',';
            appendNumber(out, xs[k]);
            out += ',';
            appendNumber(out, xs[k + 1] - xs[k]);
            out += ',' + w.name + ',';
            appendNumber(out, zmin);
            out += ',';
            appendNumber(out, zmax);
            out += ',';
            appendNumber(out, zmid);
            out += '\n';
        }
    }
    return out;
}

std::string supportsCsv(const Model& model, const JobResult& r) {
    std::string out = "section,support,x,wire,type,vertical_reaction_N\n";
    for (std::size_t i = 0; i < r.mesh.supports.size(); ++i) {
        const MeshSupport& s = r.mesh.supports[i];
        out += model.sections[static_cast<std::size_t>(s.section)].name + ',' + std::to_string(s.index + 1) + ',';
        appendNumber(out, s.x);
        out += ',' + r.mesh.wires[static_cast<std::size_t>(r.mesh.nodes[static_cast<std::size_t>(s.node)].wire)].name;
        out += std::string(",") + toString(s.spec.kind) + ',';
        appendNumber(out, r.statics.reactionZ[i]);
        out += '\n';
    }
    return out;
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
        json hist = {{"start_N", p.histogram.start}, {"bin_N", p.histogram.binWidth}, {"counts", p.histogram.counts}};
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
                        {"analysis_from_m", p.from},
                        {"analysis_to_m", p.to},
                        {"filter_Hz", p.bands.empty() ? json(nullptr)
                                                      : json::array({p.bands.front().band.low,
                                                                     p.bands.front().band.high})},
                        {"spans", spans},
                        {"histogram", hist}});
    }
    return list;
}

std::string contactCsv(const post::ContactAnalysis& c) {
    std::string out = "t";
    for (const post::PantographAnalysis& p : c.pantographs) {
        out += "," + p.name + ".x," + p.name + ".F_raw," + p.name + ".F_filtered," + p.name + ".head_z," + p.name +
               ".y";
        for (std::size_t b = 1; b < p.bands.size(); ++b) {
            char label[64];
            std::snprintf(label, sizeof label, ".F_%g-%gHz", p.bands[b].band.low, p.bands[b].band.high);
            out += "," + p.name + label;
        }
        if (p.wireNames.size() > 1) {
            for (const std::string& w : p.wireNames) {
                out += "," + p.name + ".F." + w;
            }
        }
    }
    out += '\n';
    for (std::size_t k = 0; k < c.time.size(); ++k) {
        appendNumber(out, c.time[k]);
        for (const post::PantographAnalysis& p : c.pantographs) {
            const double values[] = {p.position[k], p.rawForce[k],
                                     p.bands.empty() ? p.meanForce[k] : p.bands.front().force[k], p.headHeight[k]};
            for (double v : values) {
                out += ',';
                appendNumber(out, v);
            }
            out += ',';
            if (std::isfinite(p.lateral[k])) {
                appendNumber(out, p.lateral[k]);
            }
            for (std::size_t b = 1; b < p.bands.size(); ++b) {
                out += ',';
                appendNumber(out, p.bands[b].force[k]);
            }
            if (p.wireNames.size() > 1) {
                for (const auto& wf : p.wireForce) {
                    out += ',';
                    appendNumber(out, wf[k]);
                }
            }
        }
        out += '\n';
    }
    return out;
}

std::string upliftCsv(const post::ContactAnalysis& c) {
    std::string out = "section,support,x,wire,max_uplift_mm\n";
    for (const SupportUplift& u : c.supportUplift) {
        out += u.section + ',' + std::to_string(u.support + 1) + ',';
        appendNumber(out, u.x);
        out += ',' + u.wire + ',';
        appendNumber(out, 1000.0 * u.maxUplift);
        out += '\n';
    }
    return out;
}

std::string psdCsv(const post::ContactAnalysis& c) {
    std::string out = "pantograph,f_Hz,psd_N2_per_Hz\n";
    for (const post::PantographAnalysis& p : c.pantographs) {
        for (std::size_t i = 0; i < p.psd.frequency.size(); ++i) {
            out += p.name + ',';
            appendNumber(out, p.psd.frequency[i]);
            out += ',';
            appendNumber(out, p.psd.value[i]);
            out += '\n';
        }
    }
    return out;
}

} // namespace

void writeResults(const Model& model, const JobResult& result, const std::filesystem::path& dir) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) {
        throw IoError("cannot create output folder " + dir.string() + ": " + ec.message());
    }
    json summary;
    summary["program"] = {{"name", "catenary-studio"}, {"version", CATENARY_VERSION}};
    summary["model"] = model.name;
    summary["mesh"] = {{"nodes", result.mesh.nodes.size()},
                       {"elements", result.mesh.elements.size()},
                       {"wires", result.mesh.wires.size()},
                       {"droppers", result.mesh.droppers.size()}};
    summary["static"] = staticJson(model, result);
    writeFileAtomically(dir / "static_nodes.csv", nodesCsv(result));
    writeFileAtomically(dir / "static_droppers.csv", droppersCsv(model, result));
    writeFileAtomically(dir / "static_spans.csv", spansCsv(model, result));
    writeFileAtomically(dir / "static_supports.csv", supportsCsv(model, result));
    std::string elasticity = "wire,x,elasticity_mm_per_N\n";
    for (const ElasticityCurve& c : result.elasticity) {
        for (std::size_t i = 0; i < c.x.size(); ++i) {
            elasticity += c.wire + ',';
            appendNumber(elasticity, c.x[i]);
            elasticity += ',';
            appendNumber(elasticity, 1000.0 * c.elasticity[i]);
            elasticity += '\n';
        }
    }
    writeFileAtomically(dir / "static_elasticity.csv", elasticity);
    if (result.dynamics) {
        const DynamicResult& d = *result.dynamics;
        summary["run"] = {{"dofs", d.dofs},
                          {"bandwidth", d.bandwidth},
                          {"steps", d.steps},
                          {"time_step_s", d.timeStep},
                          {"simulated_s", d.simulated},
                          {"wall_s", d.wallSeconds},
                          {"real_time_factor", d.wallSeconds > 0 ? d.simulated / d.wallSeconds : 0.0},
                          {"integrator", integratorJson(d)},
                          {"plane", model.dynamics.plane == Plane::Vertical ? "vertical" : "3d"},
                          {"factorizations", d.factorizations},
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
            summary["train"] = {{"speed_km_h", model.train.speed * 3.6}, {"pantographs", model.train.pantographs.size()}};
            writeFileAtomically(dir / "contact.csv", contactCsv(*result.contact));
            writeFileAtomically(dir / "uplift.csv", upliftCsv(*result.contact));
            writeFileAtomically(dir / "psd.csv", psdCsv(*result.contact));
        }
        writeFileAtomically(dir / "probes.csv", probesCsv(d));
        writeFileAtomically(dir / "snapshots.csv", snapshotsCsv(d));
    }
    // Files of an earlier job in the same folder that this one does not write would mix two runs
    // (a static job after a dynamic one, the GUI saving into an old folder, a sweep's case folder).
    std::vector<const char*> stale;
    if (!result.dynamics) {
        stale.insert(stale.end(), {"probes.csv", "snapshots.csv"});
    }
    if (!result.contact) {
        stale.insert(stale.end(), {"contact.csv", "uplift.csv", "psd.csv"});
    }
    for (const char* name : stale) {
        std::filesystem::remove(dir / name, ec); // absent is fine
    }
    // The summary goes last: its presence marks a complete set of results.
    writeFileAtomically(dir / "summary.json", summary.dump(2) + "\n");
}

} // namespace catenary
