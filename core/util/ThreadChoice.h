#pragma once
// One thread or two for a piece of work repeated every time step (the split solve, the band
// products of the right-hand side). Two threads pay only on an idle second core and large enough
// work; a busy core (another job, a sweep's other case) makes them several times slower. So the
// default is to time both now and then during the run and keep the faster one. The work must
// give the same bits on one thread as on two, so that the choice never changes a result.
#include <chrono>
#include <cstdint>
#include <vector>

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

class ThreadChoice {
public:
    // Runs work(twoThreads) with the threads stepThreads() asks for (Auto: probing and timing).
    template <class Work> void run(Work&& work) {
        const bool two = nextUsesTwo();
        if (!m_probing) {
            work(two);
            return;
        }
        const auto t0 = std::chrono::steady_clock::now();
        work(two);
        record(two, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    std::int64_t runs() const { return m_runs; }
    std::int64_t twoThreadRuns() const { return m_twoThreadRuns; }

private:
    bool nextUsesTwo();
    void record(bool two, double seconds);

    bool m_probing = false; // the current call is timed
    int m_probeLeft = -1;   // timed calls left in this probe (-1: none started yet)
    int m_sinceProbe = 0;
    bool m_useTwo = false;
    std::vector<double> m_one, m_two; // s, this probe's timings
    std::int64_t m_runs = 0, m_twoThreadRuns = 0;
};

} // namespace catenary
