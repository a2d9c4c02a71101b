#include "fem/BandMatrix.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>
#include <random>

using catenary::BandCholesky;
using catenary::BandMatrix;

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

TEST(BandMatrix, CholeskySolvesToMachinePrecision) {
    Eigen::MatrixXd dense;
    const BandMatrix a = randomSpd(200, 9, dense, 2);
    BandCholesky chol;
    ASSERT_EQ(chol.factorize(a), 0);
    Eigen::VectorXd b = Eigen::VectorXd::Random(200);
    Eigen::VectorXd x = b;
    chol.solveInPlace(x.data());
    EXPECT_LT((dense * x - b).norm(), 1e-12 * b.norm());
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
