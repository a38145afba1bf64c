#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#ifdef __linux__
#include <sys/mman.h>
#endif

#include "core/Error.hpp"
#include "neighbours/NeighbourList.hpp"

namespace spherule {

namespace {

// The distinct cells adjacent to cell i along one axis (itself included): 1 to 3 of them.
// Wrapped on periodic axes; a period of one or two cells must not list a cell twice.
int adjacentCells(int i, int cells, bool periodic, std::array<int, 3>& out) {
    int count = 0;
    for (int offset = -1; offset <= 1; ++offset) {
        int j = i + offset;
        if (periodic) {
            j = (j + cells) % cells;
        } else if (j < 0 || j >= cells) {
            continue;
        }
        bool seen = false;
        for (int k = 0; k < count; ++k) seen = seen || out[k] == j;
        if (!seen) out[count++] = j;
    }
    return count;
}

// Calls visit(cell) for the non-empty cells adjacent to `cell` (itself included, 3^Dim at
// most) in increasing order of their first particle: on a particle set in cell order
// (CellList::cellOrder) every cell is a contiguous index range, so the neighbours of a row
// then come out sorted by index and the row needs no sort.
template <int Dim, class Visit>
void forEachAdjacentCell(const CellList<Dim>& cellList, int cell, Visit&& visit) {
    std::array<int, Dim> index{};
    int rest = cell;
    for (int d = 0; d < Dim; ++d) {
        index[d] = rest % cellList.cells[d];
        rest /= cellList.cells[d];
    }
    std::array<std::array<int, 3>, Dim> adjacent{};
    std::array<int, Dim> count{};
    for (int d = 0; d < Dim; ++d)
        count[d] = adjacentCells(index[d], cellList.cells[d], cellList.periodic[d], adjacent[d]);
    std::array<std::pair<int, int>, 27> stencil{};  // (first particle, cell)
    int size = 0;
    const auto add = [&](int other) {
        const int begin = cellList.cellStart[other];
        if (begin < cellList.cellStart[other + 1]) stencil[size++] = {cellList.particleInCell[begin], other};
    };
    if constexpr (Dim == 2) {
        for (int j = 0; j < count[1]; ++j)
            for (int i = 0; i < count[0]; ++i) add(cellList.linearIndex({adjacent[0][i], adjacent[1][j]}));
    } else {
        for (int k = 0; k < count[2]; ++k)
            for (int j = 0; j < count[1]; ++j)
                for (int i = 0; i < count[0]; ++i)
                    add(cellList.linearIndex({adjacent[0][i], adjacent[1][j], adjacent[2][k]}));
    }
    // Insertion sort: at most 27 entries, usually nearly ordered.
    for (int i = 1; i < size; ++i)
        for (int j = i; j > 0 && stencil[j].first < stencil[j - 1].first; --j) std::swap(stencil[j], stencil[j - 1]);
    for (int i = 0; i < size; ++i) visit(stencil[i].second);
}

// The smallest t with sqrt(t) >= support, so that the test r^2 < t is exactly r < support
// (sqrt is correctly rounded and monotone; support^2 alone may admit r == support).
double squaredCutoff(double support) {
    double t = support * support;
    while (std::sqrt(t) < support) t = std::nextafter(t, 2 * t + 1);
    while (std::sqrt(std::nextafter(t, 0.0)) >= support) t = std::nextafter(t, 0.0);
    return t;
}

// Resize a pair array without preserving its contents (every entry is rewritten). On growth,
// allocate with 1/8 slack so a slowly growing pair count does not reallocate at every build,
// and ask for transparent huge pages before first touch: the pair arrays reach gigabytes, and
// with 4 KiB pages the first build is dominated by page faults (and later ones pay TLB misses).
template <class T>
void resizePairArray(std::vector<T>& v, std::size_t n) {
    if (n > v.capacity()) {
        v = std::vector<T>();  // release first: lower peak memory
        v.reserve(n + n / 8);
#ifdef __linux__
        constexpr std::uintptr_t hugePage = std::uintptr_t(1) << 21;
        const auto begin = reinterpret_cast<std::uintptr_t>(v.data());
        const std::uintptr_t end = begin + v.capacity() * sizeof(T);
        const std::uintptr_t alignedBegin = (begin + hugePage - 1) & ~(hugePage - 1);
        if (end > alignedBegin + hugePage)
            madvise(reinterpret_cast<void*>(alignedBegin), (end - alignedBegin) & ~(hugePage - 1), MADV_HUGEPAGE);
#endif
    }
    v.resize(n);
}

}  // namespace

template <int Dim>
void NeighbourList<Dim>::build(const std::vector<Vec<Dim>>& x, const Kernel<Dim>& kernel,
                               const DomainBox<Dim>& domain, double eta2) {
    if (!(eta2 >= 0)) throw Error("neighbour list: eta^2 must be non-negative");
    buildPairs(x, kernel.support(), domain, "the kernel support radius");
    resizePairArray(W, neighbour.size());
    resizePairArray(gradW, neighbour.size());
    resizePairArray(F, neighbour.size());
    const int n = static_cast<int>(x.size());
#pragma omp parallel for schedule(dynamic, 256)
    for (int a = 0; a < n; ++a) {
        for (std::int64_t p = offset[a]; p < offset[a + 1]; ++p) {
            const double dist = r[p];
            double w = 0, dW = 0;
            kernel.evaluate(dist, w, dW);
            W[p] = w;
            // a != b pairs may still coincide: the gradient of a radial kernel vanishes there.
            gradW[p] = dist > 0 ? Vec<Dim>(rab[p] * (dW / dist)) : Vec<Dim>::Zero();
            const double denominator = dist * dist + eta2;
            F[p] = denominator > 0 ? dist * dW / denominator : 0.0;
        }
    }
}

template <int Dim>
void NeighbourList<Dim>::buildPairs(const std::vector<Vec<Dim>>& x, double radius, const DomainBox<Dim>& domain,
                                    const std::string& radiusName) {
    const double radius2 = squaredCutoff(radius);
    // Minimum image finds one image per pair: a period shorter than two radii would
    // need several images of the same neighbour.
    for (int d = 0; d < Dim; ++d) {
        if (domain.periodic[d] && domain.max[d] - domain.min[d] < 2 * radius)
            throw Error("neighbour list: periodic length " + std::to_string(domain.max[d] - domain.min[d]) +
                        " along axis " + std::to_string(d) + " is shorter than twice " + radiusName + " (" +
                        std::to_string(2 * radius) + ")");
    }

    cellList.build(x, radius, domain);
    const int n = static_cast<int>(x.size());
    const std::vector<int>& cellStart = cellList.cellStart;
    const std::vector<int>& sorted = cellList.particleInCell;

    sortedX_.resize(n);
    rowCount_.resize(n);
    offset.resize(static_cast<std::size_t>(n) + 1);

#pragma omp parallel for schedule(static)
    for (int k = 0; k < n; ++k) sortedX_[k] = x[sorted[k]];

    // Pass 1: count the neighbours of every particle. Rows are walked in particle order so
    // that the writes (here and in pass 2) stream; on a set in cell order
    // (CellList::cellOrder) the reads of the adjacent cells stream too.
#pragma omp parallel for schedule(dynamic, 256)
    for (int a = 0; a < n; ++a) {
        const Vec<Dim> xa = x[a];
        int count = 0;
        forEachAdjacentCell<Dim>(cellList, cellList.cellOfParticle[a], [&](int other) {
            for (int kb = cellStart[other]; kb < cellStart[other + 1]; ++kb) {
                if (sorted[kb] == a) continue;
                if (domain.separation(xa, sortedX_[kb]).squaredNorm() < radius2) ++count;
            }
        });
        rowCount_[a] = count;
    }

    offset[0] = 0;
    for (int a = 0; a < n; ++a) offset[a + 1] = offset[a] + rowCount_[a];
    const std::size_t total = static_cast<std::size_t>(offset[n]);
    resizePairArray(neighbour, total);
    resizePairArray(rab, total);
    resizePairArray(r, total);

    // Pass 2: fill each row (written by one thread only) sorted by neighbour index, so the
    // output does not depend on the cell layout.
#pragma omp parallel for schedule(dynamic, 256)
    for (int a = 0; a < n; ++a) {
        const Vec<Dim> xa = x[a];
        const std::int64_t begin = offset[a], end = offset[a + 1];
        std::int64_t slot = begin;
        forEachAdjacentCell<Dim>(cellList, cellList.cellOfParticle[a], [&](int other) {
            for (int kb = cellStart[other]; kb < cellStart[other + 1]; ++kb) {
                const int b = sorted[kb];
                if (b == a) continue;
                const Vec<Dim> d = domain.separation(xa, sortedX_[kb]);
                if (d.squaredNorm() < radius2) {
                    neighbour[slot] = b;
                    rab[slot] = d;
                    ++slot;
                }
            }
        });
        // Already sorted when the particles are in cell order; otherwise sort and redo
        // r_ab (bit-identical: the same separation of the same two positions).
        if (!std::is_sorted(neighbour.begin() + begin, neighbour.begin() + end)) {
            std::sort(neighbour.begin() + begin, neighbour.begin() + end);
            for (std::int64_t p = begin; p < end; ++p) rab[p] = domain.separation(xa, x[neighbour[p]]);
        }
        for (std::int64_t p = begin; p < end; ++p) r[p] = rab[p].norm();
    }
}

template <int Dim>
std::size_t NeighbourList<Dim>::memoryBytes() const {
    return offset.capacity() * sizeof(std::int64_t) + neighbour.capacity() * sizeof(int) +
           (rab.capacity() + gradW.capacity() + sortedX_.capacity()) * sizeof(Vec<Dim>) +
           (r.capacity() + W.capacity() + F.capacity()) * sizeof(double) + rowCount_.capacity() * sizeof(int) +
           cellList.memoryBytes();
}

template <int Dim>
void SkinPairList<Dim>::update(const std::vector<Vec<Dim>>& x, double radius, double skin, const DomainBox<Dim>& domain,
                               const std::string& radiusName) {
    const int n = static_cast<int>(x.size());
    bool search = searchedAt_.size() != x.size() || searchedRadius_ != radius + skin;
    if (!search) {
        const double limit2 = 0.25 * skin * skin;
        int moved = 0;
#pragma omp parallel for schedule(static) reduction(max : moved)
        for (int a = 0; a < n; ++a)
            if (domain.separation(x[a], searchedAt_[a]).squaredNorm() > limit2) moved = 1;
        search = moved != 0;
    }
    if (search) {
        list_.buildPairs(x, radius + skin, domain, radiusName);
        searchedAt_ = x;
        searchedRadius_ = radius + skin;
        ++searches_;
        return;
    }
#pragma omp parallel for schedule(dynamic, 256)
    for (int a = 0; a < n; ++a) {
        for (std::int64_t p = list_.offset[a]; p < list_.offset[a + 1]; ++p) {
            list_.rab[p] = domain.separation(x[a], x[list_.neighbour[p]]);
            list_.r[p] = list_.rab[p].norm();
        }
    }
}

template class NeighbourList<2>;
template class NeighbourList<3>;
template class SkinPairList<2>;
template class SkinPairList<3>;

}  // namespace spherule
