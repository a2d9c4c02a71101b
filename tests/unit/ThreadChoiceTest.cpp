#include "util/ThreadChoice.h"

#include <gtest/gtest.h>

using catenary::StepThreads;
using catenary::StepThreadsOfThisThread;
using catenary::ThreadChoice;

namespace {

// Feeds `calls` calls whose times come from `seconds(two, call)`; returns how many used two.
// A probe: one untimed call on each side, then 16 timed ones (8 on two threads).
constexpr int kProbe = 18;

template <class Time> int feed(ThreadChoice& choice, int calls, Time seconds) {
    int two = 0;
    for (int i = 0; i < calls; ++i) {
        const bool useTwo = choice.nextUsesTwo();
        two += useTwo ? 1 : 0;
        choice.record(useTwo, seconds(useTwo, i));
    }
    return two;
}

} // namespace

// The choice logic with made-up timings (no clock): what it keeps after a probe, how it reacts
// when the second core gets busy, and how often it probes while one thread keeps winning.
TEST(ThreadChoice, KeepsTwoThreadsOnlyWhileTheyAreFaster) {
    if (!catenary::secondThreadAvailable()) {
        GTEST_SKIP() << "needs a second thread (OpenMP with 2 or more threads)";
    }
    const StepThreadsOfThisThread automatic(StepThreads::Auto);
    {
        ThreadChoice faster;
        feed(faster, kProbe, [](bool two, int) { return two ? 0.5e-3 : 1e-3; }); // the probe
        EXPECT_EQ(feed(faster, 100, [](bool two, int) { return two ? 0.5e-3 : 1e-3; }), 100);
    }
    {
        ThreadChoice slower;
        feed(slower, kProbe, [](bool two, int) { return two ? 1.2e-3 : 1e-3; });
        EXPECT_EQ(feed(slower, 100, [](bool, int) { return 1e-3; }), 0);
    }
    {
        // Mostly fast, but one timed call in eight waits 10 ms for a busy core: the mean decides.
        ThreadChoice stalls;
        feed(stalls, kProbe, [](bool two, int i) { return two ? (i == 6 ? 10e-3 : 0.4e-3) : 1e-3; });
        EXPECT_EQ(feed(stalls, 100, [](bool, int) { return 1e-3; }), 0);
    }
    {
        // A single preempted one-thread call does not make two threads look faster.
        ThreadChoice preempted;
        feed(preempted, kProbe, [](bool two, int i) { return two ? 1.1e-3 : (i == 3 ? 10e-3 : 1e-3); });
        EXPECT_EQ(feed(preempted, 100, [](bool, int) { return 1e-3; }), 0);
    }
    {
        // Two threads win the probe, then the other core gets busy: back to one within a window
        // (32 calls), a new probe after 128 calls (9 on two threads), which keeps one.
        ThreadChoice busy;
        feed(busy, kProbe, [](bool two, int) { return two ? 0.5e-3 : 1e-3; });
        EXPECT_EQ(feed(busy, 200, [](bool two, int) { return two ? 3e-3 : 1e-3; }), 32 + 9);
        // The next probe comes 256 calls after that one (22 of them above).
        EXPECT_EQ(feed(busy, 234, [](bool two, int) { return two ? 3e-3 : 1e-3; }), 0);
        EXPECT_EQ(feed(busy, kProbe, [](bool two, int) { return two ? 3e-3 : 1e-3; }), 9);
    }
    {
        // A disturbance slows one window of two threads: back to one, and two again after the
        // next probe, 128 calls later, not after the whole interval.
        ThreadChoice passing;
        feed(passing, kProbe, [](bool two, int) { return two ? 0.5e-3 : 1e-3; });
        EXPECT_EQ(feed(passing, 32, [](bool two, int) { return two ? 3e-3 : 1e-3; }), 32);
        EXPECT_EQ(feed(passing, 128, [](bool two, int) { return two ? 0.5e-3 : 1e-3; }), 0);
        EXPECT_EQ(feed(passing, kProbe + 100, [](bool two, int) { return two ? 0.5e-3 : 1e-3; }), 9 + 100);
    }
    {
        // The probe's first call on two threads starts the thread pool (measured 3-5 times the
        // later calls): untimed, it does not turn two threads down.
        ThreadChoice startUp;
        feed(startUp, kProbe, [](bool two, int i) { return two ? (i == 0 ? 5e-3 : 0.5e-3) : 1e-3; });
        EXPECT_EQ(feed(startUp, 100, [](bool two, int) { return two ? 0.5e-3 : 1e-3; }), 100);
    }
}

TEST(ThreadChoice, ProbesLessOftenWhileOneThreadKeepsWinning) {
    if (!catenary::secondThreadAvailable()) {
        GTEST_SKIP() << "needs a second thread (OpenMP with 2 or more threads)";
    }
    const StepThreadsOfThisThread automatic(StepThreads::Auto);
    ThreadChoice choice;
    auto slowTwo = [](bool two, int) { return two ? 2e-3 : 1e-3; };
    // Probe (9 two-thread calls), 2048 calls, probe, 4096 calls, probe: 27 two-thread calls.
    EXPECT_EQ(feed(choice, kProbe + 2048 + kProbe + 4096 + kProbe, slowTwo), 27);
    EXPECT_EQ(feed(choice, 8192, slowTwo), 0); // the next probe is after 8192 calls
}

TEST(ThreadChoice, FixedChoicesAreKept) {
    ThreadChoice one;
    {
        const StepThreadsOfThisThread fixed(StepThreads::One);
        EXPECT_EQ(feed(one, 50, [](bool two, int) { return two ? 0.1e-3 : 1e-3; }), 0);
    }
    if (catenary::secondThreadAvailable()) {
        ThreadChoice two;
        const StepThreadsOfThisThread fixed(StepThreads::Two);
        EXPECT_EQ(feed(two, 50, [](bool useTwo, int) { return useTwo ? 10e-3 : 1e-3; }), 50);
        EXPECT_EQ(two.twoThreadRuns(), 50);
    }
}
