#pragma once
// "Up to which speed does this line meet the design criteria with this pantograph?": the model
// run at increasing train speeds, each judged against the criteria (post/DesignCriteria), stopping
// at the first speed that fails. Every run covers the same stretch of line as the model's own
// (its duration scaled by the speed ratio); the rest of the model is unchanged.

#include "model/Model.h"
#include "post/DesignCriteria.h"
#include "util/Progress.h"

#include <optional>
#include <string>
#include <vector>

namespace catenary::study {

struct SpeedStep {
    double speedKmh = 0.0;
    double duration = 0.0; // s, of this run
    post::DesignAssessment assessment;
    std::vector<std::string> failed; // labels of the failed criteria (with their subject)
};

struct SpeedLadder {
    std::vector<SpeedStep> steps;      // in increasing speed, up to and including the first failure
    std::optional<double> fitUpToKmh;  // the highest speed below the first failure (none: the first failed)
    std::optional<double> firstFailureKmh; // none: every speed met the criteria
};

// Throws catenary::Error for speeds that are not positive and increasing, a model without a
// train, or a choice the criteria cannot take (checkDesignChoice); a run that fails throws too.
SpeedLadder runSpeedLadder(const Model& model, const std::vector<double>& speedsKmh, const post::CriteriaSpec& criteria,
                           const post::DesignChoice& choice, ProgressObserver* observer = nullptr);

// speed_km_h, duration_s, verdict, passed, failed, not_assessed, then Fm, sigma and Fm - 3 sigma of
// each pantograph, failed criteria.
std::string speedLadderCsv(const SpeedLadder& ladder);
std::string speedLadderJson(const SpeedLadder& ladder);

} // namespace catenary::study
