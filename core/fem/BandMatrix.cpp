#include "fem/BandMatrix.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <utility>
#include <stdexcept>

extern "C" {
// OpenBLAS-specific; weak so that any other LAPACK/BLAS links as well.
void openblas_set_num_threads(int threads) __attribute__((weak));
void dpbtrf_(const char* uplo, const int* n, const int* kd, double* ab, const int* ldab, int* info);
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

namespace {

// The kernels below are templated on the number of superdiagonals so that the short inner loops
// (kd is about 10 for a catenary numbered along the track) are unrolled; Kd = 0 stands for "use
// the run-time value". Rows/columns closer than kd to either end take the generic path.
constexpr int kRuntimeKd = 0;

std::atomic<bool> s_parallelProducts{false};
constexpr int kParallelRows = 20000; // below this a parallel region costs more than the product

// Row j of a symmetric band matrix times x: column j of the storage holds A(j-kd..j, j)
// contiguously, row j right of the diagonal is A(j, j+r) at stride kd in the storage.
template <int Kd>
inline double rowTimes(const double* __restrict ab, std::size_t ld, int kdRun, int n, int j,
                       const double* __restrict x) {
    const int kd = Kd == kRuntimeKd ? kdRun : Kd;
    const double* col = ab + static_cast<std::size_t>(j) * ld + static_cast<std::size_t>(kd); // col[i - j] = A(i, j)
    double s = col[0] * x[j];
    if (j >= kd && j + kd < n) {
        const double* up = col + ld - 1; // A(j, j + 1); A(j, j + r) = up[(r - 1) kd]
        double lower = 0.0, upper = 0.0;
        for (int r = 1; r <= kd; ++r) {
            lower += col[-r] * x[j - r];
            upper += up[static_cast<std::ptrdiff_t>(r - 1) * kd] * x[j + r];
        }
        return s + lower + upper;
    }
    for (int i = std::max(0, j - kd); i < j; ++i) {
        s += col[i - j] * x[i];
    }
    const int last = std::min(n - 1, j + kd);
    for (int k = j + 1; k <= last; ++k) {
        s += ab[static_cast<std::size_t>(k) * ld + static_cast<std::size_t>(kd + j - k)] * x[k];
    }
    return s;
}

template <int Kd>
void productKernel(const double* ab, std::size_t ld, int kd, int n, double a, const double* x, const double* bb,
                   std::size_t bld, int bkd, double b, const double* v, double* y) {
    // Rows are independent (each writes only y_j): a parallel loop needs no reduction.
#ifdef CATENARY_HAVE_OPENMP
#pragma omp parallel for schedule(static) if (n > kParallelRows && s_parallelProducts.load(std::memory_order_relaxed))
#endif
    for (int j = 0; j < n; ++j) {
        double s = a * rowTimes<Kd>(ab, ld, kd, n, j, x);
        if (bb != nullptr) {
            s += b * (bkd == 0 ? bb[static_cast<std::size_t>(j) * bld] * v[j] : rowTimes<Kd>(bb, bld, bkd, n, j, v));
        }
        y[j] += s;
    }
}

using ProductFn = void (*)(const double*, std::size_t, int, int, double, const double*, const double*, std::size_t,
                           int, double, const double*, double*);

template <int... Kds> ProductFn productFor(int kd, std::integer_sequence<int, Kds...>) {
    ProductFn f = &productKernel<kRuntimeKd>;
    ((kd == Kds ? (f = &productKernel<Kds>, true) : false) || ...);
    return f;
}

// Solves U^T U x = b in place for one right-hand side; U in upper band storage.
template <int Kd>
void choleskySolveKernel(const double* __restrict ab, std::size_t ld, int kdRun, int n, double* __restrict x) {
    const int kd = Kd == kRuntimeKd ? kdRun : Kd;
    // U^T y = b: column j holds U(j-kd..j, j), so row j of U^T is contiguous.
    for (int j = 0; j < n; ++j) {
        const double* col = ab + static_cast<std::size_t>(j) * ld + static_cast<std::size_t>(kd);
        double s = x[j];
        if (j >= kd) {
            for (int r = 1; r <= kd; ++r) {
                s -= col[-r] * x[j - r];
            }
        } else {
            for (int i = 0; i < j; ++i) {
                s -= col[i - j] * x[i];
            }
        }
        x[j] = s / col[0];
    }
    // U x = y, column by column from the end.
    for (int j = n - 1; j >= 0; --j) {
        const double* col = ab + static_cast<std::size_t>(j) * ld + static_cast<std::size_t>(kd);
        const double xj = x[j] / col[0];
        x[j] = xj;
        if (j >= kd) {
            for (int r = 1; r <= kd; ++r) {
                x[j - r] -= col[-r] * xj;
            }
        } else {
            for (int i = 0; i < j; ++i) {
                x[i] -= col[i - j] * xj;
            }
        }
    }
}

using SolveFn = void (*)(const double*, std::size_t, int, int, double*);

template <int... Kds> SolveFn solveFor(int kd, std::integer_sequence<int, Kds...>) {
    SolveFn f = &choleskySolveKernel<kRuntimeKd>;
    ((kd == Kds ? (f = &choleskySolveKernel<Kds>, true) : false) || ...);
    return f;
}

using UnrolledKds = std::integer_sequence<int, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16>;

} // namespace

void BandMatrix::setParallelProducts(bool on) { s_parallelProducts = on; }
bool BandMatrix::parallelProducts() { return s_parallelProducts; }

void BandMatrix::multiplyAdd(double a, const double* x, double* y) const {
    productFor(m_kd, UnrolledKds{})(m_ab.data(), m_ld, m_kd, m_n, a, x, nullptr, 1, 0, 0.0, nullptr, y);
}

void BandMatrix::multiplyAddPair(const double* x, double b, const BandMatrix& B, const double* v, double* y) const {
    if (B.m_n != m_n || (B.m_kd != m_kd && B.m_kd != 0)) {
        throw std::invalid_argument("BandMatrix::multiplyAddPair: incompatible matrices");
    }
    productFor(m_kd, UnrolledKds{})(m_ab.data(), m_ld, m_kd, m_n, 1.0, x, B.m_ab.data(), B.m_ld, B.m_kd, b, v, y);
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
    // Own kernel instead of dpbtrs: for kd ~ 10 the BLAS tbsv calls a dot/axpy routine per
    // column, whose call overhead dominates the 2 kd flops of work.
    const SolveFn solve = solveFor(m_factor.m_kd, UnrolledKds{});
    for (int c = 0; c < columns; ++c) {
        solve(m_factor.m_ab.data(), m_factor.m_ld, m_factor.m_kd, m_factor.m_n,
              b + static_cast<std::size_t>(c) * static_cast<std::size_t>(m_factor.m_n));
    }
}

void BandCholesky::solveUnitInPlace(int d, double* x, double relativeCutoff, int& first, int& last) const {
    if (!m_valid) {
        throw std::logic_error("BandCholesky::solveUnitInPlace without a valid factorization");
    }
    const int n = m_factor.m_n;
    const int kd = m_factor.m_kd;
    const std::size_t ld = m_factor.m_ld;
    const double* ab = m_factor.m_ab.data();
    std::fill(x, x + n, 0.0);
    // U^T y = e_d: y is 0 before d; past d it decays, and the sweep stops once kd entries in a
    // row are below the cutoff (what follows would be smaller still).
    x[d] = 1.0 / ab[static_cast<std::size_t>(d) * ld + static_cast<std::size_t>(kd)];
    const double yRef = std::abs(x[d]);
    int end = n; // one past the last entry computed
    int small = 0;
    for (int j = d + 1; j < n; ++j) {
        const double* col = ab + static_cast<std::size_t>(j) * ld + static_cast<std::size_t>(kd);
        double s = 0.0;
        for (int i = std::max(d, j - kd); i < j; ++i) {
            s -= col[i - j] * x[i];
        }
        x[j] = s / col[0];
        small = std::abs(x[j]) < relativeCutoff * yRef ? small + 1 : 0;
        if (small >= kd) {
            end = j + 1;
            break;
        }
    }
    // U x = y from the end of y down; x decays on the other side of d as well.
    double xMax = 0.0;
    first = 0;
    small = 0;
    for (int j = end - 1; j >= 0; --j) {
        const double* col = ab + static_cast<std::size_t>(j) * ld + static_cast<std::size_t>(kd);
        const double xj = x[j] / col[0];
        x[j] = xj;
        xMax = std::max(xMax, std::abs(xj));
        for (int i = std::max(0, j - kd); i < j; ++i) {
            x[i] -= col[i - j] * xj;
        }
        if (j < d) {
            small = std::abs(xj) < relativeCutoff * xMax ? small + 1 : 0;
            if (small >= kd) {
                std::fill(x, x + j, 0.0); // partial updates of the cut-off part
                first = j;
                break;
            }
        }
    }
    last = end - 1;
    while (last > first && std::abs(x[last]) < relativeCutoff * xMax) {
        x[last--] = 0.0;
    }
    while (first < last && std::abs(x[first]) < relativeCutoff * xMax) {
        x[first++] = 0.0;
    }
}

} // namespace catenary
