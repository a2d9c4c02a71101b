#pragma once
// The distribution of every statistic over the successful cases of a study (Monte Carlo mostly):
// per pantograph and statistic the mean, standard deviation, min, P5, P50, P95 and max, and, with
// accepted ranges, the share of the cases inside the range. Written as distribution.csv, .json and
// .md (docs/output-format.md).

#include "post/Assessment.h"
#include "study/Study.h"

#include <cstddef>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

namespace catenary::study {

// The p-quantile (0 <= p <= 1) of sorted values by linear interpolation between order statistics
// (Hyndman and Fan type 7, the default of R and NumPy): h = (n - 1) p, x[floor h] + (h - floor h)
// (x[floor h + 1] - x[floor h]) with 0-based x. NaN for no values.
double percentile(const std::vector<double>& sorted, double p);

struct SampleSummary {
    std::size_t count = 0;
    double mean = std::numeric_limits<double>::quiet_NaN();
    double std = std::numeric_limits<double>::quiet_NaN(); // sample standard deviation (n - 1); NaN for n < 2
    double min = std::numeric_limits<double>::quiet_NaN();
    double p5 = std::numeric_limits<double>::quiet_NaN();
    double p50 = std::numeric_limits<double>::quiet_NaN();
    double p95 = std::numeric_limits<double>::quiet_NaN();
    double max = std::numeric_limits<double>::quiet_NaN();
};
SampleSummary summarize(std::vector<double> values); // NaN values are left out

struct DistributionRow {
    std::string pantograph; // empty for the uplift at the supports (one value per case)
    std::string quantity;   // a name of post::kQuantities: "mean_N", ..., "max_uplift_at_supports_mm"
    SampleSummary summary;
    std::vector<double> values; // per successful case with the value, in case order
    // With ranges: the cases with a range for this quantity and those inside it ([lo, hi] included).
    std::size_t assessed = 0;
    std::size_t inRange = 0;
    std::string rangeCase; // the ranges case when all assessed cases share one, "several" otherwise
    double lo = std::numeric_limits<double>::quiet_NaN();
    double hi = std::numeric_limits<double>::quiet_NaN();
};

// The share of the judged cases that meet one design criterion for one subject.
struct CriterionShare {
    std::string criterion, subject, label;
    std::string quantity, relation, unit; // of the limit
    std::size_t passed = 0, failed = 0, notAssessed = 0;
    double limitMin = std::numeric_limits<double>::quiet_NaN(); // the limits over the assessed cases
    double limitMax = std::numeric_limits<double>::quiet_NaN();
    std::size_t assessed() const { return passed + failed; }
};

struct DistributionTable {
    std::string title;       // "Distribution over 5 of 5 cases (mode random)"
    std::size_t cases = 0;   // in the study
    std::size_t succeeded = 0;
    std::string rangesName;  // empty: no ranges
    // per pantograph its 7 statistics, then the uplift and the elasticity uniformity (worst u,
    // worst e_max/e_min, mean u; pantograph empty)
    std::vector<DistributionRow> rows;
    // With design criteria (PreparedStudy::criteria): per criterion and subject, then the cases
    // meeting all of them.
    std::string criteriaName; // empty: the study was not judged
    std::string caseWord = "cases"; // "samples" for a random study
    std::vector<CriterionShare> criteria;
    std::size_t judged = 0, met = 0; // cases judged; of those, meeting every assessed criterion
};

struct RangesChoice {
    const post::RangeSpec* ranges = nullptr; // none: no shares
    std::string caseName;                    // empty: the case matching each case's train speed
};

// `results` holds one entry per case (any order); failed cases are left out.
DistributionTable distributionTable(const PreparedStudy& study, const std::vector<CaseResult>& results,
                                    const RangesChoice& ranges = {});

std::string distributionCsv(const DistributionTable& table);
std::string distributionJson(const DistributionTable& table);
std::string distributionMarkdown(const DistributionTable& table); // with criteriaMarkdown at its end
// The criteria shares: "σ at most ... | P | sigma <= 27 to 31 N | 62 of 64 samples (96.9 %) | 2 | 0"
// (empty without criteria); distribution_criteria.csv.
std::string criteriaMarkdown(const DistributionTable& table);
std::string criteriaCsv(const DistributionTable& table);
// distribution.csv, .json, .md and, with criteria, distribution_criteria.csv.
void writeDistributionOutputs(const DistributionTable& table, const std::filesystem::path& outDir);

} // namespace catenary::study
