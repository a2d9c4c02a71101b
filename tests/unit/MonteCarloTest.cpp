// Random (Monte Carlo) studies: the study file's distributions, the samples as pure functions of
// (seed, sample, parameter), the distribution table with its percentiles and in-range shares, and
// resuming a study from the result records of its finished cases.
#include "io/ModelError.h"
#include "study/CaseRecord.h"
#include "study/DistributionTable.h"
#include "study/Sampling.h"
#include "study/Study.h"
#include "study/SweepReport.h"
#include "study/SweepRunner.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

using namespace catenary;
using namespace catenary::study;
namespace fs = std::filesystem;

namespace {

const fs::path kSweepDir = fs::path(CATENARY_SOURCE_DIR) / "tests" / "sweep";

std::string randomStudy(const std::string& parameters, const std::string& sampling = R"("samples": 4, "seed": 7)") {
    return R"({"format": "catenary-studio-study", "version": 1, "model": "tiny-model.json", "mode": "random", )" +
           sampling + R"(, "parameters": )" + parameters + "}";
}

std::string errorOf(const std::string& text, bool prepare = false) {
    try {
        const StudySpec spec = parseStudy(text, kSweepDir);
        if (prepare) {
            prepareStudy(spec);
        }
    } catch (const ModelError& e) {
        return e.what();
    }
    return "(no error)";
}

std::string pathOf(const std::string& text, bool prepare = false) {
    const std::string message = errorOf(text, prepare);
    return message.substr(0, message.find(':'));
}

std::vector<double> draws(const std::string& distribution, std::size_t n, bool integer = false) {
    const StudySpec spec = parseStudy(randomStudy(R"([{"path": "/a", "distribution": )" + distribution + "}]"),
                                      kSweepDir);
    std::vector<double> values;
    for (std::size_t k = 0; k < n; ++k) {
        values.push_back(*drawValue(*spec.parameters[0].distribution, 99, k, 0, integer).number);
    }
    return values;
}

std::string withoutWallColumn(const std::string& csv) {
    // sweep.csv: wall_s is the second-last column; the status (last) never holds a comma here.
    std::istringstream in(csv);
    std::string line, out;
    while (std::getline(in, line)) {
        const auto last = line.rfind(',');
        const auto wall = line.rfind(',', last - 1);
        out += line.substr(0, wall) + line.substr(last) + "\n";
    }
    return out;
}

} // namespace

TEST(MonteCarlo, StudyErrorsNameTheJsonPath) {
    EXPECT_EQ(errorOf(randomStudy(R"([{"path": "/train/speed_km_h", "distribution": {"kind": "normal", "mean": 300, "sd": -1}}])")),
              "/parameters/0/distribution/sd: must be greater than 0 (got -1)");
    EXPECT_EQ(pathOf(randomStudy(R"([{"path": "/a", "distribution": {"kind": "gauss"}}])")),
              "/parameters/0/distribution/kind");
    EXPECT_EQ(pathOf(randomStudy(R"([{"path": "/a", "distribution": {"kind": "normal", "mean": 1}}])")),
              "/parameters/0/distribution/sd");
    EXPECT_EQ(pathOf(randomStudy(R"([{"path": "/a", "distribution": {"kind": "normal", "mean": 1, "sd": 1, "to": 2}}])")),
              "/parameters/0/distribution/to");
    EXPECT_EQ(pathOf(randomStudy(R"([{"path": "/a", "distribution": {"kind": "uniform", "from": 2, "to": 2}}])")),
              "/parameters/0/distribution/to");
    EXPECT_EQ(pathOf(randomStudy(R"([{"path": "/a", "distribution": {"kind": "lognormal", "mu": 1, "sigma": 0}}])")),
              "/parameters/0/distribution/sigma");
    EXPECT_EQ(pathOf(randomStudy(R"([{"path": "/a", "distribution": 3}])")), "/parameters/0/distribution");
    EXPECT_EQ(pathOf(randomStudy(R"([{"path": "/a", "values": [1, 2]}])")), "/parameters/0/values");
    EXPECT_EQ(pathOf(randomStudy(R"([{"path": "/a"}])")), "/parameters/0");
    EXPECT_EQ(pathOf(randomStudy(R"([{"path": "/a", "distribution": {"kind": "seed"}}])", R"("seed": 1)")), "/samples");
    EXPECT_EQ(pathOf(randomStudy(R"([{"path": "/a", "distribution": {"kind": "seed"}}])", R"("samples": 0, "seed": 1)")),
              "/samples");
    EXPECT_EQ(pathOf(randomStudy(R"([{"path": "/a", "distribution": {"kind": "seed"}}])", R"("samples": 2)")), "/seed");
    EXPECT_EQ(pathOf(randomStudy(R"([{"path": "/a", "distribution": {"kind": "seed"}}])", R"("samples": 2, "seed": -3)")),
              "/seed");
    // Grid and zip studies take no distribution, samples or seed.
    const std::string grid = R"({"format": "catenary-studio-study", "version": 1, "model": "tiny-model.json", )";
    EXPECT_EQ(pathOf(grid + R"("parameters": [{"path": "/a", "distribution": {"kind": "seed"}, "values": [1]}]})"),
              "/parameters/0/distribution");
    EXPECT_EQ(pathOf(grid + R"("samples": 3, "parameters": [{"path": "/a", "values": [1]}]})"), "/samples");
    // Fields the model does not have or that hold no number, found when the samples are drawn.
    EXPECT_EQ(pathOf(randomStudy(R"([{"path": "/dynamics/integrator", "distribution": {"kind": "seed"}}])"), true),
              "/parameters/0/path");
    EXPECT_EQ(pathOf(randomStudy(R"([{"path": "/train/speed", "distribution": {"kind": "seed"}}])"), true),
              "/parameters/0/path");
    EXPECT_EQ(pathOf(randomStudy(R"([{"path": "/statics/max_iterations", "distribution": {"kind": "uniform", "from": 2.2, "to": 2.8}}])"),
                     true),
              "/parameters/0/distribution");
}

