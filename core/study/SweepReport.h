#pragma once
// The summary outputs of a sweep: sweep.csv, sweep.json, sweep.md and sweep.svg (mean and
// mean +- 3 sigma of the first pantograph against the first parameter), written atomically.

#include "study/Study.h"

#include <filesystem>
#include <string>
#include <vector>

namespace catenary::study {

// `results` holds one entry per case of the study, in any order.
std::string sweepCsv(const PreparedStudy& study, const std::vector<CaseResult>& results);
std::string sweepJson(const PreparedStudy& study, const std::vector<CaseResult>& results);
std::string sweepMarkdown(const PreparedStudy& study, const std::vector<CaseResult>& results);
std::string sweepSvg(const PreparedStudy& study, const std::vector<CaseResult>& results);

void writeSweepOutputs(const PreparedStudy& study, const std::vector<CaseResult>& results,
                       const std::filesystem::path& outDir);

} // namespace catenary::study
