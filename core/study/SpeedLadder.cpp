#include "study/SpeedLadder.h"

#include "io/ModelError.h"
#include "io/ModelIO.h"
#include "run/Job.h"
#include "util/Csv.h"
#include "util/Units.h"

#include <nlohmann/json.hpp>

#include <cmath>

namespace catenary::study {

namespace {

std::vector<std::string> failedCriteria(const post::DesignAssessment& a) {
    std::vector<std::string> failed;
    for (const post::CriterionResult& row : a.rows) {
        if (row.verdict == post::Verdict::Failed) {
            failed.push_back(row.label + " (" + row.subject + ")");
        }
    }
    return failed;
}

// The value of `quantity` for pantograph `subject` in the assessment, NaN when absent.
double valueOf(const post::DesignAssessment& a, const std::string& criterion, const std::string& subject) {
    for (const post::CriterionResult& row : a.rows) {
        if (row.criterion == criterion && row.subject == subject) {
            return row.value;
        }
    }
    return std::nan("");
}

} // namespace

SpeedLadder runSpeedLadder(const Model& model, const std::vector<double>& speedsKmh, const post::CriteriaSpec& criteria,
                           const post::DesignChoice& choice, ProgressObserver* observer) {
    if (model.train.pantographs.empty() || !(model.train.speed > 0.0)) {
        throw Error("the model needs a train with pantographs and a speed for a speed ladder");
    }
    if (speedsKmh.empty()) {
        throw Error("the speed ladder needs at least one speed");
    }
    for (std::size_t i = 0; i < speedsKmh.size(); ++i) {
        if (!(speedsKmh[i] > 0.0) || (i > 0 && !(speedsKmh[i] > speedsKmh[i - 1]))) {
            throw Error("the speeds of the ladder must be positive and increasing");
        }
    }
    post::checkDesignChoice(criteria, choice);
    SpeedLadder ladder;
    for (const double v : speedsKmh) {
        Model m = model;
        m.train.speed = metresPerSecondFromKmPerHour(v);
        m.dynamics.duration = model.dynamics.duration * model.train.speed / m.train.speed; // the same stretch
        validateModel(m); // a speed the model cannot take (time step, sampling) is refused with its key
        const JobResult result = runJob(m, true, observer);
        if (!result.contact) {
            throw Error("the run at " + std::to_string(v) + " km/h has no contact analysis");
        }
        SpeedStep step;
        step.speedKmh = v;
        step.duration = m.dynamics.duration;
        step.assessment = post::assessDesign(criteria, post::designInputs(m, *result.contact), choice);
        step.failed = failedCriteria(step.assessment);
        const bool failed = !step.failed.empty();
        ladder.steps.push_back(std::move(step));
        if (failed) {
            ladder.firstFailureKmh = v;
            break;
        }
        ladder.fitUpToKmh = v;
    }
    return ladder;
}

std::string speedLadderCsv(const SpeedLadder& ladder) {
    std::vector<std::string> pantographs;
    if (!ladder.steps.empty()) {
        for (const post::CriterionResult& row : ladder.steps.front().assessment.rows) {
            if (row.criterion == "mean_force_upper") {
                pantographs.push_back(row.subject);
            }
        }
    }
    std::vector<std::string> header{"speed_km_h", "duration_s", "verdict", "passed", "failed", "not_assessed"};
    for (const std::string& p : pantographs) {
        header.push_back(p + " Fm_N");
        header.push_back(p + " sigma_N");
        header.push_back(p + " Fm_minus_3sigma_N");
    }
    header.push_back("failed_criteria");
    CsvWriter csv;
    for (const std::string& h : header) {
        csv.field(h);
    }
    csv.endRow();
    for (const SpeedStep& s : ladder.steps) {
        const post::DesignAssessment& a = s.assessment;
        csv.field(s.speedKmh).field(s.duration).field(s.failed.empty() ? "met" : "failed");
        csv.field(a.count(post::Verdict::Passed)).field(a.count(post::Verdict::Failed));
        csv.field(a.count(post::Verdict::NotAssessed));
        for (const std::string& p : pantographs) {
            csv.field(valueOf(a, "mean_force_upper", p)).field(valueOf(a, "std_max", p));
            csv.field(valueOf(a, "statistical_minimum", p));
        }
        std::string failed;
        for (const std::string& f : s.failed) {
            failed += (failed.empty() ? "" : "; ") + f;
        }
        csv.field(failed).endRow();
    }
    return csv.take();
}

std::string speedLadderJson(const SpeedLadder& ladder) {
    nlohmann::ordered_json j = nlohmann::ordered_json::object();
    if (ladder.fitUpToKmh) { // absent keys, not null: what is not known is left out
        j["fit_up_to_km_h"] = *ladder.fitUpToKmh;
    }
    if (ladder.firstFailureKmh) {
        j["first_failure_km_h"] = *ladder.firstFailureKmh;
    }
    nlohmann::ordered_json steps = nlohmann::ordered_json::array();
    for (const SpeedStep& s : ladder.steps) {
        steps.push_back({{"speed_km_h", s.speedKmh},
                         {"duration_s", s.duration},
                         {"met", s.failed.empty()},
                         {"failed_criteria", s.failed},
                         {"assessment", nlohmann::ordered_json::parse(post::toJson(s.assessment))}});
    }
    j["steps"] = std::move(steps);
    return j.dump(2) + "\n";
}

} // namespace catenary::study
