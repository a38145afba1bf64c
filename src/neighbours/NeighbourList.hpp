#pragma once
// Cell list (counting sort) and CSR neighbour lists with cached pair terms, computed once
// per neighbour update and reused by every operator (ARCHITECTURE.md).
#include <array>
#include <cstdint>
#include <vector>

#include "core/Types.hpp"
#include "kernels/Kernel.hpp"

namespace spherule {

template <int Dim>
struct DomainBox {
    Vec<Dim> min = Vec<Dim>::Zero();
    Vec<Dim> max = Vec<Dim>::Zero();
    std::array<bool, Dim> periodic{};  // per axis; min/max are the period where true
    bool anyPeriodic() const;
    // r_a - r_b under the minimum-image convention on periodic axes.
    Vec<Dim> separation(const Vec<Dim>& a, const Vec<Dim>& b) const;
    void wrap(Vec<Dim>& x) const;  // bring x into [min, max) on periodic axes
};

template <int Dim>
class CellList {
public:
    // Bins `x` into cubic cells of side >= cellSize covering the particles' bounding box
    // (and the domain on periodic axes). Counting sort: O(N).
    void build(const std::vector<Vec<Dim>>& x, double cellSize, const DomainBox<Dim>& domain);
    // Particle order that walks cells in sequence, for ParticleSet::reorder (new -> old).
    std::vector<Index> cellOrder() const;

    // Internal layout, exposed for NeighbourList.
    std::array<int, Dim> cells{};
    Vec<Dim> origin = Vec<Dim>::Zero();
    double cellSize = 0;
    std::vector<int> cellStart;      // size numCells + 1
    std::vector<int> particleInCell; // particles sorted by cell
    std::vector<int> cellOfParticle;
};

template <int Dim>
class NeighbourList {
public:
    // All pairs a != b with |r_ab| < kernel.support() (minimum image on periodic axes),
    // and the cached pair terms. Storage is reused between builds (no reallocation when
    // the pair count does not grow).
    void build(const std::vector<Vec<Dim>>& x, const Kernel<Dim>& kernel, const DomainBox<Dim>& domain,
               double eta2);

    std::size_t particles() const { return offset.empty() ? 0 : offset.size() - 1; }
    std::size_t pairs() const { return neighbour.size(); }
    std::size_t memoryBytes() const;

    // CSR: neighbours of a are neighbour[offset[a] .. offset[a+1]).
    std::vector<std::int64_t> offset;
    std::vector<int> neighbour;
    // Cached per pair (same index as neighbour):
    std::vector<Vec<Dim>> rab;    // r_a - r_b (minimum image)
    std::vector<double> r;        // |r_ab|
    std::vector<double> W;        // W(r)
    std::vector<Vec<Dim>> gradW;  // grad_a W_ab = dW/dr * r_ab / r
    std::vector<double> F;        // r_ab . grad_a W_ab / (r^2 + eta^2)  (<= 0)

    CellList<Dim> cellList;
};

extern template class NeighbourList<2>;
extern template class NeighbourList<3>;

}  // namespace spherule
