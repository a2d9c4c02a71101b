#pragma once
// Symmetric band matrix in LAPACK's upper band storage ('U', column-major, kd superdiagonals),
// with the Cholesky factorization and solve of LAPACK (dpbtrf/dpbtrs). The cost of a product
// or a solve is O(n kd), of a factorization O(n kd^2): with DOFs numbered along the track, kd
// stays small and independent of the line's length.

#include <cstddef>
#include <vector>

namespace catenary {

class BandMatrix {
public:
    BandMatrix() = default;
    BandMatrix(int size, int superDiagonals);

    int size() const { return m_n; }
    int superDiagonals() const { return m_kd; }
    void setZero();

    // Adds v to A(i, j) and, by symmetry, A(j, i); |i - j| must not exceed kd.
    void add(int i, int j, double v) {
        if (i > j) {
            const int t = i;
            i = j;
            j = t;
        }
        m_ab[static_cast<std::size_t>(m_kd + i - j) + static_cast<std::size_t>(j) * m_ld] += v;
    }
    double at(int i, int j) const;

    // y = A x
    void multiply(const double* x, double* y) const;
    // y += a A x
    void multiplyAdd(double a, const double* x, double* y) const;
    // y += A x + b B v in one pass over both bands (B: same size, kd equal to A's or 0). The
    // right-hand side of a time step needs K u + alpha M v; one pass halves the traffic of x/y.
    void multiplyAddPair(const double* x, double b, const BandMatrix& B, const double* v, double* y) const;

    // this = a A + b B (same size; B's band may be narrower)
    void assignCombination(double a, const BandMatrix& A, double b, const BandMatrix& B);
    void addScaled(double a, const BandMatrix& B);

    const std::vector<double>& data() const { return m_ab; }

    // Products of large matrices over OpenMP threads (off by default: on 2 shared cores the
    // parallel region cost more than it saved, see docs/performance.md).
    static void setParallelProducts(bool on);
    static bool parallelProducts();

private:
    friend class BandCholesky;
    int m_n = 0;
    int m_kd = 0;
    std::size_t m_ld = 1;
    std::vector<double> m_ab;
};

// Cholesky factor of a symmetric positive definite band matrix.
class BandCholesky {
public:
    // Factorizes a copy of A. Returns 0 on success, else the 1-based index of the first
    // non-positive pivot (the matrix is not positive definite there).
    int factorize(const BandMatrix& A);
    bool valid() const { return m_valid; }
    // Solves A x = b in place (b holds x on return); `columns` right-hand sides stored one after another.
    void solveInPlace(double* b, int columns = 1) const;
    // As solveInPlace for the unit vector e_d: returns [first, last] of the entries above
    // `relativeCutoff` times the largest one (the rest of x is set to 0). The inverse of a band
    // matrix decays exponentially away from d; far entries are below round-off of any use.
    void solveUnitInPlace(int d, double* x, double relativeCutoff, int& first, int& last) const;
    int size() const { return m_factor.m_n; }

private:
    BandMatrix m_factor;
    bool m_valid = false;
};

} // namespace catenary
