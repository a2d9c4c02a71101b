#include "fem/BandMatrix.h"
#include "unit/BandTestMatrices.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>
#include <random>
#include <vector>

using catenary::BandCholesky;
using catenary::BandMatrix;
using catenary::test::wireLikeSpd;

namespace {

// A random symmetric positive definite band matrix and its dense copy.
BandMatrix randomSpd(int n, int kd, Eigen::MatrixXd& dense, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    BandMatrix a(n, kd);
    dense = Eigen::MatrixXd::Zero(n, n);
    for (int j = 0; j < n; ++j) {
        for (int i = std::max(0, j - kd); i < j; ++i) {
            const double v = u(rng);
            a.add(i, j, v);
            dense(i, j) += v;
            dense(j, i) += v;
        }
    }
    for (int i = 0; i < n; ++i) {
        const double d = 2.0 * kd + 1.0 + u(rng); // diagonally dominant
        a.add(i, i, d);
        dense(i, i) += d;
    }
    return a;
}

} // namespace

TEST(BandMatrix, StoresSymmetricEntriesAndMultipliesLikeDense) {
    Eigen::MatrixXd dense;
    const BandMatrix a = randomSpd(40, 5, dense, 1);
    for (int i = 0; i < 40; ++i) {
        for (int j = 0; j < 40; ++j) {
            EXPECT_DOUBLE_EQ(a.at(i, j), dense(i, j));
        }
    }
    Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(40, -1.0, 2.0);
    Eigen::VectorXd y(40);
    a.multiply(x.data(), y.data());
    EXPECT_LT((y - dense * x).norm(), 1e-12 * (dense * x).norm());
    Eigen::VectorXd z = Eigen::VectorXd::Ones(40);
    a.multiplyAdd(-2.0, x.data(), z.data());
    EXPECT_LT((z - (Eigen::VectorXd::Ones(40) - 2.0 * dense * x)).norm(), 1e-12 * z.norm());
}

// A product skips the diagonals a storage block holds only zeros on, and reads nothing there;
// the products stay those of the full band, also where a diagonal is zero in one block and not
// in the next (the first rows of a block take their lower terms from the previous block), and
// after an entry is added to a skipped diagonal.
TEST(BandMatrix, ProductsSkipZeroDiagonalsAndStayExact) {
    constexpr int B = BandMatrix::kBlockRows;
    const int n = 3 * B + 77, kd = 6;
    BandMatrix a(n, kd);
    Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(n, n);
    auto put = [&](int i, int j, double v) {
        a.add(i, j, v);
        dense(i, j) += v;
        if (i != j) {
            dense(j, i) += v;
        }
    };
    for (int i = 0; i < n; ++i) {
        put(i, i, 4.0 + 0.001 * i);
        if (i + 4 < n) {
            put(i, i + 4, -0.5 - 1e-4 * i); // diagonal 4 everywhere
        }
    }
    put(B - 2, B - 2 + 6, 0.25); // diagonal 6 only at the end of block 0: rows B + 4 of block 1 need it
    put(2 * B + 10, 2 * B + 12, 0.125); // diagonal 2 in block 2 only
    // diagonals 0, 4 in every block, 6 in block 0 and 2 in block 2
    EXPECT_EQ(a.productBytes(), static_cast<std::size_t>(4 * 2 + 2) * B * sizeof(double));
    Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(n, -1.0, 2.0);
    Eigen::VectorXd y(n);
    a.multiply(x.data(), y.data());
    EXPECT_LT((y - dense * x).norm(), 1e-13 * (dense * x).norm());
    put(3 * B + 5, 3 * B + 5 + 5, 0.375); // a new diagonal after the first product
    a.multiply(x.data(), y.data());
    EXPECT_LT((y - dense * x).norm(), 1e-13 * (dense * x).norm());
    EXPECT_EQ(a.productBytes(), static_cast<std::size_t>(4 * 2 + 3) * B * sizeof(double));
}

