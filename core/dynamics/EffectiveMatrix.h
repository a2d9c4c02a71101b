#pragma once
// The effective matrix of the time integration, S = cM M + cK K + cC diag(C) (docs/theory.md,
// "Time integration"), with its factorization: the band Cholesky (default) or, as a baseline
// for measurements, Eigen's sparse LDL^T of the same matrix. Re-factorized when a dropper
// changes state, the band factor only from the first column the dropper touches.

#include "fem/Assembly.h"
#include "fem/SplitBandSolver.h"
#include "util/ThreadChoice.h"

#include <cstdint>
#include <memory>
#include <vector>

namespace catenary {

// Factorization of the effective matrix.
enum class LinearSolverKind { Band, SparseLdlt };

// A solution vector kept over its range [first, last] only (values[i - first]).
struct SparseColumn {
    int first = 0, last = -1;
    std::vector<double> values;
};

class EffectiveMatrix {
public:
    EffectiveMatrix(int size, int bandwidth, LinearSolverKind kind);
    ~EffectiveMatrix();
    EffectiveMatrix(const EffectiveMatrix&) = delete;
    EffectiveMatrix& operator=(const EffectiveMatrix&) = delete;

    // S = massFactor M + stiffnessFactor K + dampingFactor diag(C), then factorized.
    void assemble(const BandMatrix& M, double massFactor, const BandMatrix& K, double stiffnessFactor,
                  const std::vector<double>& C, double dampingFactor);
    // Adds scale times a link's block [k -k; -k k] to S (a dropper's slack/taut change); the
    // caller re-factorizes.
    void addLinkBlock(const DofMap& dofs, int node1, int node2, const Eigen::Matrix3d& k, double scale);
    // firstColumn > 0: S changed only in rows and columns firstColumn .. lastColumn (< 0: to
    // the end), and the band factor is recomputed from there until it is the old one again
    // (BandCholesky::refactorize). Throws Error when S is not positive definite.
    void factorize(int firstColumn = 0, int lastColumn = -1);
    // Switches the factorization and refactorizes the same matrix (not counted).
    void setKind(LinearSolverKind kind);
    LinearSolverKind kind() const { return m_kind; }

    // b <- S^-1 b.
    void solveInPlace(double* b) const;
    // S^-1 e_d without the entries below relativeCutoff times its largest one at either end.
    SparseColumn unitColumn(int d, double relativeCutoff);
    // unitColumn for each of `dofs`: for a split band on one thread or two (util/ThreadChoice,
    // timed per column); the same columns either way.
    std::vector<SparseColumn> unitColumns(const std::vector<int>& dofs, double relativeCutoff);

    const BandMatrix& matrix() const { return m_S; }
    int factorizations() const { return m_factorizations; } // of the run, including the first
    // Solves of the run on two threads (split solve) and all solves.
    std::int64_t parallelSolves() const { return m_split.parallelSolves(); }
    std::int64_t solves() const { return m_solves; }
    // Changes with every factorization: solutions cached before are stale.
    std::uint64_t version() const { return m_version; }

private:
    void factorizeSparse();
    bool refactorizeBothFactors(int firstColumn, int lastColumn);

    int m_n = 0;
    BandMatrix m_S;
    LinearSolverKind m_kind = LinearSolverKind::Band;
    BandCholesky m_band;
    // Large bands solve in two halves (on two threads where that is faster); the contact
    // columns and the refactorizations keep using m_band.
    bool m_splitSolve = false;
    SplitBandSolver m_split;
    struct Sparse;
    std::unique_ptr<Sparse> m_sparse;
    std::vector<double> m_unit; // scratch of size n, all zeros between calls of unitColumn
    // unitColumns: per thread a scratch like m_unit and a reach estimate (BandCholesky)
    std::vector<double> m_columnScratch[2];
    int m_columnReach[2] = {0, 0};
    ThreadChoice m_columnThreads;
    ThreadChoice m_refactorThreads; // timed per refactorized row
    int m_factorizations = 0;
    mutable std::int64_t m_solves = 0;
    std::uint64_t m_version = 0;
};

} // namespace catenary
