#pragma once
// Runs the cases of a prepared study on a pool of threads, one case per thread at a time (each
// case single-threaded: separate model and solver objects share no state).

#include "study/Study.h"

#include <cstddef>
#include <filesystem>
#include <functional>
#include <stop_token>
#include <vector>

namespace catenary::study {

// Called once per finished case, serialized (never by two threads at once).
using CaseFinished = std::function<void(const CaseResult& result, std::size_t finished, std::size_t total)>;

// Runs the cases with the given 0-based indices into study.cases on `threads` threads (0: the
// hardware concurrency) and returns their results in the order of `indices`. Each case writes
// its folder under outDir (none when outDir is empty). After a stop request no case starts, the
// running ones end at their solver's next check, and every case not finished reports status
// kCancelledStatus (onFinished is called for those that were running only).
std::vector<CaseResult> runCases(const PreparedStudy& study, const std::vector<std::size_t>& indices,
                                 unsigned threads, const std::filesystem::path& outDir,
                                 const CaseFinished& onFinished = {}, std::stop_token stop = {});

// The default number of threads: the hardware concurrency divided among `processes` sharing the
// machine, at least 1.
unsigned defaultThreads(unsigned processes = 1);

} // namespace catenary::study
