#pragma once
// Symmetric band matrix stored by diagonals, with its Cholesky factorization and solves (own
// kernels, checked against LAPACK's dpbtrf in the unit tests). A product or a solve costs
// O(n kd), a factorization O(n kd^2): with DOFs numbered along the track, kd stays small and
// independent of the line's length.
//
// Storage by diagonals (diagonal r holds A(j, j + r), contiguously within a block of rows) makes
// the product a set of unit-stride loops that the compiler vectorizes; LAPACK's column layout,
// where a row is read at stride kd, left the product bound by the latency of one long dot
// product per row.

#include <cstddef>
#include <cstdlib>
#include <new>
#include <vector>

namespace catenary {

// Allocator for the large band arrays: 2 MiB aligned and, on Linux, marked for transparent huge
// pages, so that streaming 10-20 MB per time step does not miss the TLB at every 4 KiB page.
template <class T> struct HugePageAllocator {
    using value_type = T;
    HugePageAllocator() = default;
    template <class U> HugePageAllocator(const HugePageAllocator<U>&) {}
    T* allocate(std::size_t count);
    void deallocate(T* p, std::size_t) { std::free(p); }
    template <class U> bool operator==(const HugePageAllocator<U>&) const { return true; }
};

using BandStorage = std::vector<double, HugePageAllocator<double>>;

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
        m_d[index(i, j - i)] += v;
        if (m_zerosKnown) { // the block now holds an entry there (kept if it cancels to zero)
            m_zeroDiagonal[static_cast<std::size_t>(i / kBlockRows) * static_cast<std::size_t>(m_kd + 1) +
                           static_cast<std::size_t>(j - i)] = 0;
        }
    }
    // Sets A(i, j) and A(j, i) to v; |i - j| must not exceed kd.
    void set(int i, int j, double v);
    double at(int i, int j) const;
    // A(i, i + r), 0 <= r <= kd (0 past the end).
    double upper(int i, int r) const { return m_d[index(i, r)]; }

    // Rows per storage block (see m_d).
    static constexpr int kBlockRows = 512;

    // Bytes of storage a product reads: the main diagonal and, per block, the diagonals that
    // hold a nonzero there.
    std::size_t productBytes() const;
    // Largest r with a nonzero entry on diagonal r (0 for a diagonal matrix).
    int occupiedBandwidth() const;
    // The same matrix stored with kd superdiagonals (kd >= occupiedBandwidth()).
    BandMatrix narrowed(int kd) const;

    // y = A x
    void multiply(const double* x, double* y) const;
    // y += a A x
    void multiplyAdd(double a, const double* x, double* y) const;
    // y += a A x + b B v in one pass over both bands (B: same size, kd not above A's). The
    // right-hand side of a time step needs K u + alpha M v; one pass halves the traffic of x/y.
    void multiplyAddPair(double a, const double* x, double b, const BandMatrix& B, const double* v,
                         double* y) const;
    // The same on two threads or one as asked (the same bits either way; each thread writes
    // its own rows; the time step's choice is util/ThreadChoice's). The overloads above use one.
    void multiplyAdd(double a, const double* x, double* y, bool twoThreads) const;
    void multiplyAddPair(double a, const double* x, double b, const BandMatrix& B, const double* v, double* y,
                         bool twoThreads) const;

    // this = a A + b B (same size; B's band may be narrower)
    void assignCombination(double a, const BandMatrix& A, double b, const BandMatrix& B);
    void addScaled(double a, const BandMatrix& B);

private:
    int m_n = 0;
    int m_kd = 0;
    // By diagonals, in blocks of kBlockRows rows: block b holds, for r = 0..kd, the entries
    // A(j, j + r) of its rows j one after another. A product then reads the storage as one
    // sequential stream (a layout with kd + 1 separate diagonals had 2 (kd + 1) streams in
    // flight for a pair product, more than the hardware prefetchers follow).
    BandStorage m_d;
    // For each block and diagonal r: 1 when the block holds only zeros there. A product skips
    // such diagonals and then does not read their storage (on a catenary half of K's and most of
    // M's diagonals are zero: the wires' DOF directions do not couple everywhere); the terms it
    // leaves out are exact zeros, so the sums are bitwise those of the full band. add() clears a
    // flag in O(1) (a dropper toggle must not cost a scan of the band); the other changes mark
    // the flags unknown, and the first product after them scans again (so such a changed matrix
    // must not be shared by concurrent products before its first one).
    mutable std::vector<unsigned char> m_zeroDiagonal;
    mutable bool m_zerosKnown = false;
    void refreshZeros() const;
    std::size_t index(int i, int r) const {
        const std::size_t block = static_cast<std::size_t>(i / kBlockRows);
        return (block * static_cast<std::size_t>(m_kd + 1) + static_cast<std::size_t>(r)) * kBlockRows +
               static_cast<std::size_t>(i % kBlockRows);
    }
    friend class BandCholesky;
    friend void bandProduct(const BandMatrix&, double, const double*, const BandMatrix*, double,
                            const double*, double*, bool);
};

