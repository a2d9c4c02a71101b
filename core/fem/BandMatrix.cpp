#include "fem/BandMatrix.h"

#include "util/FlushDenormals.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <utility>
#include <vector>

#ifdef __linux__
#include <sys/mman.h>
#endif

// The hot kernels are compiled twice, for x86-64-v3 (AVX2 + FMA) and the baseline, and the
// loader picks one for the machine at hand: the package stays portable.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && defined(__linux__)
#define CATENARY_MULTIVERSION __attribute__((target_clones("arch=x86-64-v3", "default")))
#else
#define CATENARY_MULTIVERSION
#endif

namespace catenary {

template <class T> T* HugePageAllocator<T>::allocate(std::size_t count) {
    constexpr std::size_t kHuge = std::size_t{2} << 20;
    const std::size_t bytes = count * sizeof(T);
    if (bytes < kHuge) {
        if (void* p = std::malloc(std::max<std::size_t>(bytes, 1))) {
            return static_cast<T*>(p);
        }
        throw std::bad_alloc();
    }
    const std::size_t rounded = (bytes + kHuge - 1) / kHuge * kHuge;
    void* p = std::aligned_alloc(kHuge, rounded);
    if (p == nullptr) {
        throw std::bad_alloc();
    }
#ifdef __linux__
    madvise(p, rounded, MADV_HUGEPAGE); // a hint: without THP the memory is simply 4 KiB pages
#endif
    return static_cast<T*>(p);
}

template struct HugePageAllocator<double>;

namespace {

std::size_t sz(int i) { return static_cast<std::size_t>(i); }


// (A x)_{lo + k} of one row k of a storage block, the terms in the order of the chunked loop
// below (diagonal, then for each r the upper and the lower term), so both round alike. `seg` is
// the block's storage (diagonal r of its rows at seg[r B ..]), `prev` the previous block's
// (nullptr for the first block): the lower part of row j needs A(j - r, j), which for the first
// r rows sits in the previous block.
inline double productRow(const double* __restrict seg, const double* __restrict prev, int n, int kd, int lo, int k,
                         const double* __restrict x, const unsigned char* zero, const unsigned char* prevZero) {
    constexpr int B = BandMatrix::kBlockRows;
    const int j = lo + k;
    double t = seg[k] * x[j];
    for (int r = 1; r <= kd; ++r) {
        if (j + r < n && !zero[r]) {
            t += seg[sz(r) * B + sz(k)] * x[j + r];
        }
        if (k >= r) {
            if (!zero[r]) {
                t += seg[sz(r) * B + sz(k - r)] * x[j - r];
            }
        } else if (prev != nullptr && !prevZero[r]) {
            t += prev[sz(r) * B + sz(B - r + k)] * x[j - r];
        }
    }
    return t;
}

// t[k] = (A x)_{lo + k} for the rows of one storage block. Rows away from the block's start and
// the matrix's end go in chunks of 8 whose sums stay in registers over all diagonals (a loop per
// diagonal stored and reloaded t for each of the 2 kd + 1 terms); the others row by row.
CATENARY_MULTIVERSION
void blockProduct(const double* __restrict seg, const double* __restrict prev, int n, int kd, int lo, int hi,
                  const double* __restrict x, double* __restrict t, const unsigned char* zero,
                  const unsigned char* prevZero) {
    constexpr int B = BandMatrix::kBlockRows;
    constexpr int W = 8; // two registers of 4
    typedef double Lanes __attribute__((vector_size(4 * sizeof(double))));
    const int len = hi - lo;
    const double* x0 = x + sz(lo);
    const int head = std::min(kd, len);
    const int tail = std::max(head, std::min(len, n - kd - lo)); // rows k >= tail lack upper terms
    int k = 0;
    for (; k < head; ++k) {
        t[k] = productRow(seg, prev, n, kd, lo, k, x, zero, prevZero);
    }
    for (; k + W <= tail; k += W) {
        Lanes acc0, acc1, d0, d1, x0v, x1v;
        __builtin_memcpy(&d0, seg + k, sizeof d0);
        __builtin_memcpy(&d1, seg + k + 4, sizeof d1);
        __builtin_memcpy(&x0v, x0 + k, sizeof x0v);
        __builtin_memcpy(&x1v, x0 + k + 4, sizeof x1v);
        acc0 = d0 * x0v;
        acc1 = d1 * x1v;
        for (int r = 1; r <= kd; ++r) {
            if (zero[r]) {
                continue; // exact zeros: the sum is the same without them
            }
            const double* dr = seg + sz(r) * B + sz(k);
            const double* xu = x0 + k + r; // upper: A(j, j + r) x_{j + r}
            __builtin_memcpy(&d0, dr, sizeof d0);
            __builtin_memcpy(&d1, dr + 4, sizeof d1);
            __builtin_memcpy(&x0v, xu, sizeof x0v);
            __builtin_memcpy(&x1v, xu + 4, sizeof x1v);
            acc0 += d0 * x0v;
            acc1 += d1 * x1v;
            const double* xl = x0 + k - r; // lower: A(j - r, j) x_{j - r}
            __builtin_memcpy(&d0, dr - r, sizeof d0);
            __builtin_memcpy(&d1, dr - r + 4, sizeof d1);
            __builtin_memcpy(&x0v, xl, sizeof x0v);
            __builtin_memcpy(&x1v, xl + 4, sizeof x1v);
            acc0 += d0 * x0v;
            acc1 += d1 * x1v;
        }
        __builtin_memcpy(t + k, &acc0, sizeof acc0);
        __builtin_memcpy(t + k + 4, &acc1, sizeof acc1);
    }
    for (; k < len; ++k) {
        t[k] = productRow(seg, prev, n, kd, lo, k, x, zero, prevZero);
    }
}

// y_j += a t_j (+ b s_j)
CATENARY_MULTIVERSION
void blockCombine(double* __restrict y, int len, double a, const double* __restrict t, double b,
                  const double* __restrict s) {
    if (s == nullptr) {
        for (int k = 0; k < len; ++k) {
            y[k] += a * t[k];
        }
        return;
    }
    for (int k = 0; k < len; ++k) {
        y[k] += a * t[k] + b * s[k];
    }
}

} // namespace

// y += a A x (+ b B v), block by block; each block writes only its own rows of y, so blocks can
// run on several threads without a reduction.
void bandProduct(const BandMatrix& A, double a, const double* x, const BandMatrix* Bm, double b, const double* v,
                 double* y, bool twoThreads) {
    constexpr int B = BandMatrix::kBlockRows;
    const int n = A.m_n;
    const int blocks = (n + B - 1) / B;
    const std::size_t strideA = sz(A.m_kd + 1) * B;
    const std::size_t strideB = Bm != nullptr ? sz(Bm->m_kd + 1) * B : 0;
    A.refreshZeros();
    if (Bm != nullptr) {
        Bm->refreshZeros();
    }
    auto block = [&](int blk) {
        const int lo = blk * B;
        const int hi = std::min(n, lo + B);
        double t[B];
        double s[B];
        const double* segA = A.m_d.data() + sz(blk) * strideA;
        const unsigned char* zeroA = A.m_zeroDiagonal.data() + sz(blk) * sz(A.m_kd + 1);
        blockProduct(segA, blk > 0 ? segA - strideA : nullptr, n, A.m_kd, lo, hi, x, t, zeroA,
                     blk > 0 ? zeroA - sz(A.m_kd + 1) : nullptr);
        if (Bm != nullptr) {
            const double* segB = Bm->m_d.data() + sz(blk) * strideB;
            const unsigned char* zeroB = Bm->m_zeroDiagonal.data() + sz(blk) * sz(Bm->m_kd + 1);
            blockProduct(segB, blk > 0 ? segB - strideB : nullptr, n, Bm->m_kd, lo, hi, v, s, zeroB,
                         blk > 0 ? zeroB - sz(Bm->m_kd + 1) : nullptr);
        }
        blockCombine(y + sz(lo), hi - lo, a, t, b, Bm != nullptr ? s : nullptr);
    };
#ifdef CATENARY_HAVE_OPENMP
    if (twoThreads && blocks > 1) {
        // The workers compute under the caller's floating-point state (flushed subnormals), so
        // that the rows are the same bits on either thread.
        const unsigned int state = floatControlState();
#pragma omp parallel num_threads(2)
        {
            const AdoptFloatState adopt(state);
#pragma omp for schedule(static)
            for (int blk = 0; blk < blocks; ++blk) {
                block(blk);
            }
        }
        return;
    }
#endif
    for (int blk = 0; blk < blocks; ++blk) {
        block(blk);
    }
}

namespace {

// The solves use A = L D L^T with L unit lower triangular (L^T = S^{-1} U, S = diag U, D = S^2),
// stored like U: column j holds L^T(j - kd + i, j) = U(j - kd + i, j) / U(j - kd + i, j - kd + i)
// at i = 0 .. kd - 1 and 1 / D(j, j) at i = kd. With a unit diagonal, each row's recurrence on
// the unknown computed just before is one multiply-subtract (one FMA in the x86-64-v3 clone)
// without a further multiply by 1 / U(j, j) on top.

// Forward solve L z = b and scaling w = D^{-1} z in place. The terms with z_{j-kd} .. z_{j-2} are
// summed in four independent partial sums; z_{j-1}, computed just before, enters last, so
// consecutive rows overlap in the pipeline. Row j is the last to read z_{j-kd}, which is then
// scaled, outside the recurrence.
template <int Kd>
__attribute__((always_inline)) inline void forwardRows(const double* __restrict lt, int n, int kdRun,
                                                        double* __restrict x) {
    const int kd = Kd == 0 ? kdRun : Kd;
    const std::size_t ld = sz(kd) + 1;
    if (kd == 0) { // diagonal: L = I
        for (int j = 0; j < n; ++j) {
            x[j] *= lt[j];
        }
        return;
    }
    const int head = std::min(n, kd);
    for (int j = 0; j < head; ++j) {
        const double* col = lt + sz(j) * ld + sz(kd);
        double s = x[j];
        for (int i = 0; i < j; ++i) {
            s -= col[i - j] * x[i];
        }
        x[j] = s;
    }
    for (int j = head; j < n; ++j) {
        const double* c = lt + sz(j) * ld; // c[i] = L^T(j - kd + i, j), i = 0 .. kd - 1
        double* xx = x + sz(j) - sz(kd);
        double acc[4] = {0.0, 0.0, 0.0, 0.0};
        for (int i = 0; i < kd - 1; ++i) {
            acc[i % 4] += c[i] * xx[i];
        }
        const double older = (acc[0] + acc[1]) + (acc[2] + acc[3]);
        x[j] = (x[j] - older) - c[kd - 1] * xx[kd - 1];
        xx[0] *= lt[sz(j - kd) * ld + sz(kd)]; // 1 / D of row j - kd
    }
    for (int j = std::max(0, n - kd); j < n; ++j) {
        x[j] *= lt[sz(j) * ld + sz(kd)];
    }
}

// Backward solve L^T x = w in place, column by column from the end: x_j is final once the
// columns right of it are done, and its column updates the kd entries above it (unit stride).
template <int Kd>
__attribute__((always_inline)) inline void backwardColumns(const double* __restrict lt, int n, int kdRun,
                                                            double* __restrict x) {
    const int kd = Kd == 0 ? kdRun : Kd;
    const std::size_t ld = sz(kd) + 1;
    for (int j = n - 1; j >= kd; --j) {
        const double* c = lt + sz(j) * ld; // c[i] = L^T(j - kd + i, j)
        const double xj = x[j];
        double* xx = x + sz(j) - sz(kd);
        for (int i = 0; i < kd; ++i) {
            xx[i] -= c[i] * xj;
        }
    }
    for (int j = std::min(n, kd) - 1; j >= 0; --j) {
        const double* col = lt + sz(j) * ld + sz(kd);
        const double xj = x[j];
        for (int i = 0; i < j; ++i) {
            x[i] -= col[i - j] * xj;
        }
    }
}

using SolveFn = void (*)(const double*, int, int, double*);

template <int Kd>
CATENARY_MULTIVERSION void forwardKernel(const double* lt, int n, int kd, double* x) {
    forwardRows<Kd>(lt, n, kd, x);
}
template <int Kd>
CATENARY_MULTIVERSION void backwardKernel(const double* lt, int n, int kd, double* x) {
    backwardColumns<Kd>(lt, n, kd, x);
}

// Right-looking band Cholesky (as LAPACK's dpbtf2), rows `first` to `end` - 1: column j is final
// once the columns left of it have updated it; row j of U then updates the kd x kd block
// below-right (which must hold A there). Within that block each column is a unit-stride update,
// and nothing is a library call.
template <int Kd>
__attribute__((always_inline)) inline int eliminateRows(double* __restrict ab, double* __restrict inv, int n,
                                                         int kdRun, int first, int end) {
    const int kd = Kd == 0 ? kdRun : Kd;
    const std::size_t ld = sz(kd) + 1;
    double fixedRow[Kd + 1];
    std::vector<double> runtimeRow(Kd == 0 ? sz(kd) + 1 : 0);
    double* u = Kd == 0 ? runtimeRow.data() : fixedRow;
    for (int j = first; j < end; ++j) {
        double* diag = ab + sz(j) * ld + sz(kd);
        const double ajj = *diag;
        if (!(ajj > 0.0)) {
            return j + 1; // 1-based, as LAPACK
        }
        const double ujj = std::sqrt(ajj);
        *diag = ujj;
        const double rinv = 1.0 / ujj;
        inv[j] = rinv;
        const int kn = std::min(kd, n - 1 - j);
        for (int r = 1; r <= kn; ++r) {
            double& e = ab[sz(j + r) * ld + sz(kd - r)]; // A(j, j + r)
            e *= rinv;
            u[r] = e;
        }
        for (int q = 1; q <= kn; ++q) {
            double* base = ab + sz(j + q) * ld + sz(kd - q); // base[p] = A(j + p, j + q)
            const double uq = u[q];
            for (int p = 1; p <= q; ++p) {
                base[p] -= u[p] * uq;
            }
        }
    }
    return 0;
}

// Before a restart at column `first`: the rows j < first of U are final and unchanged, and those
// within kd of `first` still owe their update to the block from `first` on.
void restartUpdates(double* ab, int n, int kd, int first) {
    const std::size_t ld = sz(kd) + 1;
    for (int j = std::max(0, first - kd); j < first; ++j) {
        const int kn = std::min(kd, n - 1 - j);
        for (int q = first - j; q <= kn; ++q) {
            const double uq = ab[sz(j + q) * ld + sz(kd - q)];
            double* base = ab + sz(j + q) * ld + sz(kd - q);
            for (int p = first - j; p <= q; ++p) {
                base[p] -= ab[sz(j + p) * ld + sz(kd - p)] * uq;
            }
        }
    }
}

using RestartFn = void (*)(double*, int, int, int);
using EliminateFn = int (*)(double*, double*, int, int, int, int);

template <int Kd>
CATENARY_MULTIVERSION int eliminateKernel(double* ab, double* inv, int n, int kd, int first, int end) {
    return eliminateRows<Kd>(ab, inv, n, kd, first, end);
}

template <int... Kds> std::pair<RestartFn, EliminateFn> eliminationFor(int kd, std::integer_sequence<int, Kds...>) {
    std::pair<RestartFn, EliminateFn> f{&restartUpdates, &eliminateKernel<0>};
    ((kd == Kds ? (f.second = &eliminateKernel<Kds>, true) : false) || ...);
    return f;
}

template <int... Kds> std::pair<SolveFn, SolveFn> solversFor(int kd, std::integer_sequence<int, Kds...>) {
    std::pair<SolveFn, SolveFn> f{&forwardKernel<0>, &backwardKernel<0>};
    ((kd == Kds ? (f = {&forwardKernel<Kds>, &backwardKernel<Kds>}, true) : false) || ...);
    return f;
}

// kd of a catenary numbered along the track is about 5..16; Kd = 0 is the run-time fallback.
using UnrolledKds = std::integer_sequence<int, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16>;

} // namespace

BandMatrix::BandMatrix(int size, int superDiagonals) : m_n(size), m_kd(superDiagonals) {
    if (size < 0 || superDiagonals < 0) {
        throw std::invalid_argument("BandMatrix: negative size");
    }
    const std::size_t blocks = (sz(size) + kBlockRows - 1) / kBlockRows;
    m_d.assign(blocks * sz(superDiagonals + 1) * kBlockRows, 0.0); // the last block is padded with zeros
}

void BandMatrix::setZero() {
    std::fill(m_d.begin(), m_d.end(), 0.0);
    m_zerosKnown = false;
}

std::size_t BandMatrix::productBytes() const {
    refreshZeros();
    std::size_t runs = 0;
    for (std::size_t b = 0; b < m_zeroDiagonal.size(); ++b) {
        runs += b % sz(m_kd + 1) == 0 || !m_zeroDiagonal[b] ? 1 : 0;
    }
    return runs * kBlockRows * sizeof(double);
}

void BandMatrix::refreshZeros() const {
    if (m_zerosKnown) {
        return;
    }
    const std::size_t blocks = (sz(m_n) + kBlockRows - 1) / kBlockRows;
    m_zeroDiagonal.assign(blocks * sz(m_kd + 1), 0);
    for (std::size_t blk = 0; blk < blocks; ++blk) {
        const double* seg = m_d.data() + blk * sz(m_kd + 1) * kBlockRows;
        for (int r = 1; r <= m_kd; ++r) { // the main diagonal is always read
            const double* d = seg + sz(r) * kBlockRows;
            m_zeroDiagonal[blk * sz(m_kd + 1) + sz(r)] =
                std::all_of(d, d + kBlockRows, [](double v) { return v == 0.0; }) ? 1 : 0;
        }
    }
    m_zerosKnown = true;
}

void BandMatrix::set(int i, int j, double v) {
    if (i > j) {
        std::swap(i, j);
    }
    m_d[index(i, j - i)] = v;
    if (m_zerosKnown && v != 0.0) {
        m_zeroDiagonal[sz(i / kBlockRows) * sz(m_kd + 1) + sz(j - i)] = 0;
    }
}

double BandMatrix::at(int i, int j) const {
    if (i > j) {
        std::swap(i, j);
    }
    if (j - i > m_kd) {
        return 0.0;
    }
    return m_d[index(i, j - i)];
}

int BandMatrix::occupiedBandwidth() const {
    for (int r = m_kd; r > 0; --r) {
        for (int i = 0; i + r < m_n; ++i) {
            if (m_d[index(i, r)] != 0.0) {
                return r;
            }
        }
    }
    return 0;
}

BandMatrix BandMatrix::narrowed(int kd) const {
    if (kd < occupiedBandwidth()) {
        throw std::invalid_argument("BandMatrix::narrowed: the band holds entries beyond kd");
    }
    BandMatrix out(m_n, kd);
    for (int r = 0; r <= std::min(kd, m_kd); ++r) {
        for (int i = 0; i + r < m_n; ++i) {
            out.m_d[out.index(i, r)] = m_d[index(i, r)];
        }
    }
    return out;
}

void BandMatrix::multiply(const double* x, double* y) const {
    std::fill(y, y + m_n, 0.0);
    multiplyAdd(1.0, x, y);
}

void BandMatrix::multiplyAdd(double a, const double* x, double* y) const { multiplyAdd(a, x, y, false); }

void BandMatrix::multiplyAdd(double a, const double* x, double* y, bool twoThreads) const {
    bandProduct(*this, a, x, nullptr, 0.0, nullptr, y, twoThreads);
}

void BandMatrix::multiplyAddPair(double a, const double* x, double b, const BandMatrix& B, const double* v,
                                 double* y) const {
    multiplyAddPair(a, x, b, B, v, y, false);
}

void BandMatrix::multiplyAddPair(double a, const double* x, double b, const BandMatrix& B, const double* v, double* y,
                                 bool twoThreads) const {
    if (B.m_n != m_n || B.m_kd > m_kd) {
        throw std::invalid_argument("BandMatrix::multiplyAddPair: incompatible matrices");
    }
    bandProduct(*this, a, x, &B, b, v, y, twoThreads);
}

void BandMatrix::assignCombination(double a, const BandMatrix& A, double b, const BandMatrix& B) {
    *this = A;
    for (double& v : m_d) {
        v *= a;
    }
    m_zerosKnown = false;
    addScaled(b, B);
}

void BandMatrix::addScaled(double a, const BandMatrix& B) {
    if (B.m_n != m_n || B.m_kd > m_kd) {
        throw std::invalid_argument("BandMatrix::addScaled: incompatible matrices");
    }
    const std::size_t blocks = (sz(m_n) + kBlockRows - 1) / kBlockRows;
    m_zerosKnown = false;
    const std::size_t own = sz(m_kd + 1) * kBlockRows, other = sz(B.m_kd + 1) * kBlockRows;
    for (std::size_t blk = 0; blk < blocks; ++blk) {
        double* dst = m_d.data() + blk * own; // diagonals 0..B.kd lead each block in both
        const double* src = B.m_d.data() + blk * other;
        for (std::size_t k = 0; k < other; ++k) {
            dst[k] += a * src[k];
        }
    }
}

int BandCholesky::factorize(const BandMatrix& A) {
    m_n = A.size();
    m_kd = A.superDiagonals();
    m_ab.assign(sz(m_n) * (sz(m_kd) + 1), 0.0);
    m_inverseDiagonal.assign(sz(m_n), 0.0);
    m_unit.assign(m_ab.size(), 0.0);
    return factorFrom(A, 0);
}

int BandCholesky::refactorize(const BandMatrix& A, int firstColumn, int lastColumn) {
    if (!m_valid || A.size() != m_n || A.superDiagonals() != m_kd) {
        return factorize(A);
    }
    const int first = std::clamp(firstColumn, 0, m_n);
    if (lastColumn < 0 || lastColumn >= m_n - 1) {
        return factorFrom(A, first);
    }
    return factorUntilUnchanged(A, first, std::max(first, lastColumn));
}

void BandCholesky::loadColumns(const BandMatrix& A, int from, int to) {
    const std::size_t ld = sz(m_kd) + 1;
    const std::size_t offset = sz(from - m_savedFrom) * ld;
    if (m_saved.size() < offset + sz(to - from) * ld) {
        m_saved.resize(offset + sz(to - from) * ld);
    }
    for (int c = from; c < to; ++c) {
        double* column = m_ab.data() + sz(c) * ld; // column[i] = U(c - kd + i, c)
        std::copy(column, column + ld, m_saved.data() + sz(c - m_savedFrom) * ld);
        // Rows from m_savedFrom on: the rows above keep U (A changed only from there).
        for (int i = std::max(0, m_kd - c + m_savedFrom); i <= m_kd; ++i) {
            column[i] = A.m_d[A.index(c - m_kd + i, m_kd - i)]; // A(c - kd + i, c): row c - kd + i, diagonal kd - i
        }
    }
}

int BandCholesky::factorUntilUnchanged(const BandMatrix& A, int first, int last) {
    m_valid = false;
    const int n = m_n, kd = m_kd;
    const std::size_t ld = sz(kd) + 1;
    double* ab = m_ab.data();
    m_savedFrom = first;
    int loaded = std::min(n, first + kd); // columns [first, loaded) hold A
    loadColumns(A, first, loaded);
    const auto [restart, eliminate] = eliminationFor(kd, UnrolledKds{});
    restart(ab, n, kd, first);
    // A changed only in rows and columns first .. last. Past `last`, once kd rows in a row of
    // the new factor equal the old one bit for bit, the updates they owe the columns after them
    // are the old ones too, and with A unchanged there every later column is the old factor's:
    // the refactorization stops there and puts the old values back where it had loaded A.
    constexpr int kChunk = 64;
    int equalRows = 0;
    for (int j0 = first; j0 < n; j0 += kChunk) {
        const int j1 = std::min(n, j0 + kChunk);
        const int need = std::min(n, j1 + kd);
        loadColumns(A, loaded, need);
        loaded = need;
        if (const int info = eliminate(ab, m_inverseDiagonal.data(), n, kd, j0, j1); info != 0) {
            return info;
        }
        for (int j = j0; j < j1; ++j) {
            bool same = true;
            for (int r = 0; r <= kd && j + r < n && same; ++r) {
                same = ab[sz(j + r) * ld + sz(kd - r)] == m_saved[sz(j + r - first) * ld + sz(kd - r)];
            }
            equalRows = same ? equalRows + 1 : 0;
        }
        if (j1 - 1 >= last && equalRows >= kd) {
            for (int c = j1; c < loaded; ++c) {
                std::copy_n(m_saved.data() + sz(c - first) * ld, ld, ab + sz(c) * ld);
            }
            m_lastRefactorized = j1 - 1;
            unitColumns(first, std::min(n, j1 + kd));
            m_valid = true;
            return 0;
        }
    }
    m_lastRefactorized = n - 1;
    unitColumns(first, n);
    m_valid = true;
    return 0;
}

int BandCholesky::factorFrom(const BandMatrix& A, int first) {
    m_valid = false;
    const int n = m_n;
    const int kd = m_kd;
    const std::size_t ld = sz(kd) + 1;
    double* ab = m_ab.data();
    // Rows and columns first.. of A into the factor's storage (column j: A(j - kd .. j, j)). The
    // rows above `first` keep U: A changed only in rows and columns from `first` on, so U(i, j),
    // i < first, is as before.
    // Block by block of A's storage: each diagonal's run is read contiguously and written at
    // stride ld into a few cache lines' worth of the factor (the block's columns).
    constexpr int B = BandMatrix::kBlockRows;
    const std::size_t blockStride = sz(kd + 1) * B;
    for (int blk = first / B; blk * B < n; ++blk) {
        const int lo = std::max(first, blk * B);
        const int hi = std::min(n, (blk + 1) * B);
        const double* seg = A.m_d.data() + sz(blk) * blockStride;
        for (int r = 0; r <= kd; ++r) {
            const double* src = seg + sz(r) * B;
            const int end = std::min(hi, n - r); // row i + r must exist
            for (int i = lo; i < end; ++i) {
                ab[sz(i + r) * ld + sz(kd - r)] = src[i - blk * B]; // A(i, i + r)
            }
        }
    }
    const auto [restart, eliminate] = eliminationFor(kd, UnrolledKds{});
    restart(ab, n, kd, first);
    const int info = eliminate(ab, m_inverseDiagonal.data(), n, kd, first, n);
    m_lastRefactorized = n - 1;
    m_valid = info == 0;
    if (m_valid) {
        unitColumns(first, n);
    }
    return info;
}

void BandCholesky::unitColumns(int from, int to) {
    const std::size_t ld = sz(m_kd) + 1;
    const double* inv = m_inverseDiagonal.data();
    for (int j = from; j < to; ++j) {
        const double* u = m_ab.data() + sz(j) * ld; // u[i] = U(j - kd + i, j)
        double* l = m_unit.data() + sz(j) * ld;
        for (int i = std::max(0, m_kd - j); i < m_kd; ++i) {
            l[i] = u[i] * inv[j - m_kd + i];
        }
        l[m_kd] = inv[j] * inv[j];
    }
}

void BandCholesky::solveInPlace(double* b, int columns) const {
    if (!m_valid) {
        throw std::logic_error("BandCholesky::solveInPlace without a valid factorization");
    }
    if (m_n == 0) {
        return;
    }
    // Own kernels instead of dpbtrs: for kd ~ 10 the BLAS tbsv calls a dot/axpy routine per
    // column, whose call overhead dominates the 2 kd flops of work.
    const auto [forward, backward] = solversFor(m_kd, UnrolledKds{});
    for (int c = 0; c < columns; ++c) {
        double* x = b + sz(c) * sz(m_n);
        forward(m_unit.data(), m_n, m_kd, x);
        backward(m_unit.data(), m_n, m_kd, x);
    }
}

void BandCholesky::forwardPrefix(double* x, int rows) const {
    if (!m_valid || rows < 0 || rows > m_n) {
        throw std::logic_error("BandCholesky::forwardPrefix without a valid factorization or out of range");
    }
    solversFor(m_kd, UnrolledKds{}).first(m_unit.data(), rows, m_kd, x);
}

void BandCholesky::backwardPrefix(double* x, int rows) const {
    if (!m_valid || rows < 0 || rows > m_n) {
        throw std::logic_error("BandCholesky::backwardPrefix without a valid factorization or out of range");
    }
    solversFor(m_kd, UnrolledKds{}).second(m_unit.data(), rows, m_kd, x);
}

void BandCholesky::solveUnitInPlace(int d, double* x, double relativeCutoff, int& first, int& last) const {
    solveUnitInPlace(d, x, relativeCutoff, first, last, m_columnReach);
}

void BandCholesky::solveUnitInPlace(int d, double* x, double relativeCutoff, int& first, int& last,
                                    int& columnReach) const {
    if (!m_valid) {
        throw std::logic_error("BandCholesky::solveUnitInPlace without a valid factorization");
    }
    const int n = m_n;
    const int kd = m_kd;
    const std::size_t ld = sz(kd) + 1;
    const auto [forward, backward] = solversFor(kd, UnrolledKds{});
    // The column decays exponentially on both sides of d. It is solved with the ordinary sweeps
    // within [d - reach, d + reach]: the forward sweep from d (zero before it), the backward one
    // from where the forward part decayed down to the window's start (the rows below do not feed
    // the rows above).
    // The reach is the previous column's with an eighth more (columns of one factor decay alike),
    // grown by half until the kd entries at each cut end of the window are below the cutoff.
    auto belowCutoff = [kd](const double* v, double bound) {
        for (int i = 0; i < kd; ++i) {
            if (!(std::abs(v[i]) < bound)) {
                return false;
            }
        }
        return true;
    };
    int reach = std::max(columnReach + columnReach / 8 + 2 * kd, 4 * kd + 64);
    for (;;) {
        const int lo = std::max(0, d - reach), hi = std::min(n, d + reach + 1);
        x[d] = 1.0;
        forward(m_unit.data() + sz(d) * ld, hi - d, kd, x + d);
        // The forward part ends after the first kd entries in a row below the cutoff, wherever
        // the window ends: the column then does not depend on the reach it was solved with.
        const double yBound = relativeCutoff * std::abs(x[d]);
        int end = hi, small = 0;
        for (int j = d + 1; j < hi; ++j) {
            small = std::abs(x[j]) < yBound ? small + 1 : 0;
            if (small >= kd && kd > 0) {
                end = j + 1;
                break;
            }
        }
        bool complete = end < hi || hi == n;
        double xMax = 0.0;
        if (complete) {
            std::fill(x + end, x + hi, 0.0);
            backward(m_unit.data() + sz(lo) * ld, end - lo, kd, x + lo);
            for (int i = lo; i < end; ++i) {
                xMax = std::max(xMax, std::abs(x[i]));
            }
            complete = lo == 0 || belowCutoff(x + lo, relativeCutoff * xMax);
        }
        if (!complete) {
            std::fill(x + lo, x + hi, 0.0);
            reach += reach / 2;
            continue;
        }
        first = lo;
        last = end - 1;
        while (last > first && std::abs(x[last]) < relativeCutoff * xMax) {
            x[last--] = 0.0;
        }
        while (first < last && std::abs(x[first]) < relativeCutoff * xMax) {
            x[first++] = 0.0;
        }
        columnReach = std::max(d - first, last - d);
        return;
    }
}

} // namespace catenary