TEST(BandMatrix, CholeskySolvesToMachinePrecision) {
    // Every unrolled kd (2..16), the diagonal and the run-time fallback (kd 17, 20); n below,
    // at and above kd, where the solves' head and tail rows meet.
    for (const int kd : {0, 1, 2, 4, 9, 14, 16, 17, 20}) {
        for (const int n : {1, kd, kd + 1, 2 * kd + 3, 200}) {
            if (n < 1) {
                continue;
            }
            Eigen::MatrixXd dense;
            const BandMatrix a = randomSpd(n, std::min(kd, n - 1), dense, 2u + static_cast<unsigned>(kd));
            BandCholesky chol;
            ASSERT_EQ(chol.factorize(a), 0);
            Eigen::MatrixXd b = Eigen::MatrixXd::Random(n, 2); // two right-hand sides at once
            Eigen::MatrixXd x = b;
            chol.solveInPlace(x.data(), 2);
            EXPECT_LT((dense * x - b).norm(), 1e-12 * b.norm()) << "kd " << kd << ", n " << n;
        }
    }
}

TEST(BandMatrix, ReportsTheFirstNonPositivePivot) {
    BandMatrix a(5, 1);
    for (int i = 0; i < 5; ++i) {
        a.add(i, i, 1.0);
    }
    a.add(2, 2, -3.0); // A(2,2) = -2
    BandCholesky chol;
    EXPECT_EQ(chol.factorize(a), 3); // 1-based
    EXPECT_FALSE(chol.valid());
}

TEST(BandMatrix, AddScaledCombinesNarrowerBands) {
    BandMatrix wide(6, 2), narrow(6, 0);
    for (int i = 0; i < 6; ++i) {
        narrow.add(i, i, 2.0);
        wide.add(i, std::min(5, i + 2), 1.0);
    }
    wide.addScaled(0.5, narrow);
    EXPECT_DOUBLE_EQ(wide.at(3, 3), 1.0);
    EXPECT_DOUBLE_EQ(wide.at(1, 3), 1.0);
    EXPECT_DOUBLE_EQ(wide.at(5, 5), 2.0); // its own 1.0 (i = 5 -> (5,5)) plus 0.5 * 2
}

extern "C" void dpbtrf_(const char* uplo, const int* n, const int* kd, double* ab, const int* ldab, int* info);

TEST(BandMatrix, FactorMatchesLapackAndSolvesAcrossBlockBoundaries) {
    // n spans several storage blocks and ends in a partial one; kd = 14 is the 3D catenary's.
    for (const int kd : {1, 9, 14, 20}) {
        const int n = 3 * BandMatrix::kBlockRows + 77;
        Eigen::MatrixXd dense;
        const BandMatrix a = randomSpd(n, kd, dense, 7u + static_cast<unsigned>(kd));
        // The product across block boundaries.
        const Eigen::VectorXd x = Eigen::VectorXd::Random(n);
        Eigen::VectorXd y = Eigen::VectorXd::Zero(n);
        a.multiplyAdd(1.0, x.data(), y.data());
        EXPECT_LT((y - dense * x).norm(), 1e-13 * (dense * x).norm()) << "kd " << kd;
        // LAPACK's factor of the same matrix, upper band storage.
        const int ld = kd + 1;
        std::vector<double> ab(static_cast<std::size_t>(n) * static_cast<std::size_t>(ld), 0.0);
        for (int j = 0; j < n; ++j) {
            for (int i = std::max(0, j - kd); i <= j; ++i) {
                ab[static_cast<std::size_t>(kd + i - j) + static_cast<std::size_t>(j) * static_cast<std::size_t>(ld)] =
                    dense(i, j);
            }
        }
        int info = 0;
        const char uplo = 'U';
        dpbtrf_(&uplo, &n, &kd, ab.data(), &ld, &info);
        ASSERT_EQ(info, 0);
        BandCholesky chol;
        ASSERT_EQ(chol.factorize(a), 0);
        // Same factor => same solution of U^T U x = b as a dense solve with LAPACK's U.
        Eigen::MatrixXd u = Eigen::MatrixXd::Zero(n, n);
        for (int j = 0; j < n; ++j) {
            for (int i = std::max(0, j - kd); i <= j; ++i) {
                u(i, j) = ab[static_cast<std::size_t>(kd + i - j) + static_cast<std::size_t>(j) * static_cast<std::size_t>(ld)];
            }
        }
        const Eigen::VectorXd b = Eigen::VectorXd::Random(n);
        Eigen::VectorXd mine = b;
        chol.solveInPlace(mine.data());
        const Eigen::VectorXd lapack = u.triangularView<Eigen::Upper>().solve(
            u.transpose().triangularView<Eigen::Lower>().solve(b));
        EXPECT_LT((mine - lapack).norm(), 1e-13 * lapack.norm()) << "kd " << kd;
        EXPECT_LT((dense * mine - b).norm(), 1e-12 * b.norm()) << "kd " << kd;
    }
}