TEST(MonteCarlo, SamplesArePureFunctionsOfSeedSampleAndParameter) {
    EXPECT_NE(unitUniform(1, 2, 3), unitUniform(1, 3, 2));
    EXPECT_NE(unitUniform(1, 2, 3), unitUniform(2, 2, 3));

    const StudySpec spec = loadStudy(kSweepDir / "tiny-random-study.json");
    const PreparedStudy a = prepareStudy(spec);
    const PreparedStudy b = prepareStudy(spec);
    ASSERT_EQ(a.cases.size(), 5u);
    // Pinned: a change of the generator would silently change every study and its resumption.
    EXPECT_EQ(a.spec.parameters[0].values[0].json, "208.716206");
    EXPECT_EQ(a.spec.parameters[1].values[0].json, "46595.409");
    EXPECT_EQ(a.spec.parameters[2].values[0].json, "1117647932");
    EXPECT_EQ(a.spec.parameters[0].values[4].json, "206.584662");
    for (std::size_t p = 0; p < 3; ++p) {
        for (std::size_t k = 0; k < 5; ++k) {
            EXPECT_EQ(a.spec.parameters[p].values[k].json, b.spec.parameters[p].values[k].json);
        }
    }
    // More samples with the same seed extend the fewer: sample k does not depend on the count.
    StudySpec more = spec;
    more.samples = 9;
    const PreparedStudy c = prepareStudy(more);
    EXPECT_EQ(c.studyHash, a.studyHash);
    for (std::size_t k = 0; k < 5; ++k) {
        EXPECT_EQ(c.cases[k].modelHash, a.cases[k].modelHash);
        EXPECT_EQ(c.spec.parameters[0].values[k].json, a.spec.parameters[0].values[k].json);
    }
    StudySpec reseeded = spec;
    reseeded.seed += 1;
    const PreparedStudy d = prepareStudy(reseeded);
    EXPECT_NE(d.studyHash, a.studyHash);
    EXPECT_NE(d.spec.parameters[0].values[0].json, a.spec.parameters[0].values[0].json);

    // The speed is a number near 200 km/h; the seed an integer of the integer field.
    for (std::size_t k = 0; k < 5; ++k) {
        EXPECT_NEAR(a.cases[k].model.train.speed * 3.6, 200.0, 5.0 * 5.0);
        const std::string& seed = a.spec.parameters[2].values[k].json;
        EXPECT_EQ(seed.find_first_not_of("0123456789"), std::string::npos) << seed;
        EXPECT_GE(std::stoll(seed), 0);
        EXPECT_LE(std::stoll(seed), kMaxDrawnSeed);
        ASSERT_TRUE(a.cases[k].model.geometryDeviations);
        EXPECT_EQ(a.cases[k].model.geometryDeviations->seed, std::stoll(seed));
    }
    EXPECT_NE(a.spec.parameters[2].values[0].json, a.spec.parameters[2].values[1].json);
    EXPECT_NE(a.cases[0].modelHash, a.cases[1].modelHash);
}

