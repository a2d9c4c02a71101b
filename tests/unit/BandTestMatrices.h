#pragma once
// Band matrices shared by the tests of the band solvers.

#include "fem/BandMatrix.h"

#include <cstddef>
#include <random>
#include <vector>

namespace catenary::test {

// A long band of the kind a wire gives: a string Laplacian with a small mass shift (the slow
// decay of the axial coupling) plus random positive semidefinite couplings within the band.
inline BandMatrix wireLikeSpd(int n, int kd, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-0.5, 0.5);
    BandMatrix a(n, kd);
    for (int j = 0; j < n; ++j) {
        a.add(j, j, 2.005);
        if (j + 1 < n) {
            a.add(j, j + 1, -1.0);
        }
        std::vector<double> w(static_cast<std::size_t>(kd) + 1);
        for (double& v : w) {
            v = u(rng);
        }
        for (int p = 0; p <= kd && j + p < n; ++p) {
            for (int q = p; q <= kd && j + q < n; ++q) {
                a.add(j + p, j + q, 0.1 * w[static_cast<std::size_t>(p)] * w[static_cast<std::size_t>(q)]);
            }
        }
    }
    return a;
}

} // namespace catenary::test
