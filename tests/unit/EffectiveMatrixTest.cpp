// The effective matrix and its factorizations (core/dynamics/EffectiveMatrix).

#include "dynamics/EffectiveMatrix.h"

#include "io/ModelError.h"
#include "util/ThreadChoice.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace catenary;

namespace {

// A chain of n nodes with z DOFs only (springs k between neighbours, mass m on the diagonal).
struct Chain {
    DofMap dofs;
    BandMatrix M, K;
    std::vector<double> C;
    explicit Chain(int n) : M(n, 1), K(n, 1), C(static_cast<std::size_t>(n), 0.5) {
        dofs.count = n;
        dofs.bandwidth = 1;
        for (int i = 0; i < n; ++i) {
            dofs.index.push_back({-1, -1, i});
            M.add(i, i, 2.0);
            K.add(i, i, i == 0 || i == n - 1 ? 3000.0 : 2000.0);
            if (i + 1 < n) {
                K.add(i, i + 1, -1000.0);
            }
        }
    }
};

Eigen::Matrix3d verticalBlock(double k) {
    Eigen::Matrix3d b = Eigen::Matrix3d::Zero();
    b(2, 2) = k;
    return b;
}

std::vector<double> solve(EffectiveMatrix& s, std::vector<double> b) {
    s.solveInPlace(b.data());
    return b;
}

} // namespace

TEST(EffectiveMatrix, AssemblesTheWeightedSumAndSolves) {
    const Chain c(12);
    EffectiveMatrix s(12, 1, LinearSolverKind::Band);
    s.assemble(c.M, 1.5, c.K, 1e-4, c.C, 0.01);
    EXPECT_EQ(s.factorizations(), 1);
    EXPECT_NEAR(s.matrix().at(3, 3), 1.5 * 2.0 + 1e-4 * 2000.0 + 0.01 * 0.5, 1e-15);
    EXPECT_NEAR(s.matrix().at(3, 4), 1e-4 * -1000.0, 1e-15);
    std::vector<double> b(12, 1.0);
    const std::vector<double> x = solve(s, b);
    std::vector<double> back(12, 0.0);
    s.matrix().multiply(x.data(), back.data());
    for (std::size_t i = 0; i < b.size(); ++i) {
        EXPECT_NEAR(back[i], b[i], 1e-12);
    }
}

// The sparse LDL^T baseline solves the same matrix; switching does not count as a factorization.
TEST(EffectiveMatrix, SparseBaselineAgreesWithTheBandFactor) {
    const Chain c(30);
    EffectiveMatrix s(30, 1, LinearSolverKind::Band);
    s.assemble(c.M, 1.0, c.K, 1e-3, c.C, 0.0);
    std::vector<double> b(30);
    for (std::size_t i = 0; i < b.size(); ++i) {
        b[i] = std::sin(static_cast<double>(i));
    }
    const std::vector<double> band = solve(s, b);
    s.setKind(LinearSolverKind::SparseLdlt);
    EXPECT_EQ(s.factorizations(), 1);
    const std::vector<double> sparse = solve(s, b);
    for (std::size_t i = 0; i < b.size(); ++i) {
        EXPECT_NEAR(sparse[i], band[i], 1e-13);
    }
    // The unit column of either factor is S^-1 e_d over its range.
    for (const LinearSolverKind kind : {LinearSolverKind::SparseLdlt, LinearSolverKind::Band}) {
        s.setKind(kind);
        const SparseColumn col = s.unitColumn(7, 1e-20);
        std::vector<double> e(30, 0.0);
        e[7] = 1.0;
        const std::vector<double> full = solve(s, e);
        ASSERT_LE(col.first, 7);
        ASSERT_GE(col.last, 7);
        for (int i = col.first; i <= col.last; ++i) {
            EXPECT_NEAR(col.values[static_cast<std::size_t>(i - col.first)], full[static_cast<std::size_t>(i)], 1e-15);
        }
    }
}

