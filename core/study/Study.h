#pragma once
// Parameter studies ("sweeps"): a study file names a model and the values of some of its fields
// (JSON pointers into the model's canonical JSON); every combination (grid) or every position
// (zip) of the values is a case, or (random) every sample drawn from the parameters'
// distributions. All cases are built and validated before any computing.
// Study file format: docs/user-guide.md, "Parameter studies".

#include "model/Model.h"
#include "post/DesignCriteria.h"

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <stop_token>
#include <string>
#include <string_view>
#include <vector>

namespace catenary::study {

inline constexpr int kStudyFormatVersion = 1;
inline constexpr const char* kStudyFormatName = "catenary-studio-study";

enum class StudyMode { Grid, Zip, Random };
std::string modeName(StudyMode mode); // "grid", "zip", "random"

// The distribution of a parameter of a random study (Monte Carlo); see study/Sampling.h.
enum class DistributionKind { Normal, Uniform, Lognormal, TruncatedNormal, Seed };
struct Distribution {
    DistributionKind kind = DistributionKind::Normal;
    double mean = 0.0, sd = 0.0;  // normal, truncated_normal
    double from = 0.0, to = 0.0;  // uniform; the bounds of truncated_normal
    double mu = 0.0, sigma = 0.0; // lognormal: mean and standard deviation of ln x
    std::string json;             // compact JSON text as given, for the outputs and the study's identity
};

// One value of a parameter, kept as JSON text so that strings ("trapezoidal") and booleans can
// be swept as well as numbers.
struct ParameterValue {
    std::string json;             // compact JSON text of the value: 250, "trapezoidal", true
    std::optional<double> number; // set for numbers
    std::string label() const;    // for tables: the number, or a string without its quotes
};

struct ParameterSpec {
    std::string path;                   // JSON pointer into the canonical model JSON
    std::vector<ParameterValue> values; // at least one; random: one per sample, filled by prepareStudy
    std::optional<Distribution> distribution; // random mode only (then always set)
};

// The study file's "criteria": the design criteria each case is judged against (post/DesignCriteria).
struct StudyCriteria {
    std::string file;         // as given: a path (resolved against the study file's folder) or a bundled name
    post::DesignChoice choice; // supply, variant, uplift allowance
};

struct StudySpec {
    std::filesystem::path model; // resolved against the study file's folder
    std::vector<ParameterSpec> parameters;
    StudyMode mode = StudyMode::Grid;
    std::size_t samples = 0; // random: the number of cases
    std::uint64_t seed = 0;  // random: the study's seed
    std::optional<StudyCriteria> criteria; // none: the cases are not judged against design criteria
};

// Throws ModelError naming the JSON path of the first problem ("/parameters/1/range/step: ...").
// A relative model path is resolved against baseDir.
StudySpec parseStudy(const std::string& jsonText, const std::filesystem::path& baseDir);
StudySpec loadStudy(const std::filesystem::path& file); // IoError when the file cannot be read
// One distribution object ({"kind": "normal", "mean": 300, "sd": 5}) as the study file gives it;
// errors name `path` and the key (the Study page builds its distributions this way).
Distribution parseDistribution(const std::string& jsonText, const std::string& path);

// Value index per parameter, one entry per case. Grid: the last parameter varies fastest.
// Zip: all parameters need the same number of values (else ModelError at /parameters/i/values).
// Random: case k takes the k-th value (sample) of every parameter.
std::vector<std::vector<std::size_t>> expandCases(const StudySpec& spec);

// The canonical JSON text of `canonicalModel` (serializeModel output) with each pointer set to
// its value. Throws ModelError at /parameters/i/path when a pointer is malformed or names no
// existing field.
std::string applyParameters(const std::string& canonicalModel, const std::vector<std::string>& paths,
                            const std::vector<std::string>& jsonValues);

struct StudyCase {
    std::size_t number = 0;              // 1-based; the output folder is caseFolder(number)
    std::vector<std::size_t> valueIndex; // per parameter
    Model model;
    std::uint64_t modelHash = 0; // of the case's model JSON: a result record must match it (--resume)
};

struct PreparedStudy {
    StudySpec spec; // random: with the sampled values
    Model base;
    std::vector<StudyCase> cases;
    std::vector<std::string> pantographs; // names, from the base model
    std::size_t folderDigits = 3;
    // The base model, the mode, the seed and every parameter's values or distribution, not the
    // number of samples: a random study with more samples extends one with fewer.
    std::uint64_t studyHash = 0;
    // Set with setStudyCriteria: every finished case is judged against them (judgeCase).
    std::shared_ptr<const post::CriteriaSpec> criteria;
    post::DesignChoice choice;
};

// Loads the model and builds and validates every case (random: draws the samples first; an
// integer field gets integers, a field that is no number is refused at /parameters/i/path). Throws ModelError: a case whose model
// does not load is reported as "case N (/train/speed_km_h = 0): /train/speed_km_h: ...".
PreparedStudy prepareStudy(const StudySpec& spec);
// The same for a model in memory (e.g. the open, possibly unsaved document); spec.model is only
// its name in the outputs and is not read.
PreparedStudy prepareStudy(const StudySpec& spec, const Model& base);

std::string caseFolder(const PreparedStudy& study, std::size_t number); // "case-001"



struct PantographRow {
    std::string name;
    double mean = 0.0, std = 0.0, statMax = 0.0, statMin = 0.0, max = 0.0, min = 0.0; // N
    double contactLossPercent = 0.0;
};

// The line's elasticity uniformity over the spans of the analysis section (post/ElasticityUniformity).
struct LineUniformity {
    double worstU = 0.0;     // the largest u = (e_max - e_min) / (e_max + e_min) of a span
    double worstRatio = 0.0; // the largest e_max / e_min of a span (infinity when some e_min is 0)
    double meanU = 0.0;      // u averaged over the spans
    int spans = 0;           // spans assessed
};

// One row of a case's design assessment: which criterion, for what, and its verdict.
struct CriterionOutcome {
    std::string criterion; // a name of post::kCriteria
    std::string subject;   // pantograph, contact wire or "line"
    std::string label;     // the criterion's label in the criteria file
    post::Verdict verdict = post::Verdict::NotAssessed;
    double value = 0.0; // NaN when not available
    double limit = 0.0; // NaN when there is none
    std::string relation, unit, quantity;
};

struct CaseResult {
    std::size_t number = 0;
    bool ok = false;
    std::string status;                   // "ok" or the error message
    double wallSeconds = 0.0;
    std::vector<PantographRow> pantographs; // empty when failed or without a train
    std::optional<double> maxUpliftAtSupports; // m
    std::optional<LineUniformity> uniformity;  // none when failed or no span has an elasticity
    std::vector<CriterionOutcome> criteria;    // empty when the study has no criteria (or the case failed)
};

// Runs one case and, when outDir is not empty, writes its results to outDir/case-NNN and, as the
// last step, its result record (study/CaseRecord.h; removed when the case fails). Never
// throws for a failing case: the error message goes to status. A stop request ends the run at
// the solver's next check with status kCancelledStatus (and no folder).
inline constexpr const char* kCancelledStatus = "cancelled";
CaseResult runCase(const PreparedStudy& study, const StudyCase& studyCase, const std::filesystem::path& outDir,
                   std::stop_token stop = {});

// Compact text form of a result (JSON), to pass results between processes and in the records.
// decodeResult is strict: throws catenary::Error naming the key of a missing or mistyped value.
std::string encodeResult(const CaseResult& result);
CaseResult decodeResult(const std::string& text);

// FNV-1a, 64 bits: the fingerprint of a study, a case's model text and a folder's model.json.
std::uint64_t hashOfText(std::string_view text, std::uint64_t hash = 0xcbf29ce484222325ULL);

// Checks the choice (catenary::Error for an unknown supply or variant) and
// keeps both in the study; its cases are then judged.
void setStudyCriteria(PreparedStudy& study, const post::CriteriaSpec& criteria, const post::DesignChoice& choice);
// Fills result.criteria from the case's statistics (its speed, pantographs, support uplift and
// contact wires) when the study has criteria and the case succeeded; clears it otherwise. The
// verdicts follow from the record alone: a resumed study judges its taken cases again.
void judgeCase(const PreparedStudy& study, CaseResult& result);

// The criteria rows over the results (criterion and subject, in the order of first appearance):
// the columns of the study tables.
struct CriterionColumn {
    std::string criterion, subject, label;
};
std::vector<CriterionColumn> criterionColumns(const std::vector<CaseResult>& results);
const CriterionOutcome* outcomeOf(const CaseResult& result, const CriterionColumn& column); // nullptr: none
// A judged case's verdict: "met" (none failed, some passed), "failed", "not assessed" (none
// could be); empty when the case was not judged.
std::string caseVerdict(const CaseResult& result);

} // namespace catenary::study
