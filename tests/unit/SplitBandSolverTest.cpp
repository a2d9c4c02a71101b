#include "fem/SplitBandSolver.h"

#include "unit/BandTestMatrices.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>
#include <vector>

using catenary::BandCholesky;
using catenary::BandMatrix;
using catenary::SplitBandSolver;
using catenary::test::wireLikeSpd;

namespace {

double maxAbs(const Eigen::VectorXd& v) {
    return v.lpNorm<Eigen::Infinity>();
}

// Residual |A x - b| relative to |b|.
double relativeResidual(const BandMatrix& a, const Eigen::VectorXd& x, const Eigen::VectorXd& b) {
    Eigen::VectorXd ax(b.size());
    a.multiply(x.data(), ax.data());
    return maxAbs(ax - b) / maxAbs(b);
}

// A dropper-like change: a positive semidefinite 4 x 4 block at `first`, scaled by `sign`.
void addLink(BandMatrix& a, int first, double sign) {
    const int dofs[4] = {first, first + 3, first + 5, first + 8};
    const double w[4] = {0.8, -0.4, -0.8, 0.4};
    for (int p = 0; p < 4; ++p) {
        for (int q = p; q < 4; ++q) {
            a.add(dofs[p], dofs[q], sign * w[p] * w[q]);
        }
    }
}

} // namespace

TEST(SplitBandSolver, SplitsOnlyBandsLongEnoughForTwoHalves) {
    EXPECT_FALSE(SplitBandSolver::worthSplitting(SplitBandSolver::kMinRows - 1, 9));
    EXPECT_TRUE(SplitBandSolver::worthSplitting(SplitBandSolver::kMinRows, 9));
    EXPECT_FALSE(SplitBandSolver::worthSplitting(100000, 0)); // diagonal: nothing to split
}

// The two-sided solve is the ordinary one up to round-off, for the bandwidths of the unrolled
// kernels and of the run-time fallback, with even and odd sizes (the halves differ by one row).
TEST(SplitBandSolver, SolvesLikeTheOrdinaryFactorToRoundOff) {
    for (const int kd : {1, 4, 9, 14, 17}) {
        for (const int n : {SplitBandSolver::kMinRows, 5001, 20000}) {
            const BandMatrix a = wireLikeSpd(n, kd, static_cast<unsigned>(n + kd));
            BandCholesky top;
            ASSERT_EQ(top.factorize(a), 0);
            SplitBandSolver split;
            ASSERT_EQ(split.factorize(a, top), 0);
            const Eigen::VectorXd b = Eigen::VectorXd::Random(n);
            Eigen::VectorXd ordinary = b, twoSided = b;
            top.solveInPlace(ordinary.data());
            split.solveInPlace(top, twoSided.data(), false);
            EXPECT_LT(maxAbs(twoSided - ordinary), 1e-12 * maxAbs(ordinary)) << "kd " << kd << ", n " << n;
            EXPECT_LT(relativeResidual(a, twoSided, b), 1e-13) << "kd " << kd << ", n " << n;
        }
    }
}

// One thread or two: the same operations in the same order, so the same bits (this is what
// lets the automatic choice change threads during a run without changing its results).
TEST(SplitBandSolver, OneThreadAndTwoGiveTheSameBits) {
    const int n = 30011, kd = 14;
    const BandMatrix a = wireLikeSpd(n, kd, 3);
    BandCholesky top;
    ASSERT_EQ(top.factorize(a), 0);
    SplitBandSolver split;
    ASSERT_EQ(split.factorize(a, top), 0);
    const Eigen::VectorXd b = Eigen::VectorXd::Random(n);
    Eigen::VectorXd serial = b, parallel = b, automatic = b;
    split.solveInPlace(top, serial.data(), false);
    split.solveInPlace(top, parallel.data(), true);
    const catenary::StepThreadsOfThisThread automaticThreads(catenary::StepThreads::Auto);
    for (int i = 0; i < 40; ++i) { // through the probe and past it
        automatic = b;
        split.solveInPlace(top, automatic.data());
    }
    EXPECT_EQ(maxAbs(serial - parallel), 0.0);
    EXPECT_EQ(maxAbs(serial - automatic), 0.0);
    EXPECT_EQ(split.parallelSolves() + split.serialSolves(), 42);
}

// After a local change in the first half, at the interface, in the second half and near the
// end, refactorizing both halves gives the solution of a fresh factorization of the new matrix.
TEST(SplitBandSolver, RefactorizingAfterALocalChangeEqualsAFreshFactorization) {
    const int n = 20000, kd = 14;
    BandMatrix a = wireLikeSpd(n, kd, 7);
    BandCholesky top;
    ASSERT_EQ(top.factorize(a), 0);
    SplitBandSolver split;
    ASSERT_EQ(split.factorize(a, top), 0);
    const int m = split.rowsFirstHalf();
    const Eigen::VectorXd b = Eigen::VectorXd::Random(n);
    for (const int first : {3000, m - 5, m + 3, m + kd + 2, n - 400, n - 9}) {
        for (const double sign : {0.9, -0.9}) { // taut, then slack again
            addLink(a, first, sign);
            ASSERT_EQ(top.refactorize(a, first, first + 8), 0);
            ASSERT_EQ(split.refactorize(a, top, first, first + 8), 0);
            BandCholesky freshTop;
            ASSERT_EQ(freshTop.factorize(a), 0);
            SplitBandSolver fresh;
            ASSERT_EQ(fresh.factorize(a, freshTop), 0);
            Eigen::VectorXd x = b, y = b;
            split.solveInPlace(top, x.data(), false);
            fresh.solveInPlace(freshTop, y.data(), false);
            EXPECT_LT(maxAbs(x - y), 1e-14 * maxAbs(y)) << "change at " << first;
            EXPECT_LT(relativeResidual(a, x, b), 1e-13) << "change at " << first;
        }
    }
    // A change from a column to the end (lastColumn < 0).
    a.add(n - 100, n - 100, 0.5);
    ASSERT_EQ(top.refactorize(a, n - 100), 0);
    ASSERT_EQ(split.refactorize(a, top, n - 100, -1), 0);
    Eigen::VectorXd x = b;
    split.solveInPlace(top, x.data(), false);
    EXPECT_LT(relativeResidual(a, x, b), 1e-13);
}
