#include "util/ThreadChoice.h"

#include <gtest/gtest.h>

using catenary::StepThreads;
using catenary::StepThreadsOfThisThread;
using catenary::ThreadChoice;

namespace {

// Feeds `calls` calls whose times come from `seconds(two, call)`; returns how many used two.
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
        feed(faster, 16, [](bool two, int) { return two ? 0.5e-3 : 1e-3; }); // the probe
        EXPECT_EQ(feed(faster, 100, [](bool two, int) { return two ? 0.5e-3 : 1e-3; }), 100);
    }
    {
        ThreadChoice slower;
        feed(slower, 16, [](bool two, int) { return two ? 1.2e-3 : 1e-3; });
        EXPECT_EQ(feed(slower, 100, [](bool, int) { return 1e-3; }), 0);
    }
    {
        // Mostly fast, but one call in eight waits 10 ms for a busy core: the mean decides.
        ThreadChoice stalls;
        feed(stalls, 16, [](bool two, int i) { return two ? (i == 0 ? 10e-3 : 0.4e-3) : 1e-3; });
        EXPECT_EQ(feed(stalls, 100, [](bool, int) { return 1e-3; }), 0);
    }
    {
        // A single preempted one-thread call does not make two threads look faster.
        ThreadChoice preempted;
        feed(preempted, 16, [](bool two, int i) { return two ? 1.1e-3 : (i == 1 ? 10e-3 : 1e-3); });
        EXPECT_EQ(feed(preempted, 100, [](bool, int) { return 1e-3; }), 0);
    }
    {
        // Two threads win the probe, then the other core gets busy: back to one within a window.
        ThreadChoice busy;
        feed(busy, 16, [](bool two, int) { return two ? 0.5e-3 : 1e-3; });
        EXPECT_EQ(feed(busy, 200, [](bool two, int) { return two ? 3e-3 : 1e-3; }), 32);
    }
}

TEST(ThreadChoice, ProbesLessOftenWhileOneThreadKeepsWinning) {
    if (!catenary::secondThreadAvailable()) {
        GTEST_SKIP() << "needs a second thread (OpenMP with 2 or more threads)";
    }
    const StepThreadsOfThisThread automatic(StepThreads::Auto);
    ThreadChoice choice;
    auto slowTwo = [](bool two, int) { return two ? 2e-3 : 1e-3; };
    // Probe (8 two-thread calls), 2048 calls, probe, 4096 calls, probe: 24 two-thread calls.
    EXPECT_EQ(feed(choice, 16 + 2048 + 16 + 4096 + 16, slowTwo), 24);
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
