#pragma once
// The sparsity pattern of a structurally symmetric SPH pair operator (ARCHITECTURE.md
// "Linear systems"): one block per neighbour pair of the CSR neighbour list plus the
// diagonal block, filled straight into Eigen's compressed column arrays (no triplets, no
// sorting: the neighbour rows are sorted by index and the diagonal is merged in). With row
// scaling the operators are symmetric, so row a's values go into column a.
#include <Eigen/SparseCore>
#include <cstdint>
#include <vector>

namespace spherule {

// The matrix type LinearSolver takes (the same alias as linearSolvers/LinearSolver.hpp's, so
// that operators need not depend on the solvers).
using SparseMatrix = Eigen::SparseMatrix<double>;

class PairMatrix {
public:
    // Unknown (a, i) is a * blockSize + i, i < blockSize. Rows of the neighbour list must be
    // sorted by neighbour index (NeighbourList guarantees it). Returns whether the pattern
    // differs from the previous build's; an unchanged one is kept as it is (only the values
    // are then to be written), and the solvers may keep their symbolic analysis.
    bool build(const std::vector<std::int64_t>& offset, const std::vector<int>& neighbour, int blockSize);

    SparseMatrix& matrix() { return matrix_; }
    const SparseMatrix& matrix() const { return matrix_; }
    int blockSize() const { return blockSize_; }

    // Value slot of entry (row (b, j), column (a, i)) for the pair p = (a, b) of the
    // neighbour list, and of the diagonal block's entry ((a, j), (a, i)).
    std::int64_t pairSlot(std::int64_t p, int i, int j) const
    {
        return pairBase_[p] + static_cast<std::int64_t>(i) * columnLength_[owner_[p]] + j;
    }
    std::int64_t diagonalSlot(std::size_t a, int i, int j) const
    {
        return diagonalBase_[a] + static_cast<std::int64_t>(i) * columnLength_[a] + j;
    }
    double* values() { return matrix_.valuePtr(); }

private:
    SparseMatrix matrix_;
    int blockSize_ = 1;
    std::vector<std::int64_t> pairBase_;      // per pair
    std::vector<int> owner_;                  // per pair: its row particle a
    std::vector<std::int64_t> diagonalBase_;  // per particle
    std::vector<std::int64_t> columnLength_;  // per particle: (neighbours + 1) * blockSize
    std::vector<std::int64_t> builtOffset_;   // the neighbour structure of the last build
    std::vector<int> builtNeighbour_;
};

}  // namespace spherule
