#include "fem/SplitBandSolver.h"

#include "util/FlushDenormals.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace catenary {

namespace {

std::size_t sz(int i) {
    return static_cast<std::size_t>(i);
}

// w = L^-1 v on the kd rows [first, first + kd) of a factor, v zero above them (so w is too).
void lowerSolveTail(const BandCholesky& f, int first, int kd, double* w) {
    for (int r = 0; r < kd; ++r) {
        double s = w[r];
        for (int q = 0; q < r; ++q) {
            s -= f.unitLower(first + r, first + q) * w[q];
        }
        w[r] = s;
    }
}

} // namespace

void SplitBandSolver::copyFlipped(const BandMatrix& A, int pLo, int pHi) {
    for (int p = std::max(0, pLo); p <= std::min(m_nb - 1, pHi); ++p) {
        const int column = m_n - 1 - p; // F(p, p + r) = A(column - r, column)
        for (int r = 0; r <= m_kd && p + r < m_nb; ++r) {
            m_flipped.set(p, p + r, A.upper(column - r, r));
        }
    }
}

int SplitBandSolver::factorize(const BandMatrix& A, const BandCholesky& top) {
    m_valid = false;
    m_n = A.size();
    m_kd = A.superDiagonals();
    if (!worthSplitting(m_n, m_kd) || top.size() != m_n || !top.valid()) {
        throw std::logic_error("SplitBandSolver::factorize: matrix too small to split or no valid factor");
    }
    m_m = (m_n - m_kd) / 2;
    m_nb = m_n - m_m - m_kd;
    m_flipped = BandMatrix(m_nb, m_kd);
    copyFlipped(A, 0, m_nb - 1);
    if (m_bottom.factorize(m_flipped) != 0) {
        return 1;
    }
    m_scratch.assign(sz(m_nb), 0.0);
    m_interface.assign(sz(m_kd), 0.0);
    return computeInterface(A, top);
}

int SplitBandSolver::refactorize(const BandMatrix& A, const BandCholesky& top, int firstColumn,
                                 int lastColumn) {
    if (!m_valid || A.size() != m_n || A.superDiagonals() != m_kd) {
        return factorize(A, top);
    }
    int rows = 0;
    if (refactorizeSecondHalf(A, firstColumn, lastColumn, rows) != 0) {
        return 1;
    }
    return refactorizeInterface(A, top);
}

bool SplitBandSolver::changesSecondHalf(int lastColumn) const {
    const int last = lastColumn < 0 || lastColumn > m_n - 1 ? m_n - 1 : lastColumn;
    // F(p, p + r) = S(n - 1 - p - r, n - 1 - p) changed only where p + r >= n - 1 - last.
    return m_n - 1 - last <= m_nb - 1;
}

int SplitBandSolver::refactorizeSecondHalf(const BandMatrix& A, int firstColumn, int lastColumn, int& rows) {
    if (!m_valid || A.size() != m_n || A.superDiagonals() != m_kd) {
        throw std::logic_error("SplitBandSolver::refactorizeSecondHalf: no valid factorization of this shape");
    }
    m_valid = false;
    const int first = std::max(0, firstColumn);
    const int last = lastColumn < 0 || lastColumn > m_n - 1 ? m_n - 1 : lastColumn;
    // A column c is row n - 1 - c of F; an entry changed when its row or column is in
    // [first, last], so F's rows from the columns [first, last + kd] are copied again.
    copyFlipped(A, m_n - 1 - (last + m_kd), m_n - 1 - first);
    const int fFirst = std::max(0, m_n - 1 - last), fLast = std::min(m_nb - 1, m_n - 1 - first);
    if (fFirst <= fLast) {
        if (m_bottom.refactorize(m_flipped, fFirst, fLast) != 0) {
            return 1;
        }
        rows += m_bottom.lastRefactorizedColumn() - fFirst + 1;
    }
    return 0;
}

int SplitBandSolver::refactorizeInterface(const BandMatrix& A, const BandCholesky& top) {
    return computeInterface(A, top);
}

