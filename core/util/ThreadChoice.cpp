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

constexpr int kProbeCalls = 16;
// Calls that open a probe untimed, one on each side: the first two-thread call of a run starts
// the thread pool, and one after a long serial stretch wakes a sleeping thread (measured: 3-5
// times the later calls).
constexpr int kWarmupCalls = 2;
constexpr int kFirstInterval = 2048;
constexpr int kRetryInterval = 128; // after a slow two-thread window
constexpr int kLongestInterval = 32768;
constexpr int kWindowCalls = 32;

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
    m_managed = false;
    const StepThreads mode = stepThreads();
    if (mode == StepThreads::Two) {
        two = secondThreadAvailable();
    } else if (mode == StepThreads::Auto && secondThreadAvailable()) {
        m_managed = true;
        if (m_probeLeft < 0 || (m_probeLeft == 0 && m_sinceProbe >= m_interval)) {
            m_probeLeft = kProbeCalls + kWarmupCalls;
            m_one.clear();
            m_two.clear();
        }
        if (m_probeLeft > 0) {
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
    if (!m_managed) {
        return;
    }
    if (m_probeLeft > 0) {
        if (m_probeLeft <= kProbeCalls) {
            (two ? m_two : m_one).push_back(seconds);
        }
        if (--m_probeLeft == 0) {
            decide();
        }
        return;
    }
    if (!two) {
        return;
    }
    m_windowSum += seconds;
    if (++m_windowCalls == kWindowCalls) {
        if (m_windowSum / kWindowCalls > m_baselineOne) {
            // The second core got busy (or a disturbance passed): one thread, and a new probe
            // soon rather than after the whole interval, which may be the rest of a short run.
            m_useTwo = false;
            m_sinceProbe = 0;
            m_interval = kRetryInterval;
        }
        m_windowSum = 0.0;
        m_windowCalls = 0;
    }
}

void ThreadChoice::decide() {
    m_baselineOne = median(m_one);
    double sumTwo = 0.0;
    for (double t : m_two) {
        sumTwo += t;
    }
    const double meanTwo = m_two.empty() ? 0.0 : sumTwo / static_cast<double>(m_two.size());
    const bool two = meanTwo < 0.95 * m_baselineOne;
    // Back off while one thread keeps winning: a probe on a busy core costs its stalls.
    m_interval = two || m_interval == 0 ? kFirstInterval : std::min(2 * m_interval, kLongestInterval);
    m_useTwo = two;
    m_sinceProbe = 0;
    m_windowSum = 0.0;
    m_windowCalls = 0;
}

} // namespace catenary
