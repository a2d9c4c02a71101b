#pragma once
// One thread or two for a piece of work repeated every time step (the split solve, the band
// products of the right-hand side). Two threads pay only on an idle second core and large enough
// work; a busy core (another job, a sweep's other case) makes them several times slower. So the
// default is to time both now and then during the run and keep the faster one. The work must
// give the same bits on one thread as on two, so that the choice never changes a result.
#include "util/FlushDenormals.h"

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace catenary {

enum class StepThreads { One, Two, Auto };

// The process's choice (default Auto); while a StepThreadsOfThisThread lives, the calling
// thread's (a sweep's workers keep the cores busy already and use one).
void setStepThreads(StepThreads threads);
StepThreads stepThreads();

class StepThreadsOfThisThread {
public:
    explicit StepThreadsOfThisThread(StepThreads threads);
    ~StepThreadsOfThisThread();
    StepThreadsOfThisThread(const StepThreadsOfThisThread&) = delete;
    StepThreadsOfThisThread& operator=(const StepThreadsOfThisThread&) = delete;

private:
    int m_saved;
};

// True when a parallel region here would get a second thread (OpenMP with 2 or more threads,
// not already inside a parallel region).
bool secondThreadAvailable();

// The choice for one piece of work. Auto: a probe alternates one and two threads over 16 timed
// calls, after one untimed call of each (thread start-up and wake-up); two are kept only when
// their mean time is 5 % below the median of one (stalls of a thread waiting for a busy core
// are what two threads risk, so they count in full; one thread's baseline must not be inflated
// by a single preemption). While two are in use, every 32 calls are checked against that
// baseline, and a window slower than it returns to one at once and probes again after 128
// calls. The probe is repeated after 2048 calls, after twice as many each time it chose one
// again (at most 32 768).
class ThreadChoice {
public:
    template <class Work> void run(Work&& work) {
        const bool two = nextUsesTwo();
        const auto t0 = std::chrono::steady_clock::now();
        work(two);
        record(two, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    // The two halves of run(), for callers that time the work themselves (and the tests).
    bool nextUsesTwo();
    void record(bool two, double seconds);

    std::int64_t runs() const { return m_runs; }
    std::int64_t twoThreadRuns() const { return m_twoThreadRuns; }

private:
    void decide();

    bool m_managed = false; // the current call is Auto's to time
    int m_probeLeft = -1;   // calls left in this probe (-1: none yet)
    int m_sinceProbe = 0;
    int m_interval = 0;     // calls between probes
    bool m_useTwo = false;
    std::vector<double> m_one, m_two; // s, this probe's timings
    double m_baselineOne = 0.0;       // s, median one-thread time of the latest probe
    double m_windowSum = 0.0;         // s, two-thread calls since the last check
    int m_windowCalls = 0;
    std::int64_t m_runs = 0, m_twoThreadRuns = 0;
};

// work(begin, end) over [0, n): on two threads, one half each under the caller's floating-point
// state, or on this one. For element-wise passes, whose values do not depend on the split.
template <class Work> void forHalves(bool twoThreads, std::size_t n, Work&& work) {
#ifdef _OPENMP
    if (twoThreads && n >= 16) {
        const std::size_t mid = n / 2 / 8 * 8; // whole vector registers in the first half
        const unsigned int state = floatControlState();
#pragma omp parallel num_threads(2)
        {
            const AdoptFloatState adopt(state);
            if (omp_get_num_threads() < 2) {
                work(std::size_t{0}, n);
            } else if (omp_get_thread_num() == 0) {
                work(std::size_t{0}, mid);
            } else {
                work(mid, n);
            }
        }
        return;
    }
#endif
    work(std::size_t{0}, n);
}

// work(i, thread) for i in [0, count): on two threads taking every other index (thread 0 the
// even ones), under the caller's floating-point state, or all on this one (thread 0).
template <class Work> void forEachOnTwo(bool twoThreads, std::size_t count, Work&& work) {
#ifdef _OPENMP
    if (twoThreads && count >= 2) {
        const unsigned int state = floatControlState();
#pragma omp parallel num_threads(2)
        {
            const AdoptFloatState adopt(state);
            const int threads = omp_get_num_threads();
            const int thread = omp_get_thread_num();
            for (std::size_t i = static_cast<std::size_t>(thread); i < count; i += static_cast<std::size_t>(threads)) {
                work(i, thread);
            }
        }
        return;
    }
#endif
    for (std::size_t i = 0; i < count; ++i) {
        work(i, 0);
    }
}

} // namespace catenary
