#pragma once
// Solves S x = b with a band Cholesky split at the middle of the line (a "twisted"
// factorization, docs/theory.md "Two-sided solve"): the first half is eliminated from the start
// (the leading rows of the ordinary factor, which are the factor of S's leading block), the
// second half from the end (a factor of the flipped trailing block), and the two meet at kd
// interface unknowns whose Schur complement is a small dense matrix. The two halves' sweeps are
// independent and run on two threads; one thread does the same operations in the same order,
// so the result is the same bits either way and the choice of threads can change at any step.
//
// The cost is the ordinary solve's plus O(kd^2) at the interface; the flipped factor takes half
// a band more memory twice (matrix and factor) and its own (re)factorizations.

#include "fem/BandMatrix.h"
#include "util/ThreadChoice.h"

#include <cstdint>
#include <vector>

namespace catenary {

class SplitBandSolver {
public:
    // Below this many rows a second thread costs more than half a solve saves.
    static constexpr int kMinRows = 4096;
    static bool worthSplitting(int n, int kd) { return kd >= 1 && n >= kMinRows && n >= 8 * (kd + 1); }

    // After `top` factorized A (all of it): factorizes the flipped second half and the
    // interface. Returns 0, or 1 when A is not positive definite there.
    int factorize(const BandMatrix& A, const BandCholesky& top);
    // After top.refactorize(A, firstColumn, lastColumn) (A changed only in those rows and
    // columns; lastColumn < 0: to the end): the same for the second half and the interface.
    int refactorize(const BandMatrix& A, const BandCholesky& top, int firstColumn, int lastColumn);
    // The two parts of refactorize, for a caller that runs top.refactorize beside the first:
    // the second half's factor alone (it does not read `top`; its rows computed are added to
    // `rows`), then the interface once both factors are done.
    int refactorizeSecondHalf(const BandMatrix& A, int firstColumn, int lastColumn, int& rows);
    int refactorizeInterface(const BandMatrix& A, const BandCholesky& top);
    // True when a change of S in rows and columns up to lastColumn (< 0: to the end) reaches
    // the second half's factor.
    bool changesSecondHalf(int lastColumn) const;
    bool valid() const { return m_valid; }

    // b <- S^-1 b on the threads stepThreads() asks for (util/ThreadChoice.h). `top` must be the
    // factor given to the latest (re)factorization. Not for concurrent calls on one object.
    void solveInPlace(const BandCholesky& top, double* b) const;
    void solveInPlace(const BandCholesky& top, double* b, bool parallel) const;

    // Solves so far on two threads and on one.
    std::int64_t parallelSolves() const { return m_parallelSolves; }
    std::int64_t serialSolves() const { return m_serialSolves; }
    int rowsFirstHalf() const { return m_m; }

private:
    void copyFlipped(const BandMatrix& A, int pLo, int pHi);
    int computeInterface(const BandMatrix& A, const BandCholesky& top);
    void firstHalfForward(const BandCholesky& top, double* b) const;
    void secondHalfForward(double* b) const;
    void interfaceSolve(double* b) const;
    void subtractInterface(const std::vector<double>& q, double* y) const;
    void firstHalfBackward(const BandCholesky& top, double* b) const;
    void secondHalfBackward(double* b) const;

    int m_n = 0, m_kd = 0;
    int m_m = 0;          // rows of the first half: [0, m); interface [m, m + kd); second half [m + kd, n)
    int m_nb = 0;         // rows of the second half
    BandMatrix m_flipped; // F(p, q) = S(n - 1 - p, n - 1 - q) over the second half
    BandCholesky m_bottom;
    // kd x kd, row-major [r * kd + c]: P = L^-1 S(half, interface) on the half's last kd rows
    // (zero above them), Q = D^-1 P, and the lower Cholesky factor G of the interface's Schur
    // complement S_II - P_T^T Q_T - P_B^T Q_B.
    std::vector<double> m_pTop, m_qTop, m_pBottom, m_qBottom, m_g;
    mutable std::vector<double> m_scratch;   // the second half, flipped
    mutable std::vector<double> m_interface; // x on the interface
    bool m_valid = false;

    mutable ThreadChoice m_threads;
    mutable std::int64_t m_parallelSolves = 0, m_serialSolves = 0;
};

} // namespace catenary