// Refactorizing after a local change stops once the new factor is the old one bit for bit over
// kd rows past the change: the solves are then bitwise those of a refactorization to the end,
// and within round-off of a fresh factorization (whose updates from the rows before the change
// are rounded by the kernel, not by the restart).
TEST(BandMatrix, RefactorizingStopsWhereTheFactorIsUnchangedAndEqualsAFullOne) {
    const int n = 20000, kd = 14;
    BandMatrix a = wireLikeSpd(n, kd, 5);
    BandCholesky partial, toTheEnd;
    ASSERT_EQ(partial.factorize(a), 0);
    ASSERT_EQ(toTheEnd.factorize(a), 0);
    EXPECT_EQ(partial.lastRefactorizedColumn(), n - 1);
    const int first = 3000;
    const int dofs[4] = {first, first + 3, first + 5, first + 8};
    const double w[4] = {0.8, -0.4, -0.8, 0.4};
    const Eigen::VectorXd b = Eigen::VectorXd::Random(n);
    for (const double sign : {0.9, -0.9}) { // a dropper going taut, then slack again
        for (int p = 0; p < 4; ++p) {
            for (int q = p; q < 4; ++q) {
                a.add(dofs[p], dofs[q], sign * w[p] * w[q]);
            }
        }
        ASSERT_EQ(partial.refactorize(a, first, first + 8), 0);
        ASSERT_EQ(toTheEnd.refactorize(a, first), 0);
        EXPECT_GT(partial.lastRefactorizedColumn(), first + 8);
        EXPECT_LT(partial.lastRefactorizedColumn(), first + 4000) << "the change did not die out";
        EXPECT_EQ(toTheEnd.lastRefactorizedColumn(), n - 1);
        BandCholesky full;
        ASSERT_EQ(full.factorize(a), 0);
        Eigen::VectorXd x1 = b, x2 = b, x3 = b;
        partial.solveInPlace(x1.data());
        toTheEnd.solveInPlace(x2.data());
        full.solveInPlace(x3.data());
        EXPECT_EQ((x1 - x2).lpNorm<Eigen::Infinity>(), 0.0);
        EXPECT_LT((x1 - x3).lpNorm<Eigen::Infinity>(), 1e-14 * x3.lpNorm<Eigen::Infinity>());
    }
}

TEST(BandMatrix, RefactorizingFromAColumnEqualsAFullFactorization) {
    const int n = 2 * BandMatrix::kBlockRows + 31, kd = 14;
    Eigen::MatrixXd dense;
    BandMatrix a = randomSpd(n, kd, dense, 11);
    BandCholesky partial;
    ASSERT_EQ(partial.factorize(a), 0);
    // A dropper toggle: a rank-1 link block on two nodes, in rows/columns from `first` on.
    const int first = 600;
    const int dofs[4] = {first, first + 3, first + 5, first + 8};
    const double w[4] = {0.8, -0.4, -0.8, 0.4};
    for (int p = 0; p < 4; ++p) {
        for (int q = p; q < 4; ++q) {
            a.add(dofs[p], dofs[q], -0.9 * w[p] * w[q]);
        }
    }
    ASSERT_EQ(partial.refactorize(a, first), 0);
    BandCholesky full;
    ASSERT_EQ(full.factorize(a), 0);
    const Eigen::VectorXd b = Eigen::VectorXd::Random(n);
    Eigen::VectorXd x1 = b, x2 = b;
    partial.solveInPlace(x1.data());
    full.solveInPlace(x2.data());
    EXPECT_LT((x1 - x2).lpNorm<Eigen::Infinity>(), 1e-14 * x2.lpNorm<Eigen::Infinity>());
    // And back: the toggle undone, refactorized from the same column.
    for (int p = 0; p < 4; ++p) {
        for (int q = p; q < 4; ++q) {
            a.add(dofs[p], dofs[q], 0.9 * w[p] * w[q]);
        }
    }
    ASSERT_EQ(partial.refactorize(a, first), 0);
    ASSERT_EQ(full.factorize(a), 0);
    x1 = b;
    x2 = b;
    partial.solveInPlace(x1.data());
    full.solveInPlace(x2.data());
    EXPECT_LT((x1 - x2).lpNorm<Eigen::Infinity>(), 1e-14 * x2.lpNorm<Eigen::Infinity>());
}

