#include "util/ThreadChoice.h"

#include <algorithm>
#include <atomic>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace catenary {

namespace {

std::atomic<StepThreads> s_threads{StepThreads::Auto};
thread_local int t_threads = -1; // a StepThreadsOfThisThread's choice, -1: none

// A probe times this many calls, alternating; then the faster choice holds for a while.
constexpr int kProbeCalls = 16;
constexpr int kCallsBetweenProbes = 2048;

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[v.size() / 2];
}

} // namespace

void setStepThreads(StepThreads threads) {
    s_threads = threads;
}
StepThreads stepThreads() {
    return t_threads >= 0 ? static_cast<StepThreads>(t_threads) : s_threads.load();
}

StepThreadsOfThisThread::StepThreadsOfThisThread(StepThreads threads) : m_saved(t_threads) {
    t_threads = static_cast<int>(threads);
}
StepThreadsOfThisThread::~StepThreadsOfThisThread() {
    t_threads = m_saved;
}

bool secondThreadAvailable() {
#ifdef _OPENMP
    return omp_get_max_threads() >= 2 && !omp_in_parallel();
#else
    return false;
#endif
}

bool ThreadChoice::nextUsesTwo() {
    ++m_runs;
    bool two = false;
    m_probing = false;
    const StepThreads mode = stepThreads();
    if (mode == StepThreads::Two) {
        two = secondThreadAvailable();
    } else if (mode == StepThreads::Auto && secondThreadAvailable()) {
        if (m_probeLeft < 0 || (m_probeLeft == 0 && m_sinceProbe >= kCallsBetweenProbes)) {
            m_probeLeft = kProbeCalls;
            m_one.clear();
            m_two.clear();
        }
        if (m_probeLeft > 0) {
            m_probing = true;
            two = m_probeLeft % 2 == 0;
        } else {
            ++m_sinceProbe;
            two = m_useTwo;
        }
    }
    if (two) {
        ++m_twoThreadRuns;
    }
    return two;
}

void ThreadChoice::record(bool two, double seconds) {
    (two ? m_two : m_one).push_back(seconds);
    if (--m_probeLeft == 0) {
        // Two threads only when clearly faster: the median is robust to a call the scheduler
        // interrupted, and the 5 % margin covers what the timing does not see (waking a thread).
        m_useTwo = median(m_two) < 0.95 * median(m_one);
        m_sinceProbe = 0;
    }
}

} // namespace catenary