int SplitBandSolver::computeInterface(const BandMatrix& A, const BandCholesky& top) {
    const int k = m_kd, m = m_m;
    m_pTop.assign(sz(k * k), 0.0);
    m_qTop.assign(sz(k * k), 0.0);
    m_pBottom.assign(sz(k * k), 0.0);
    m_qBottom.assign(sz(k * k), 0.0);
    std::vector<double> w(sz(k));
    for (int c = 0; c < k; ++c) {
        const int col = m + c; // interface unknown
        // First half: its rows m - kd + r couple to col when col - row <= kd.
        for (int r = 0; r < k; ++r) {
            const int row = m - k + r;
            w[sz(r)] = col - row <= m_kd ? A.upper(row, col - row) : 0.0;
        }
        lowerSolveTail(top, m - k, k, w.data());
        for (int r = 0; r < k; ++r) {
            m_pTop[sz(r * k + c)] = w[sz(r)];
            m_qTop[sz(r * k + c)] = w[sz(r)] * top.inverseD(m - k + r);
        }
        // Second half, flipped: its row p = nb - kd + r is A's row n - 1 - p.
        for (int r = 0; r < k; ++r) {
            const int row = m_n - 1 - (m_nb - k + r);
            w[sz(r)] = row - col <= m_kd ? A.upper(col, row - col) : 0.0;
        }
        lowerSolveTail(m_bottom, m_nb - k, k, w.data());
        for (int r = 0; r < k; ++r) {
            m_pBottom[sz(r * k + c)] = w[sz(r)];
            m_qBottom[sz(r * k + c)] = w[sz(r)] * m_bottom.inverseD(m_nb - k + r);
        }
    }
    // Schur complement, then its dense Cholesky G G^T (lower, row-major).
    m_g.assign(sz(k * k), 0.0);
    for (int c = 0; c < k; ++c) {
        for (int d = 0; d <= c; ++d) {
            double s = A.at(m + c, m + d);
            for (int r = 0; r < k; ++r) {
                s -= m_pTop[sz(r * k + c)] * m_qTop[sz(r * k + d)] +
                     m_pBottom[sz(r * k + c)] * m_qBottom[sz(r * k + d)];
            }
            m_g[sz(c * k + d)] = s;
        }
    }
    for (int c = 0; c < k; ++c) {
        for (int d = 0; d <= c; ++d) {
            double s = m_g[sz(c * k + d)];
            for (int e = 0; e < d; ++e) {
                s -= m_g[sz(c * k + e)] * m_g[sz(d * k + e)];
            }
            if (c == d) {
                if (!(s > 0.0)) {
                    return 1;
                }
                m_g[sz(c * k + c)] = std::sqrt(s);
            } else {
                m_g[sz(c * k + d)] = s / m_g[sz(d * k + d)];
            }
        }
    }
    m_valid = true;
    return 0;
}

void SplitBandSolver::firstHalfForward(const BandCholesky& top, double* b) const {
    top.forwardPrefix(b, m_m);
}

void SplitBandSolver::secondHalfForward(double* b) const {
    double* t = m_scratch.data();
    for (int p = 0; p < m_nb; ++p) {
        t[p] = b[m_n - 1 - p];
    }
    m_bottom.forwardPrefix(t, m_nb);
}

// z = b_I - P_T^T y_T - P_B^T y_B, then G G^T x_I = z; x_I into b and m_interface.
void SplitBandSolver::interfaceSolve(double* b) const {
    const int k = m_kd, m = m_m;
    const double* yTop = b + (m - k);
    const double* yBottom = m_scratch.data() + (m_nb - k);
    double* x = m_interface.data();
    for (int c = 0; c < k; ++c) {
        double s = b[m + c];
        for (int r = 0; r < k; ++r) {
            s -= m_pTop[sz(r * k + c)] * yTop[r] + m_pBottom[sz(r * k + c)] * yBottom[r];
        }
        x[c] = s;
    }
    for (int c = 0; c < k; ++c) {
        double s = x[c];
        for (int e = 0; e < c; ++e) {
            s -= m_g[sz(c * k + e)] * x[e];
        }
        x[c] = s / m_g[sz(c * k + c)];
    }
    for (int c = k - 1; c >= 0; --c) {
        double s = x[c];
        for (int e = c + 1; e < k; ++e) {
            s -= m_g[sz(e * k + c)] * x[e];
        }
        x[c] = s / m_g[sz(c * k + c)];
    }
    std::copy(x, x + k, b + m);
}

// y -= Q x_I on a half's last kd rows.
void SplitBandSolver::subtractInterface(const std::vector<double>& q, double* y) const {
    const int k = m_kd;
    for (int r = 0; r < k; ++r) {
        double s = 0.0;
        for (int c = 0; c < k; ++c) {
            s += q[sz(r * k + c)] * m_interface[sz(c)];
        }
        y[r] -= s;
    }
}

void SplitBandSolver::firstHalfBackward(const BandCholesky& top, double* b) const {
    subtractInterface(m_qTop, b + (m_m - m_kd));
    top.backwardPrefix(b, m_m);
}

void SplitBandSolver::secondHalfBackward(double* b) const {
    double* t = m_scratch.data();
    subtractInterface(m_qBottom, t + (m_nb - m_kd));
    m_bottom.backwardPrefix(t, m_nb);
    for (int p = 0; p < m_nb; ++p) {
        b[m_n - 1 - p] = t[p];
    }
}

void SplitBandSolver::solveInPlace(const BandCholesky& top, double* b, bool parallel) const {
    if (!m_valid) {
        throw std::logic_error("SplitBandSolver::solveInPlace without a valid factorization");
    }
#ifdef _OPENMP
    if (parallel && secondThreadAvailable()) {
        ++m_parallelSolves;
        const unsigned int state = floatControlState();
#pragma omp parallel num_threads(2)
        {
            const AdoptFloatState adopt(state);
            const int thread = omp_get_thread_num();
            const bool alone = omp_get_num_threads() < 2;
            if (thread == 0) {
                firstHalfForward(top, b);
            }
            if (thread == 1 || alone) {
                secondHalfForward(b);
            }
#pragma omp barrier
#pragma omp single
            interfaceSolve(b);
            if (thread == 0) {
                firstHalfBackward(top, b);
            }
            if (thread == 1 || alone) {
                secondHalfBackward(b);
            }
        }
        return;
    }
#endif
    ++m_serialSolves;
    firstHalfForward(top, b);
    secondHalfForward(b);
    interfaceSolve(b);
    firstHalfBackward(top, b);
    secondHalfBackward(b);
}

void SplitBandSolver::solveInPlace(const BandCholesky& top, double* b) const {
    m_threads.run([&](bool two) { solveInPlace(top, b, two); });
}

} // namespace catenary