TEST(MonteCarlo, NormalQuantileMatchesTheCdf) {
    EXPECT_NEAR(normalQuantile(0.5), 0.0, 1e-12);
    EXPECT_NEAR(normalQuantile(0.975), 1.959963984540054, 3e-9);
    EXPECT_NEAR(normalQuantile(0.001), -3.090232306167814, 4e-9);
    EXPECT_NEAR(normalQuantile(1e-10), -6.361340902404056, 1e-8);
    for (double p = 1e-12; p < 1.0; p = p < 0.01 ? p * 3.0 : p + 0.0137) {
        const double x = normalQuantile(p);
        // A relative error of 1.2e-9 in x moves the CDF by at most pdf(x) * 1.2e-9 * |x|.
        const double pdf = std::exp(-0.5 * x * x) / std::sqrt(2.0 * M_PI);
        EXPECT_NEAR(normalCdf(x), p, 1.5e-9 * pdf * std::max(1.0, std::abs(x)) + 1e-15) << "p = " << p;
    }
}

TEST(MonteCarlo, DrawnDistributionsHaveTheirMoments) {
    constexpr std::size_t n = 20000;
    const SampleSummary normal = summarize(draws(R"({"kind": "normal", "mean": 300, "sd": 5})", n));
    EXPECT_NEAR(normal.mean, 300.0, 0.12); // 3 standard errors: 3 * 5 / sqrt(n)
    EXPECT_NEAR(normal.std, 5.0, 0.08);
    EXPECT_NEAR(normal.p95 - normal.p5, 2.0 * 1.6449 * 5.0, 0.3);

    const SampleSummary uniform = summarize(draws(R"({"kind": "uniform", "from": 2, "to": 4})", n));
    EXPECT_GE(uniform.min, 2.0);
    EXPECT_LE(uniform.max, 4.0);
    EXPECT_NEAR(uniform.mean, 3.0, 0.013);
    EXPECT_NEAR(uniform.std, 2.0 / std::sqrt(12.0), 0.01);

    const SampleSummary lognormal = summarize(draws(R"({"kind": "lognormal", "mu": 0, "sigma": 0.5})", n));
    EXPECT_GT(lognormal.min, 0.0);
    EXPECT_NEAR(lognormal.p50, 1.0, 0.02);                       // the median is exp(mu)
    EXPECT_NEAR(lognormal.mean, std::exp(0.125), 0.015);        // exp(mu + sigma^2 / 2)

    // Truncated to [1, 2]: mean (pdf(1) - pdf(2)) / (cdf(2) - cdf(1)) = 1.38325.
    const SampleSummary truncated =
        summarize(draws(R"({"kind": "truncated_normal", "mean": 0, "sd": 1, "from": 1, "to": 2})", n));
    EXPECT_GE(truncated.min, 1.0);
    EXPECT_LE(truncated.max, 2.0);
    EXPECT_NEAR(truncated.mean, 1.38325, 0.01);
    // Far in the tail the samples still spread over the interval (mean 8 + 1/8 approximately).
    const SampleSummary tail =
        summarize(draws(R"({"kind": "truncated_normal", "mean": 0, "sd": 1, "from": 8, "to": 9})", n));
    EXPECT_GE(tail.min, 8.0);
    EXPECT_LE(tail.max, 9.0);
    EXPECT_NEAR(tail.mean, 8.12, 0.02);

    // An integer field: rounded normal samples, evenly drawn integers of [from, to].
    const std::vector<double> dice = draws(R"({"kind": "uniform", "from": 0.5, "to": 6.5})", 6000, true);
    std::array<int, 7> counts{};
    for (const double v : dice) {
        ASSERT_EQ(v, std::round(v));
        ASSERT_GE(v, 1.0);
        ASSERT_LE(v, 6.0);
        ++counts[static_cast<std::size_t>(v)];
    }
    for (int face = 1; face <= 6; ++face) {
        EXPECT_NEAR(counts[face], 1000, 100) << face; // about 3 standard deviations
    }
    for (const double v : draws(R"({"kind": "normal", "mean": 100, "sd": 10})", 100, true)) {
        EXPECT_EQ(v, std::round(v));
    }
}

