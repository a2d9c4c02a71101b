#include "fem/BandMatrix.h"

#include <algorithm>
#include <stdexcept>

extern "C" {
// OpenBLAS-specific; weak so that any other LAPACK/BLAS links as well.
void openblas_set_num_threads(int threads) __attribute__((weak));
void dpbtrf_(const char* uplo, const int* n, const int* kd, double* ab, const int* ldab, int* info);
void dpbtrs_(const char* uplo, const int* n, const int* kd, const int* nrhs, const double* ab, const int* ldab,
             double* b, const int* ldb, int* info);
}

namespace catenary {

namespace {

// The band factorizations and solves here are small and called at every time step: BLAS
// threads only add synchronization (measured: a 10x slower static analysis on 2 busy cores).
void useSingleThreadedBlas() {
    static const bool once = [] {
        if (openblas_set_num_threads) {
            openblas_set_num_threads(1);
        }
        return true;
    }();
    (void)once;
}

} // namespace

BandMatrix::BandMatrix(int size, int superDiagonals)
    : m_n(size), m_kd(superDiagonals), m_ld(static_cast<std::size_t>(superDiagonals) + 1),
      m_ab(static_cast<std::size_t>(size) * m_ld, 0.0) {
    if (size < 0 || superDiagonals < 0) {
        throw std::invalid_argument("BandMatrix: negative size");
    }
}

void BandMatrix::setZero() { std::fill(m_ab.begin(), m_ab.end(), 0.0); }

double BandMatrix::at(int i, int j) const {
    if (i > j) {
        std::swap(i, j);
    }
    if (j - i > m_kd) {
        return 0.0;
    }
    return m_ab[static_cast<std::size_t>(m_kd + i - j) + static_cast<std::size_t>(j) * m_ld];
}

void BandMatrix::multiply(const double* x, double* y) const {
    std::fill(y, y + m_n, 0.0);
    multiplyAdd(1.0, x, y);
}

void BandMatrix::multiplyAdd(double a, const double* x, double* y) const {
    // Column by column over the stored upper band: column j contributes A(i, j) x_j to y_i
    // (i < j) and, by symmetry, A(i, j) x_i to y_j. The pointers are distinct arrays.
    const int kd = m_kd;
    const double* __restrict xs = x;
    double* __restrict ys = y;
    for (int j = 0; j < m_n; ++j) {
        const double* __restrict col = m_ab.data() + static_cast<std::size_t>(j) * m_ld + kd; // col[i - j] = A(i, j)
        const int i0 = std::max(0, j - kd);
        const double axj = a * xs[j];
        double sum = 0.0;
        for (int i = i0; i < j; ++i) {
            const double aij = col[i - j];
            ys[i] += aij * axj;
            sum += aij * xs[i];
        }
        ys[j] += col[0] * axj + a * sum;
    }
}

void BandMatrix::assignCombination(double a, const BandMatrix& A, double b, const BandMatrix& B) {
    *this = A;
    for (double& v : m_ab) {
        v *= a;
    }
    addScaled(b, B);
}

void BandMatrix::addScaled(double a, const BandMatrix& B) {
    if (B.m_n != m_n || B.m_kd > m_kd) {
        throw std::invalid_argument("BandMatrix::addScaled: incompatible matrices");
    }
    const int shift = m_kd - B.m_kd;
    for (int j = 0; j < m_n; ++j) {
        const double* src = B.m_ab.data() + static_cast<std::size_t>(j) * B.m_ld;
        double* dst = m_ab.data() + static_cast<std::size_t>(j) * m_ld + shift;
        for (int r = 0; r <= B.m_kd; ++r) {
            dst[r] += a * src[r];
        }
    }
}

int BandCholesky::factorize(const BandMatrix& A) {
    useSingleThreadedBlas();
    m_factor = A;
    m_valid = false;
    if (A.m_n == 0) {
        m_valid = true;
        return 0;
    }
    const char uplo = 'U';
    const int ld = static_cast<int>(m_factor.m_ld);
    int info = 0;
    dpbtrf_(&uplo, &m_factor.m_n, &m_factor.m_kd, m_factor.m_ab.data(), &ld, &info);
    if (info < 0) {
        throw std::logic_error("dpbtrf: invalid argument");
    }
    m_valid = info == 0;
    return info;
}

void BandCholesky::solveInPlace(double* b, int columns) const {
    if (!m_valid) {
        throw std::logic_error("BandCholesky::solveInPlace without a valid factorization");
    }
    if (m_factor.m_n == 0) {
        return;
    }
    const char uplo = 'U';
    const int ld = static_cast<int>(m_factor.m_ld);
    int info = 0;
    dpbtrs_(&uplo, &m_factor.m_n, &m_factor.m_kd, &columns, m_factor.m_ab.data(), &ld, b, &m_factor.m_n, &info);
    if (info != 0) {
        throw std::logic_error("dpbtrs: invalid argument");
    }
}

} // namespace catenary
