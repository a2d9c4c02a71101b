// The guard the time loop runs under: subnormal results are zero inside it, and the thread's
// floating-point state is as before after it.
#include "util/FlushDenormals.h"

#include <gtest/gtest.h>
#include <limits>

using namespace catenary;

namespace {
// Through volatile, so that the compiler cannot fold the products at compile time.
double scaled(double a, double b) {
    volatile double x = a;
    volatile double y = b;
    return x * y;
}
} // namespace

TEST(FlushDenormals, SubnormalsAreZeroInsideAndBackAfter) {
    const double tiny = std::numeric_limits<double>::min(); // 2.2e-308, the smallest normal
    ASSERT_GT(scaled(tiny, 0.5), 0.0) << "subnormals should exist outside the guard";
    {
        const FlushDenormals flush;
#if defined(__SSE2__)
        EXPECT_EQ(scaled(tiny, 0.5), 0.0);
        EXPECT_EQ(scaled(tiny, 1.0), tiny) << "normal numbers are unaffected";
#endif
        {
            const FlushDenormals nested; // a nested guard restores the outer state, not the default
        }
#if defined(__SSE2__)
        EXPECT_EQ(scaled(tiny, 0.5), 0.0);
#endif
    }
    EXPECT_GT(scaled(tiny, 0.5), 0.0);
    EXPECT_EQ(scaled(tiny, 0.5), tiny / 2.0);
}
