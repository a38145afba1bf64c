#pragma once
// Cell list (counting sort) and CSR neighbour lists with cached pair terms, computed once
// per neighbour update and reused by every operator (ARCHITECTURE.md).
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "core/Types.hpp"
#include "kernels/Kernel.hpp"

namespace spherule {

template <int Dim>
struct DomainBox {
    Vec<Dim> min = Vec<Dim>::Zero();
    Vec<Dim> max = Vec<Dim>::Zero();
    std::array<bool, Dim> periodic{};  // per axis; min/max are the period where true
    bool bounded = false;  // min/max given by constant/domain: a particle outside has escaped
    bool anyPeriodic() const;
    // r_a - r_b under the minimum-image convention on periodic axes.
    Vec<Dim> separation(const Vec<Dim>& a, const Vec<Dim>& b) const;
    void wrap(Vec<Dim>& x) const;  // bring x into [min, max) on periodic axes
};

// Defined here so that the pair search inlines them.
template <int Dim>
inline bool DomainBox<Dim>::anyPeriodic() const {
    for (bool p : periodic)
        if (p) return true;
    return false;
}

template <int Dim>
inline Vec<Dim> DomainBox<Dim>::separation(const Vec<Dim>& a, const Vec<Dim>& b) const {
    Vec<Dim> d = a - b;
    for (int k = 0; k < Dim; ++k) {
        if (!periodic[k]) continue;
        const double length = max[k] - min[k];
        d[k] -= length * std::nearbyint(d[k] / length);  // exact no-op when |d| < length/2
    }
    return d;
}

template <int Dim>
inline void DomainBox<Dim>::wrap(Vec<Dim>& x) const {
    for (int k = 0; k < Dim; ++k) {
        if (!periodic[k]) continue;
        const double length = max[k] - min[k];
        if (x[k] >= min[k] && x[k] < max[k]) continue;
        x[k] -= length * std::floor((x[k] - min[k]) / length);
        if (x[k] >= max[k]) x[k] -= length;  // round-off just below min lands on max
        if (x[k] < min[k]) x[k] = min[k];
    }
}

template <int Dim>
class CellList {
public:
    // Bins `x` into cubic cells of side >= cellSize covering the particles' bounding box
    // (and the domain on periodic axes). Counting sort: O(N).
    void build(const std::vector<Vec<Dim>>& x, double cellSize, const DomainBox<Dim>& domain);
    // Particle order that walks cells in sequence, for ParticleSet::reorder (new -> old).
    std::vector<Index> cellOrder() const;

    // Cell (i_0, .., i_{Dim-1}) of the position x (periodic axes wrapped).
    std::array<int, Dim> cellIndex(const Vec<Dim>& x) const;
    int linearIndex(const std::array<int, Dim>& i) const;  // axis 0 fastest
    std::size_t numCells() const { return cellStart.empty() ? 0 : cellStart.size() - 1; }
    std::size_t memoryBytes() const;

    // Internal layout, exposed for NeighbourList.
    std::array<int, Dim> cells{};
    Vec<Dim> origin = Vec<Dim>::Zero();
    double cellSize = 0;                      // requested minimum cell side
    Vec<Dim> cellWidth = Vec<Dim>::Zero();    // actual side per axis (>= cellSize)
    std::array<bool, Dim> periodic{};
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
    // The pairs alone (neighbour, rab, r) within radius, for a pair force whose range is
    // not the kernel's; W, gradW and F are left as they were. radiusName names the radius
    // in errors.
    void buildPairs(const std::vector<Vec<Dim>>& x, double radius, const DomainBox<Dim>& domain,
                    const std::string& radiusName);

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

private:
    std::vector<int> rowCount_;        // pass 1 result, per particle
    std::vector<Vec<Dim>> sortedX_;    // positions in cell order, for locality of the search
};

// The pairs within a radius for a force with a range of its own, from a list searched at
// radius + skin and searched again only when some particle has moved more than skin/2 since
// (Verlet 1967); between searches only r_ab and |r_ab| of the listed pairs are recomputed.
// Pairs beyond the radius stay listed: a loop over list() tests r itself. The pairs within
// the radius, their order and their r_ab do not depend on when the list was searched.
template <int Dim>
class SkinPairList {
public:
    void update(const std::vector<Vec<Dim>>& x, double radius, double skin, const DomainBox<Dim>& domain,
                const std::string& radiusName);
    const NeighbourList<Dim>& list() const { return list_; }
    long long searches() const { return searches_; }

private:
    NeighbourList<Dim> list_;
    std::vector<Vec<Dim>> searchedAt_;  // positions at the last search
    double searchedRadius_ = -1;
    long long searches_ = 0;
};

extern template class CellList<2>;
extern template class CellList<3>;
extern template class NeighbourList<2>;
extern template class NeighbourList<3>;
extern template class SkinPairList<2>;
extern template class SkinPairList<3>;

}  // namespace spherule
