// The pair-operator sparsity pattern (operators/PairMatrix.hpp): every pair and diagonal slot
// addresses its own entry, for scalar and block unknowns, and an unchanged neighbour
// structure keeps the pattern (build returns false, the values stay).
#include <gtest/gtest.h>

#include <set>

#include "OperatorTestLattice.hpp"
#include "operators/PairMatrix.hpp"

namespace spherule {
namespace {

using test::OperatorLattice;

// Writes a distinct value into every slot and reads each back at its (row, column).
void checkSlots(const NeighbourList<2>& nl, PairMatrix& matrix, int B)
{
    const std::size_t n = nl.particles();
    const SparseMatrix& A = matrix.matrix();
    ASSERT_EQ(A.rows(), static_cast<Eigen::Index>(n) * B);
    ASSERT_EQ(A.nonZeros(), static_cast<Eigen::Index>((nl.pairs() + n) * B * B));
    std::set<std::int64_t> slots;
    auto value = [](std::int64_t row, std::int64_t column) { return 1.0 + static_cast<double>(row) * 1e4 + column; };
    for (std::size_t a = 0; a < n; ++a)
        for (int i = 0; i < B; ++i)
            for (int j = 0; j < B; ++j) {
                const std::int64_t slot = matrix.diagonalSlot(a, i, j);
                EXPECT_TRUE(slots.insert(slot).second);
                matrix.values()[slot] = value(static_cast<std::int64_t>(a) * B + j, static_cast<std::int64_t>(a) * B + i);
                for (auto p = nl.offset[a]; p < nl.offset[a + 1]; ++p) {
                    const std::int64_t pairSlot = matrix.pairSlot(p, i, j);
                    EXPECT_TRUE(slots.insert(pairSlot).second);
                    matrix.values()[pairSlot] =
                        value(static_cast<std::int64_t>(nl.neighbour[p]) * B + j, static_cast<std::int64_t>(a) * B + i);
                }
            }
    EXPECT_EQ(static_cast<Eigen::Index>(slots.size()), A.nonZeros());
    for (Eigen::Index column = 0; column < A.outerSize(); ++column)
        for (SparseMatrix::InnerIterator it(A, column); it; ++it) EXPECT_EQ(it.value(), value(it.row(), it.col()));
}

TEST(PairMatrix, SlotsAddressTheirEntriesForScalarAndBlockUnknowns)
{
    OperatorLattice lattice(0.2);
    for (const int B : {1, 2}) {
        PairMatrix matrix;
        ASSERT_TRUE(matrix.build(lattice.neighbours.offset, lattice.neighbours.neighbour, B));
        EXPECT_EQ(matrix.blockSize(), B);
        checkSlots(lattice.neighbours, matrix, B);
    }
}

TEST(PairMatrix, RowsAreSortedWithTheDiagonalMergedIn)
{
    OperatorLattice lattice(0.2);
    PairMatrix matrix;
    matrix.build(lattice.neighbours.offset, lattice.neighbours.neighbour, 1);
    const SparseMatrix& A = matrix.matrix();
    for (Eigen::Index column = 0; column < A.outerSize(); ++column) {
        Eigen::Index previous = -1;
        bool diagonal = false;
        for (SparseMatrix::InnerIterator it(A, column); it; ++it) {
            EXPECT_GT(it.row(), previous);
            previous = it.row();
            diagonal = diagonal || it.row() == column;
        }
        EXPECT_TRUE(diagonal) << "column " << column;
    }
}

TEST(PairMatrix, AnUnchangedNeighbourStructureKeepsThePattern)
{
    OperatorLattice lattice(0.2);
    const auto& nl = lattice.neighbours;
    PairMatrix matrix;
    ASSERT_TRUE(matrix.build(nl.offset, nl.neighbour, 1));
    matrix.values()[matrix.diagonalSlot(3, 0, 0)] = 42.0;
    const int* inner = matrix.matrix().innerIndexPtr();
    EXPECT_FALSE(matrix.build(nl.offset, nl.neighbour, 1));  // same structure: kept as it is
    EXPECT_EQ(matrix.matrix().innerIndexPtr(), inner);
    EXPECT_EQ(matrix.values()[matrix.diagonalSlot(3, 0, 0)], 42.0);
    EXPECT_TRUE(matrix.build(nl.offset, nl.neighbour, 2));  // another block size
    EXPECT_TRUE(matrix.build(nl.offset, nl.neighbour, 1));

    // Particles that moved (different pairs): a new pattern.
    OperatorLattice moved(0.45, 5);
    EXPECT_TRUE(matrix.build(moved.neighbours.offset, moved.neighbours.neighbour, 1));
    checkSlots(moved.neighbours, matrix, 1);
}

}  // namespace
}  // namespace spherule
