#include <algorithm>
#include <cstdint>
#include <utility>
#include <cmath>
#include <limits>
#include <string>

#include "core/Error.hpp"
#include "neighbours/NeighbourList.hpp"

namespace spherule {

template <int Dim>
void CellList<Dim>::build(const std::vector<Vec<Dim>>& x, double minCellSize, const DomainBox<Dim>& domain) {
    if (!(minCellSize > 0) || !std::isfinite(minCellSize))
        throw Error("cell list: cell size must be positive and finite, got " + std::to_string(minCellSize));
    const std::size_t n = x.size();
    if (n > static_cast<std::size_t>(std::numeric_limits<int>::max()))
        throw Error("cell list: " + std::to_string(n) + " particles exceed the int index range");
    cellSize = minCellSize;
    periodic = domain.periodic;

    // Bounding box of the particles on open axes; the period on periodic ones.
    Vec<Dim> lo = Vec<Dim>::Zero(), hi = Vec<Dim>::Zero();
    if (n > 0) {
        lo = x[0];
        hi = x[0];
    }
    for (std::size_t i = 0; i < n; ++i) {
        if (!x[i].allFinite())
            throw Error("cell list: particle " + std::to_string(i) + " has a non-finite position");
        lo = lo.cwiseMin(x[i]);
        hi = hi.cwiseMax(x[i]);
    }
    for (int d = 0; d < Dim; ++d) {
        if (!periodic[d]) continue;
        if (!(domain.max[d] > domain.min[d]))
            throw Error("cell list: periodic axis " + std::to_string(d) + " has an empty period");
        lo[d] = domain.min[d];
        hi[d] = domain.max[d];
    }

    // Cells per axis for a given side; a periodic axis divides its period evenly (side >= size).
    // Widen the cells if a far-off particle would make the grid much larger than N cells.
    const double maxCells = 2.0 * static_cast<double>(n) + 64.0;
    double side = minCellSize;
    while (true) {
        double total = 1;
        for (int d = 0; d < Dim; ++d) {
            const double extent = hi[d] - lo[d];
            double count = periodic[d] ? std::max(1.0, std::floor(extent / side)) : std::floor(extent / side) + 1;
            total *= count;
        }
        if (total <= maxCells) break;
        side *= 1.5;
    }
    std::size_t totalCells = 1;
    for (int d = 0; d < Dim; ++d) {
        const double extent = hi[d] - lo[d];
        origin[d] = lo[d];
        if (periodic[d]) {
            cells[d] = static_cast<int>(std::max(1.0, std::floor(extent / side)));
            cellWidth[d] = extent / cells[d];
            if (cellWidth[d] < minCellSize) {  // round-off in extent / side
                cells[d] = std::max(1, cells[d] - 1);
                cellWidth[d] = extent / cells[d];
            }
        } else {
            cells[d] = static_cast<int>(std::floor(extent / side)) + 1;
            cellWidth[d] = side;
        }
        totalCells *= static_cast<std::size_t>(cells[d]);
    }

    // Counting sort by cell: stable, so particles keep their order inside a cell.
    cellStart.assign(totalCells + 1, 0);
    cellOfParticle.resize(n);
    particleInCell.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const int c = linearIndex(cellIndex(x[i]));
        cellOfParticle[i] = c;
        ++cellStart[c + 1];
    }
    for (std::size_t c = 0; c < totalCells; ++c) cellStart[c + 1] += cellStart[c];
    // Fill from the back so that the write pointer ends at cellStart[c].
    for (std::size_t i = n; i-- > 0;) {
        const int c = cellOfParticle[i];
        particleInCell[--cellStart[c + 1]] = static_cast<int>(i);
    }
    // cellStart[c + 1] now holds the start of cell c: shift back by one.
    for (std::size_t c = 0; c < totalCells; ++c) cellStart[c] = cellStart[c + 1];
    cellStart[totalCells] = static_cast<int>(n);
}

template <int Dim>
std::array<int, Dim> CellList<Dim>::cellIndex(const Vec<Dim>& x) const {
    std::array<int, Dim> i{};
    for (int d = 0; d < Dim; ++d) {
        double t = (x[d] - origin[d]) / cellWidth[d];
        if (periodic[d]) t -= cells[d] * std::floor(t / cells[d]);  // wrap into [0, cells)
        const int c = static_cast<int>(std::floor(t));
        i[d] = std::clamp(c, 0, cells[d] - 1);
    }
    return i;
}

template <int Dim>
int CellList<Dim>::linearIndex(const std::array<int, Dim>& i) const {
    int c = i[Dim - 1];
    for (int d = Dim - 2; d >= 0; --d) c = c * cells[d] + i[d];
    return c;
}

namespace {

// Spreads the low 21 (3D) or 32 (2D) bits of v so that Dim keys interleave (Morton / Z order).
std::uint64_t spreadBits(std::uint64_t v, int dim) {
    std::uint64_t result = 0;
    const int bits = dim == 2 ? 32 : 21;
    for (int b = 0; b < bits; ++b) result |= ((v >> b) & 1u) << (dim * b);
    return result;
}

}  // namespace

template <int Dim>
std::vector<Index> CellList<Dim>::cellOrder() const {
    // Cells in Morton (Z) order, particles by index inside a cell: the cells adjacent to any
    // cell then lie close in memory at every scale, where the grid's row order would put
    // the neighbouring planes of a large 3D grid out of cache. O(N log N), called rarely.
    const std::size_t n = particleInCell.size();
    std::vector<std::pair<std::uint64_t, int>> keyed(n);
    for (std::size_t i = 0; i < n; ++i) {
        int rest = cellOfParticle[i];
        std::uint64_t key = 0;
        for (int d = 0; d < Dim; ++d) {
            key |= spreadBits(static_cast<std::uint64_t>(rest % cells[d]), Dim) << d;
            rest /= cells[d];
        }
        keyed[i] = {key, static_cast<int>(i)};
    }
    std::sort(keyed.begin(), keyed.end());
    std::vector<Index> order(n);
    for (std::size_t i = 0; i < n; ++i) order[i] = keyed[i].second;
    return order;
}

template <int Dim>
std::size_t CellList<Dim>::memoryBytes() const {
    return sizeof(int) * (cellStart.capacity() + particleInCell.capacity() + cellOfParticle.capacity());
}

template class CellList<2>;
template class CellList<3>;

}  // namespace spherule