TEST(BandMatrix, PairProductMatchesDenseForEveryShapeOfBlockEdges) {
    // The product runs rows near a block's start and the matrix's end one by one and the others
    // in chunks of 8: sizes around those edges, kd from 0 (diagonal) to wider than a chunk.
    for (const int n : {1, 3, 8, 17, BandMatrix::kBlockRows - 3, BandMatrix::kBlockRows + 9, 2 * BandMatrix::kBlockRows}) {
        for (const int kd : {0, 1, 4, 9, 14}) {
            const int kdM = kd / 2; // the mass matrix's narrower band, as in the step
            Eigen::MatrixXd k, m;
            const BandMatrix a = randomSpd(n, kd, k, 3u + static_cast<unsigned>(n + kd));
            const BandMatrix b = randomSpd(n, kdM, m, 5u + static_cast<unsigned>(n + kd));
            const Eigen::VectorXd x = Eigen::VectorXd::Random(n);
            const Eigen::VectorXd v = Eigen::VectorXd::Random(n);
            Eigen::VectorXd y = Eigen::VectorXd::Ones(n);
            a.multiplyAddPair(-0.5, x.data(), 2.0, b, v.data(), y.data());
            const Eigen::VectorXd expected = Eigen::VectorXd::Ones(n) - 0.5 * k * x + 2.0 * m * v;
            EXPECT_LT((y - expected).norm(), 1e-13 * expected.norm()) << "n " << n << " kd " << kd;
        }
    }
}


// A unit column S^-1 e_d solved over its own window: equal to the full solve within round-off
// there, the entries left out below the cutoff, for columns near either end and inside, and
// whether the previous column's reach was longer or shorter (the window adapts).
TEST(BandMatrix, UnitColumnsEqualTheFullSolveOverTheirRange) {
    for (const int kd : {4, 14, 20}) {
        const int n = 6000;
        BandMatrix a = wireLikeSpd(n, kd, static_cast<unsigned>(kd));
        for (int j = 0; j < n; ++j) {
            a.add(j, j, 0.5); // a stronger mass shift: columns decay within a few hundred rows
        }
        BandCholesky f;
        ASSERT_EQ(f.factorize(a), 0);
        const double cutoff = 1e-20;
        std::vector<double> x(static_cast<std::size_t>(n), 0.0);
        for (const int d : {3000, 0, n - 1, 5, n - 40, 2999}) {
            Eigen::VectorXd full = Eigen::VectorXd::Zero(n);
            full[d] = 1.0;
            f.solveInPlace(full.data());
            int first = -1, last = -1;
            f.solveUnitInPlace(d, x.data(), cutoff, first, last);
            ASSERT_LE(first, d);
            ASSERT_GE(last, d);
            EXPECT_LT(last - first, n / 2) << "kd " << kd << ": the column did not stop where it decayed";
            const double xMax = full.lpNorm<Eigen::Infinity>();
            for (int i = 0; i < n; ++i) {
                const double xi = x[static_cast<std::size_t>(i)];
                if (i < first || i > last) {
                    EXPECT_EQ(xi, 0.0);
                    EXPECT_LT(std::abs(full[i]), 10 * cutoff * xMax) << "kd " << kd << ", d " << d << ", row " << i;
                } else {
                    EXPECT_NEAR(xi, full[i], 1e-14 * xMax) << "kd " << kd << ", d " << d << ", row " << i;
                }
            }
            std::fill(x.begin(), x.end(), 0.0);
        }
    }
}