// Cholesky factor A = U^T U of a symmetric positive definite band matrix.
class BandCholesky {
public:
    // Factorizes a copy of A. Returns 0 on success, else the 1-based index of the first
    // non-positive pivot (the matrix is not positive definite there).
    int factorize(const BandMatrix& A);
    // After A changed only in rows and columns firstColumn .. lastColumn (a dropper or support
    // toggled; lastColumn < 0: to the end): recomputes the factor from firstColumn on, and past
    // lastColumn only until the new factor equals the old one bit for bit over kd rows, after
    // which it is the old factor exactly. Falls back to factorize() without a valid factor of a
    // matrix of the same shape.
    int refactorize(const BandMatrix& A, int firstColumn, int lastColumn = -1);
    // The last column the latest factorization computed (n - 1 when it ran to the end).
    int lastRefactorizedColumn() const { return m_lastRefactorized; }
    bool valid() const { return m_valid; }
    // Solves A x = b in place (b holds x on return); `columns` right-hand sides stored one after another.
    void solveInPlace(double* b, int columns = 1) const;
    // As solveInPlace for the unit vector e_d: returns [first, last] of the entries above
    // `relativeCutoff` times the largest one. x must be all zeros on entry and is zero outside
    // [first, last] on return, so that only the column's own range costs time. The inverse of a
    // band matrix decays exponentially away from d; far entries are below round-off of any use.
    void solveUnitInPlace(int d, double* x, double relativeCutoff, int& first, int& last) const;
    // The same with the caller's reach estimate (rows from d to the farther end of the previous
    // column; updated), for columns solved concurrently. The result does not depend on it.
    void solveUnitInPlace(int d, double* x, double relativeCutoff, int& first, int& last, int& reach) const;
    int size() const { return m_n; }
    int superDiagonals() const { return m_kd; }

    // The solves' two sweeps on the leading `rows` rows alone, whose factor is the factor of A's
    // leading block: forwardPrefix gives D^-1 L^-1 b, backwardPrefix solves L^T x = y.
    void forwardPrefix(double* x, int rows) const;
    void backwardPrefix(double* x, int rows) const;
    // L(j, i), j - kd <= i < j, of the unit factor, and D^-1(j) = 1 / U(j, j)^2.
    double unitLower(int j, int i) const {
        return m_unit[static_cast<std::size_t>(j) * static_cast<std::size_t>(m_kd + 1) +
                      static_cast<std::size_t>(m_kd - (j - i))];
    }
    double inverseD(int j) const {
        return m_unit[static_cast<std::size_t>(j) * static_cast<std::size_t>(m_kd + 1) +
                      static_cast<std::size_t>(m_kd)];
    }

private:
    int factorFrom(const BandMatrix& A, int first);
    int factorUntilUnchanged(const BandMatrix& A, int first, int last);
    // Columns [from, to) of A, rows from m_savedFrom on, into the factor's storage; the
    // columns' old values into m_saved.
    void loadColumns(const BandMatrix& A, int from, int to);
    // Columns [from, to) of the unit factor the solves use, from U.
    void unitColumns(int from, int to);
    int m_n = 0;
    int m_kd = 0;
    // U in LAPACK's upper band layout: column j holds U(j - kd .. j, j) at ab[j (kd + 1) ..].
    BandStorage m_ab;
    std::vector<double> m_inverseDiagonal; // 1 / U(j, j)
    // L^T = diag(U)^{-1} U with 1 / U(j, j)^2 on its diagonal, same layout (see the solves).
    BandStorage m_unit;
    std::vector<double> m_saved; // the old factor's columns m_savedFrom.. during a refactorization
    int m_savedFrom = 0;
    int m_lastRefactorized = -1;
    bool m_valid = false;
    mutable int m_columnReach = 0; // rows from d to the farther end of the latest unit column
};

} // namespace catenary