TEST(MonteCarlo, PercentilesInterpolateBetweenOrderStatistics) {
    // Type 7: h = (n - 1) p. For 1, 2, 3, 4, 10: P5 at h = 0.2 -> 1.2; P50 at 2 -> 3; P95 at 3.8 -> 4 + 0.8 * 6.
    const SampleSummary s = summarize({10.0, 3.0, 1.0, 4.0, 2.0});
    EXPECT_EQ(s.count, 5u);
    EXPECT_NEAR(s.p5, 1.2, 1e-12);
    EXPECT_NEAR(s.p50, 3.0, 1e-12);
    EXPECT_NEAR(s.p95, 8.8, 1e-12);
    EXPECT_NEAR(s.mean, 4.0, 1e-12);
    EXPECT_NEAR(s.std, std::sqrt(50.0 / 4.0), 1e-12); // n - 1 in the denominator
    EXPECT_EQ(s.min, 1.0);
    EXPECT_EQ(s.max, 10.0);
    // Two values: P5 at h = 0.05 -> 10.5; P95 -> 19.5.
    const SampleSummary two = summarize({20.0, 10.0});
    EXPECT_NEAR(two.p5, 10.5, 1e-12);
    EXPECT_NEAR(two.p95, 19.5, 1e-12);
    EXPECT_NEAR(percentile({1.0, 2.0, 3.0, 4.0}, 0.25), 1.75, 1e-12);
    const SampleSummary one = summarize({5.0, std::nan("")});
    EXPECT_EQ(one.count, 1u);
    EXPECT_EQ(one.p5, 5.0);
    EXPECT_EQ(one.p95, 5.0);
    EXPECT_TRUE(std::isnan(one.std));
    EXPECT_TRUE(std::isnan(summarize({}).p50));
}

TEST(MonteCarlo, DistributionTableWithRangeShares) {
    const PreparedStudy study = prepareStudy(loadStudy(kSweepDir / "tiny-study.json")); // 180, 200, 220 km/h
    std::vector<CaseResult> results;
    for (const StudyCase& c : study.cases) {
        CaseResult r;
        r.number = c.number;
        r.ok = c.number != 3; // case 3 failed: left out
        r.status = r.ok ? "ok" : "static analysis failed";
        if (r.ok) {
            const double mean = 100.0 + 10.0 * static_cast<double>(c.number); // 110, 120
            r.pantographs.push_back({study.pantographs.front(), mean, 20.0, mean + 60.0, mean - 60.0, 200.0, 30.0, 0.5});
            r.maxUpliftAtSupports = 0.001 * static_cast<double>(c.number); // 1 and 2 mm
        }
        results.push_back(r);
    }
    post::RangeSpec ranges;
    ranges.name = "test ranges";
    ranges.cases["200 km/h"] = {{"mean_N", {115.0, 125.0}}, {"max_uplift_at_supports_mm", {0.0, 1.5}}};
    ranges.cases["other"] = {{"mean_N", {100.0, 112.0}}};

    // By train speed: only case 2 (200 km/h) has a range.
    DistributionTable table = distributionTable(study, results, {&ranges, ""});
    EXPECT_EQ(table.succeeded, 2u);
    ASSERT_EQ(table.rows.size(), 11u); // 7 statistics of the pantograph, the uplift, the uniformity (3)
    EXPECT_EQ(table.rows[8].summary.count, 0u); // these results have no uniformity
    const DistributionRow& mean = table.rows[0];
    EXPECT_EQ(mean.quantity, "mean_N");
    EXPECT_EQ(mean.summary.count, 2u);
    EXPECT_NEAR(mean.summary.mean, 115.0, 1e-12);
    EXPECT_NEAR(mean.summary.std, std::sqrt(50.0), 1e-12);
    EXPECT_NEAR(mean.summary.p95, 119.5, 1e-12);
    EXPECT_EQ(mean.assessed, 1u);
    EXPECT_EQ(mean.inRange, 1u);
    EXPECT_EQ(mean.rangeCase, "200 km/h");
    const DistributionRow& uplift = table.rows[7];
    EXPECT_EQ(uplift.pantograph, "");
    EXPECT_EQ(uplift.quantity, "max_uplift_at_supports_mm");
    EXPECT_NEAR(uplift.summary.max, 2.0, 1e-12);
    EXPECT_EQ(uplift.assessed, 1u);
    EXPECT_EQ(uplift.inRange, 0u); // 2 mm > 1.5 mm
    EXPECT_EQ(table.rows[1].assessed, 0u); // no range for std_N

    // One case for all: 110 N is inside [100, 112], 120 N is not.
    table = distributionTable(study, results, {&ranges, "other"});
    EXPECT_EQ(table.rows[0].assessed, 2u);
    EXPECT_EQ(table.rows[0].inRange, 1u);
    const std::string csv = distributionCsv(table);
    EXPECT_EQ(csv.rfind("pantograph,quantity,cases,mean,std,min,p5,p50,p95,max,range_case,range_lo,range_hi,assessed,"
                        "in_range_percent\n", 0), 0u) << csv;
    EXPECT_NE(csv.find("\npantograph,mean_N,2,115,"), std::string::npos) << csv;
    EXPECT_NE(csv.find(",other,100,112,2,50\n"), std::string::npos) << csv;
    const auto json = nlohmann::json::parse(distributionJson(table));
    EXPECT_EQ(json["rows"][0]["range"]["in_range_percent"], 50.0);
    EXPECT_TRUE(json["rows"][7]["pantograph"].is_null());
    const std::string md = distributionMarkdown(table);
    EXPECT_NE(md.find("| pantograph | Mean contact force Fm (N) | 2 | 115.0 |"), std::string::npos) << md;
    EXPECT_NE(md.find("50.0 % of 2"), std::string::npos) << md;

    // Without ranges the share columns stay empty.
    const std::string plain = distributionCsv(distributionTable(study, results));
    EXPECT_NE(plain.find("\npantograph,mean_N,2,115,7.0710678118654755,110,110.5,115,119.5,120,,,,,\n"),
              std::string::npos) << plain;
}

