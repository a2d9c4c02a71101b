#include "study/SweepRunner.h"

#include "util/ThreadChoice.h"

#include <algorithm>
#include <atomic>
#include <mutex>
#include <thread>

namespace catenary::study {

unsigned defaultThreads(unsigned processes) {
    const unsigned hardware = std::max(1u, std::thread::hardware_concurrency());
    return std::max(1u, hardware / std::max(1u, processes));
}

std::vector<CaseResult> runCases(const PreparedStudy& study, const std::vector<std::size_t>& indices,
                                 unsigned threads, const std::filesystem::path& outDir,
                                 const CaseFinished& onFinished, std::stop_token stop) {
    std::vector<CaseResult> results(indices.size());
    for (std::size_t k = 0; k < indices.size(); ++k) {
        results[k].number = study.cases.at(indices[k]).number; // what a case never started reports
        results[k].status = kCancelledStatus;
    }
    if (indices.empty()) {
        return results;
    }
    if (threads == 0) {
        threads = defaultThreads();
    }
    threads = static_cast<unsigned>(std::min<std::size_t>(threads, indices.size()));

    std::atomic<std::size_t> next{0};
    std::mutex reportMutex;
    std::size_t finished = 0;
    // Threads take the next case as they become free: cases of unequal length balance themselves.
    auto worker = [&] {
        // Cases on several threads keep the cores busy already: their solves stay on one thread.
        const StepThreadsOfThisThread oneThread(threads > 1 ? StepThreads::One : stepThreads());
        for (std::size_t k = next++; k < indices.size() && !stop.stop_requested(); k = next++) {
            CaseResult r = runCase(study, study.cases.at(indices[k]), outDir, stop);
            const std::lock_guard lock(reportMutex);
            results[k] = std::move(r);
            ++finished;
            if (onFinished) {
                onFinished(results[k], finished, indices.size());
            }
        }
    };
    {
        std::vector<std::jthread> pool;
        for (unsigned t = 1; t < threads; ++t) {
            pool.emplace_back(worker);
        }
        worker(); // the calling thread works too
    } // joins
    return results;
}

} // namespace catenary::study