// A dropper's change touches S from its first DOF on: refactorizing from there gives the same
// solution as factorizing the whole matrix again.
TEST(EffectiveMatrix, PartialRefactorizationEqualsAFreshOne) {
    const Chain c(40);
    EffectiveMatrix partial(40, 1, LinearSolverKind::Band), fresh(40, 1, LinearSolverKind::Band);
    partial.assemble(c.M, 1.0, c.K, 1e-3, c.C, 0.0);
    fresh.assemble(c.M, 1.0, c.K, 1e-3, c.C, 0.0);
    const std::uint64_t before = partial.version();
    partial.addLinkBlock(c.dofs, 25, 26, verticalBlock(500.0), 1e-3);
    fresh.addLinkBlock(c.dofs, 25, 26, verticalBlock(500.0), 1e-3);
    partial.factorize(25);
    fresh.factorize();
    EXPECT_NE(partial.version(), before);
    EXPECT_EQ(partial.factorizations(), 2);
    const std::vector<double> b(40, 1.0);
    const std::vector<double> x1 = solve(partial, b), x2 = solve(fresh, b);
    for (std::size_t i = 0; i < b.size(); ++i) {
        EXPECT_NEAR(x1[i], x2[i], 1e-14);
    }
}

TEST(EffectiveMatrix, RefusesAMatrixThatIsNotPositiveDefinite) {
    Chain c(5);
    EffectiveMatrix s(5, 1, LinearSolverKind::Band);
    EXPECT_THROW(s.assemble(c.M, -1.0, c.K, 0.0, c.C, 0.0), Error);
}

// A batch of unit columns (on two threads where the choice picks them, here forced) is the same
// bits as the columns solved one by one, for a band long enough to be split.
TEST(EffectiveMatrix, BatchOfUnitColumnsEqualsSingleOnes) {
    const int n = 8000;
    const Chain c(n);
    for (const StepThreads threads : {StepThreads::One, StepThreads::Two}) {
        const StepThreadsOfThisThread fixed(threads);
        EffectiveMatrix s(n, 1, LinearSolverKind::Band);
        s.assemble(c.M, 1.0, c.K, 1e-3, c.C, 0.0);
        const std::vector<int> dofs = {3, 4000, 4001, n - 2, 17};
        const std::vector<SparseColumn> batch = s.unitColumns(dofs, 1e-20);
        ASSERT_EQ(batch.size(), dofs.size());
        for (std::size_t i = 0; i < dofs.size(); ++i) {
            const SparseColumn single = s.unitColumn(dofs[i], 1e-20);
            EXPECT_EQ(batch[i].first, single.first);
            EXPECT_EQ(batch[i].last, single.last);
            EXPECT_EQ(batch[i].values, single.values) << "column of DOF " << dofs[i];
            EXPECT_LT(single.last - single.first, n / 4) << "the column did not decay";
        }
    }
}

// A split band (n >= 4096): a link toggled in the first half, at the interface and in the second
// half is refactorized (both factors side by side on two threads, or one after the other) to a
// factor that solves like a fresh one, with the same bits on one thread and on two.
TEST(EffectiveMatrix, SplitRefactorizationEqualsAFreshOneOnOneOrTwoThreads) {
    const int n = 9000;
    const Chain c(n);
    const std::vector<double> b(static_cast<std::size_t>(n), 1.0);
    std::vector<double> byThreads[2];
    for (const StepThreads threads : {StepThreads::One, StepThreads::Two}) {
        const StepThreadsOfThisThread fixed(threads);
        EffectiveMatrix partial(n, 1, LinearSolverKind::Band), fresh(n, 1, LinearSolverKind::Band);
        partial.assemble(c.M, 1.0, c.K, 1e-3, c.C, 0.0);
        fresh.assemble(c.M, 1.0, c.K, 1e-3, c.C, 0.0);
        std::vector<double> x;
        for (const int node : {1200, n / 2 - 1, n / 2, 7000, n - 2}) {
            partial.addLinkBlock(c.dofs, node, node + 1, verticalBlock(500.0), 1e-3);
            fresh.addLinkBlock(c.dofs, node, node + 1, verticalBlock(500.0), 1e-3);
            partial.factorize(node, node + 1);
            fresh.factorize();
            x = solve(partial, b);
            const std::vector<double> y = solve(fresh, b);
            double worst = 0.0;
            for (std::size_t i = 0; i < b.size(); ++i) {
                worst = std::max(worst, std::abs(x[i] - y[i]));
            }
            EXPECT_LT(worst, 1e-14) << "link at node " << node;
        }
        byThreads[threads == StepThreads::Two ? 1 : 0] = x;
    }
    EXPECT_EQ(byThreads[0], byThreads[1]);
}