TEST(MonteCarlo, ResumeTakesFinishedCasesFromTheirRecords) {
    const PreparedStudy study = prepareStudy(loadStudy(kSweepDir / "tiny-random-study.json"));
    const fs::path whole = fs::temp_directory_path() / "catenary-mc-whole";
    const fs::path parts = fs::temp_directory_path() / "catenary-mc-parts";
    fs::remove_all(whole);
    fs::remove_all(parts);
    const std::vector<std::size_t> all{0, 1, 2, 3, 4};
    const std::vector<CaseResult> uninterrupted = runCases(study, all, 2, whole);

    // An interrupted run: cases 1 and 4 finished; case 3 left its folder but a damaged record.
    writeStudyMarker(study, parts);
    runCases(study, {0, 3}, 2, parts);
    ASSERT_TRUE(fs::exists(parts / "case-001" / kCaseRecordName));
    fs::create_directories(parts / "case-003");
    std::ofstream(parts / "case-003" / kCaseRecordName) << "{\"format\": \"catenary-studio-case-res";
    EXPECT_NO_THROW(checkResumable(study, parts));
    const ResumeSplit split = splitForResume(study, all, parts);
    ASSERT_EQ(split.taken.size(), 2u);
    EXPECT_EQ(split.toRun, (std::vector<std::size_t>{1, 2, 4}));
    std::vector<CaseResult> resumed = runCases(study, split.toRun, 2, parts);
    resumed.insert(resumed.end(), split.taken.begin(), split.taken.end());

    EXPECT_EQ(withoutWallColumn(sweepCsv(study, resumed)), withoutWallColumn(sweepCsv(study, uninterrupted)));
    EXPECT_EQ(distributionCsv(distributionTable(study, resumed)),
              distributionCsv(distributionTable(study, uninterrupted)));
    EXPECT_EQ(splitForResume(study, all, parts).toRun.size(), 0u); // now every case has its record

    // Another seed: a different study, refused; its cases match none of the records either.
    StudySpec other = study.spec;
    other.seed += 1;
    for (ParameterSpec& p : other.parameters) {
        p.values.clear();
    }
    const PreparedStudy different = prepareStudy(other);
    try {
        checkResumable(different, parts);
        FAIL() << "a different study was accepted";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("different study"), std::string::npos) << e.what();
    }
    EXPECT_EQ(splitForResume(different, all, parts).toRun.size(), 5u);
    fs::remove_all(whole);
    fs::remove_all(parts);
}
