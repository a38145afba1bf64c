#include "operators/PairMatrix.hpp"

#include <limits>
#include <string>

#include "core/Error.hpp"

namespace spherule {

bool PairMatrix::build(const std::vector<std::int64_t>& offset, const std::vector<int>& neighbour, int blockSize)
{
    if (blockSize == blockSize_ && offset == builtOffset_ && neighbour == builtNeighbour_ &&
        matrix_.nonZeros() > 0)
        return false;
    const std::size_t n = offset.empty() ? 0 : offset.size() - 1;
    const std::int64_t B = blockSize;
    const std::int64_t pairs = static_cast<std::int64_t>(neighbour.size());
    const std::int64_t nnz = (pairs + static_cast<std::int64_t>(n)) * B * B;
    if (nnz > std::numeric_limits<int>::max())
        throw Error("PairMatrix: " + std::to_string(nnz) + " non-zeros exceed the 32-bit index range of the solvers");
    blockSize_ = blockSize;
    const auto size = static_cast<Eigen::Index>(n * static_cast<std::size_t>(B));
    matrix_.resize(size, size);
    matrix_.resizeNonZeros(static_cast<Eigen::Index>(nnz));
    int* outer = matrix_.outerIndexPtr();
    int* inner = matrix_.innerIndexPtr();
    pairBase_.resize(static_cast<std::size_t>(pairs));
    owner_.resize(static_cast<std::size_t>(pairs));
    diagonalBase_.resize(n);
    columnLength_.resize(n);

#pragma omp parallel for schedule(static)
    for (std::size_t a = 0; a < n; ++a) {
        const std::int64_t begin = offset[a], end = offset[a + 1];
        const std::int64_t length = (end - begin + 1) * B;
        // Columns (a, 0..B-1) are contiguous; the entries of earlier particles precede them.
        const std::int64_t start = (begin + static_cast<std::int64_t>(a)) * B * B;
        columnLength_[a] = length;
        std::int64_t k = 0;  // position of the row block within the column
        bool diagonalPlaced = false;
        auto place = [&](int row, std::int64_t pair) {
            const std::int64_t base = start + k * B;
            for (std::int64_t i = 0; i < B; ++i)
                for (std::int64_t j = 0; j < B; ++j)
                    inner[base + i * length + j] = static_cast<int>(static_cast<std::int64_t>(row) * B + j);
            if (pair < 0)
                diagonalBase_[a] = base;
            else {
                pairBase_[pair] = base;
                owner_[pair] = static_cast<int>(a);
            }
            ++k;
        };
        for (std::int64_t p = begin; p < end; ++p) {
            if (!diagonalPlaced && neighbour[p] > static_cast<int>(a)) {
                place(static_cast<int>(a), -1);
                diagonalPlaced = true;
            }
            place(neighbour[p], p);
        }
        if (!diagonalPlaced) place(static_cast<int>(a), -1);
        for (std::int64_t i = 0; i < B; ++i) outer[a * B + i] = static_cast<int>(start + i * length);
    }
    outer[n * static_cast<std::size_t>(B)] = static_cast<int>(nnz);
    builtOffset_ = offset;
    builtNeighbour_ = neighbour;
    return true;
}

}  // namespace spherule
