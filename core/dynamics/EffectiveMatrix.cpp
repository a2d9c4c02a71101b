#include "dynamics/EffectiveMatrix.h"

#include "io/ModelError.h"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <algorithm>
#include <chrono>
#include <cmath>

namespace catenary {

struct EffectiveMatrix::Sparse {
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Upper> ldlt;
};

EffectiveMatrix::EffectiveMatrix(int size, int bandwidth, LinearSolverKind kind)
    : m_n(size), m_S(size, bandwidth), m_kind(kind), m_splitSolve(SplitBandSolver::worthSplitting(size, bandwidth)) {}

EffectiveMatrix::~EffectiveMatrix() = default;

void EffectiveMatrix::assemble(const BandMatrix& M, double massFactor, const BandMatrix& K, double stiffnessFactor,
                               const std::vector<double>& C, double dampingFactor) {
    m_S = BandMatrix(m_n, m_S.superDiagonals());
    m_S.addScaled(massFactor, M);
    m_S.addScaled(stiffnessFactor, K);
    for (int i = 0; i < m_n; ++i) {
        m_S.add(i, i, dampingFactor * C[static_cast<std::size_t>(i)]);
    }
    factorize();
}

void EffectiveMatrix::addLinkBlock(const DofMap& dofs, int node1, int node2, const Eigen::Matrix3d& k, double scale) {
    catenary::addLinkBlock(m_S, dofs, node1, node2, k, scale);
}

void EffectiveMatrix::factorize(int firstColumn, int lastColumn) {
    ++m_version;
    bool ok = false;
    if (m_kind == LinearSolverKind::Band) {
        if (firstColumn > 0 && m_splitSolve && m_split.valid() && m_split.changesSecondHalf(lastColumn)) {
            ok = refactorizeBothFactors(firstColumn, lastColumn);
        } else {
            ok = (firstColumn > 0 ? m_band.refactorize(m_S, firstColumn, lastColumn) : m_band.factorize(m_S)) == 0;
            if (ok && m_splitSolve) {
                ok = (firstColumn > 0 ? m_split.refactorize(m_S, m_band, firstColumn, lastColumn)
                                      : m_split.factorize(m_S, m_band)) == 0;
            }
        }
    } else {
        factorizeSparse();
        ok = m_sparse->ldlt.info() == Eigen::Success && (m_sparse->ldlt.vectorD().array() > 0.0).all();
    }
    if (!ok) {
        throw Error("the effective matrix of the time integration is not positive definite");
    }
    ++m_factorizations;
}

// A change that reaches the second half: the ordinary factor and the flipped one are
// independent and are refactorized side by side where the timing per row finds two threads
// faster (the same factors either way), then the interface.
bool EffectiveMatrix::refactorizeBothFactors(int firstColumn, int lastColumn) {
    int infoTop = 0, infoBottom = 0, rowsBottom = 0;
    const bool two = m_refactorThreads.nextUsesTwo();
    const auto t0 = std::chrono::steady_clock::now();
    forEachOnTwo(two, 2, [&](std::size_t part, int) {
        if (part == 0) {
            infoTop = m_band.refactorize(m_S, firstColumn, lastColumn);
        } else {
            infoBottom = m_split.refactorizeSecondHalf(m_S, firstColumn, lastColumn, rowsBottom);
        }
    });
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const int rowsTop = m_band.lastRefactorizedColumn() - firstColumn + 1;
    m_refactorThreads.record(two, seconds / static_cast<double>(std::max(1, rowsTop + rowsBottom)));
    return infoTop == 0 && infoBottom == 0 && m_split.refactorizeInterface(m_S, m_band) == 0;
}

// Baseline: the same matrix as a general sparse one (upper triangle), AMD ordering.
void EffectiveMatrix::factorizeSparse() {
    std::vector<Eigen::Triplet<double>> entries;
    entries.reserve(static_cast<std::size_t>(m_n) * static_cast<std::size_t>(m_S.superDiagonals() + 1));
    for (int j = 0; j < m_n; ++j) {
        for (int i = std::max(0, j - m_S.superDiagonals()); i <= j; ++i) {
            const double v = m_S.at(i, j);
            if (v != 0.0) {
                entries.emplace_back(i, j, v);
            }
        }
    }
    Eigen::SparseMatrix<double> sparse(m_n, m_n);
    sparse.setFromTriplets(entries.begin(), entries.end());
    m_sparse = std::make_unique<Sparse>();
    m_sparse->ldlt.compute(sparse);
}

void EffectiveMatrix::setKind(LinearSolverKind kind) {
    if (kind == m_kind) {
        return;
    }
    m_kind = kind;
    factorize();
    --m_factorizations; // the same matrix again: not a factorization of the run
}

void EffectiveMatrix::solveInPlace(double* b) const {
    ++m_solves;
    if (m_kind == LinearSolverKind::Band) {
        if (m_splitSolve) {
            m_split.solveInPlace(m_band, b);
        } else {
            m_band.solveInPlace(b);
        }
        return;
    }
    Eigen::Map<Eigen::VectorXd> x(b, m_n);
    x = m_sparse->ldlt.solve(x).eval();
}

std::vector<SparseColumn> EffectiveMatrix::unitColumns(const std::vector<int>& dofs, double relativeCutoff) {
    std::vector<SparseColumn> out(dofs.size());
    if (m_kind != LinearSolverKind::Band || !m_splitSolve || dofs.size() < 2) {
        for (std::size_t i = 0; i < dofs.size(); ++i) {
            out[i] = unitColumn(dofs[i], relativeCutoff);
        }
        return out;
    }
    for (std::vector<double>& x : m_columnScratch) {
        x.resize(static_cast<std::size_t>(m_n), 0.0);
    }
    const bool two = m_columnThreads.nextUsesTwo();
    const auto t0 = std::chrono::steady_clock::now();
    forEachOnTwo(two, dofs.size(), [&](std::size_t i, int thread) {
        std::vector<double>& x = m_columnScratch[thread];
        SparseColumn& col = out[i];
        m_band.solveUnitInPlace(dofs[i], x.data(), relativeCutoff, col.first, col.last, m_columnReach[thread]);
        col.values.assign(x.begin() + col.first, x.begin() + col.last + 1);
        std::fill(x.begin() + col.first, x.begin() + col.last + 1, 0.0);
    });
    // Per column: a batch's size varies with the step.
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    m_columnThreads.record(two, seconds / static_cast<double>(dofs.size()));
    return out;
}

SparseColumn EffectiveMatrix::unitColumn(int d, double relativeCutoff) {
    m_unit.resize(static_cast<std::size_t>(m_n), 0.0);
    SparseColumn col;
    if (m_kind == LinearSolverKind::Band) {
        m_band.solveUnitInPlace(d, m_unit.data(), relativeCutoff, col.first, col.last);
        col.values.assign(m_unit.begin() + col.first, m_unit.begin() + col.last + 1);
        std::fill(m_unit.begin() + col.first, m_unit.begin() + col.last + 1, 0.0);
        return col;
    }
    std::fill(m_unit.begin(), m_unit.end(), 0.0);
    m_unit[static_cast<std::size_t>(d)] = 1.0;
    solveInPlace(m_unit.data());
    double xMax = 0.0;
    for (double v : m_unit) {
        xMax = std::max(xMax, std::abs(v));
    }
    col.first = 0;
    col.last = m_n - 1;
    while (col.last > col.first && std::abs(m_unit[static_cast<std::size_t>(col.last)]) < relativeCutoff * xMax) {
        --col.last;
    }
    while (col.first < col.last && std::abs(m_unit[static_cast<std::size_t>(col.first)]) < relativeCutoff * xMax) {
        ++col.first;
    }
    col.values.assign(m_unit.begin() + col.first, m_unit.begin() + col.last + 1);
    std::fill(m_unit.begin(), m_unit.end(), 0.0);
    return col;
}

} // namespace catenary
