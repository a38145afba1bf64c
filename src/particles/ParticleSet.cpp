#include "particles/ParticleSet.hpp"

#include <cmath>

#include "core/Error.hpp"

namespace spherule {

namespace {
template <class List>
int slotOf(const List& list, const std::string& name)
{
    for (std::size_t i = 0; i < list.size(); ++i)
        if (list[i].name == name) return static_cast<int>(i);
    return -1;
}

template <class T>
void permute(std::vector<T>& values, const std::vector<Index>& newToOld, std::vector<T>& scratch)
{
    scratch.resize(values.size());
    for (std::size_t i = 0; i < newToOld.size(); ++i) scratch[i] = values[newToOld[i]];
    values.swap(scratch);
}
}  // namespace

template <int Dim>
void ParticleSet<Dim>::resize(std::size_t n)
{
    position_.resize(n, VecD::Zero());
    id_.resize(n, 0);
    for (auto& f : scalars_) f.values.resize(n, f.initial);
    for (auto& f : vectors_) f.values.resize(n, VecD::Zero());
    for (auto& f : ints_) f.values.resize(n, f.initial);
}

template <int Dim>
ScalarField ParticleSet<Dim>::addScalar(const std::string& name, double initial, bool written)
{
    int slot = slotOf(scalars_, name);
    if (slot < 0) {
        scalars_.push_back({name, written, initial, std::vector<double>(size(), initial)});
        slot = static_cast<int>(scalars_.size()) - 1;
    }
    return {slot};
}

template <int Dim>
VectorField ParticleSet<Dim>::addVector(const std::string& name, bool written)
{
    int slot = slotOf(vectors_, name);
    if (slot < 0) {
        vectors_.push_back({name, written, VecD::Zero(), std::vector<VecD>(size(), VecD::Zero())});
        slot = static_cast<int>(vectors_.size()) - 1;
    }
    return {slot};
}

template <int Dim>
IntField ParticleSet<Dim>::addInt(const std::string& name, std::int64_t initial, bool written)
{
    int slot = slotOf(ints_, name);
    if (slot < 0) {
        ints_.push_back({name, written, initial, std::vector<std::int64_t>(size(), initial)});
        slot = static_cast<int>(ints_.size()) - 1;
    }
    return {slot};
}

template <int Dim>
std::optional<ScalarField> ParticleSet<Dim>::findScalar(const std::string& name) const
{
    const int slot = slotOf(scalars_, name);
    return slot < 0 ? std::nullopt : std::optional<ScalarField>(ScalarField{slot});
}

template <int Dim>
std::optional<VectorField> ParticleSet<Dim>::findVector(const std::string& name) const
{
    const int slot = slotOf(vectors_, name);
    return slot < 0 ? std::nullopt : std::optional<VectorField>(VectorField{slot});
}

template <int Dim>
std::optional<IntField> ParticleSet<Dim>::findInt(const std::string& name) const
{
    const int slot = slotOf(ints_, name);
    return slot < 0 ? std::nullopt : std::optional<IntField>(IntField{slot});
}

template <int Dim>
void ParticleSet<Dim>::reorder(const std::vector<Index>& newToOld)
{
    if (newToOld.size() != size()) throw Error("ParticleSet::reorder: permutation size mismatch");
    std::vector<VecD> vecScratch;
    std::vector<double> realScratch;
    std::vector<std::int64_t> intScratch;
    permute(position_, newToOld, vecScratch);
    permute(id_, newToOld, intScratch);
    for (auto& f : scalars_) permute(f.values, newToOld, realScratch);
    for (auto& f : vectors_) permute(f.values, newToOld, vecScratch);
    for (auto& f : ints_) permute(f.values, newToOld, intScratch);
}

template <int Dim>
std::optional<NonFiniteValue> ParticleSet<Dim>::findNonFinite() const
{
    auto scan = [](const std::string& name, const auto& values,
                   auto finite) -> std::optional<NonFiniteValue> {
        std::optional<NonFiniteValue> found;
        for (std::size_t a = 0; a < values.size(); ++a) {
            if (finite(values[a])) continue;
            if (!found) found = NonFiniteValue{name, a, 0};
            ++found->particles;
        }
        return found;
    };
    const auto finiteVector = [](const VecD& v) { return v.allFinite(); };
    const auto finiteScalar = [](double v) { return std::isfinite(v); };
    if (auto found = scan("position", position_, finiteVector)) return found;
    for (const auto& f : scalars_)
        if (auto found = scan(f.name, f.values, finiteScalar)) return found;
    for (const auto& f : vectors_)
        if (auto found = scan(f.name, f.values, finiteVector)) return found;
    return std::nullopt;
}

template <int Dim>
PointTable ParticleSet<Dim>::toTable() const
{
    const std::size_t n = size();
    PointTable t;
    t.points.assign(3 * n, 0.0);
    for (std::size_t i = 0; i < n; ++i)
        for (int d = 0; d < Dim; ++d) t.points[3 * i + d] = position_[i][d];

    PointArray idArray{"id", 1, true, {}, std::vector<std::int64_t>(id_.begin(), id_.end())};
    t.arrays.push_back(std::move(idArray));
    for (const auto& f : scalars_)
        if (f.written) t.arrays.push_back({f.name, 1, false, f.values, {}});
    for (const auto& f : vectors_) {
        if (!f.written) continue;
        PointArray a{f.name, 3, false, std::vector<double>(3 * n, 0.0), {}};
        for (std::size_t i = 0; i < n; ++i)
            for (int d = 0; d < Dim; ++d) a.real[3 * i + d] = f.values[i][d];
        t.arrays.push_back(std::move(a));
    }
    for (const auto& f : ints_)
        if (f.written) t.arrays.push_back({f.name, 1, true, {}, f.values});
    return t;
}

template <int Dim>
void ParticleSet<Dim>::fromTable(const PointTable& t, const std::string& sourceName)
{
    const std::size_t n = t.size();
    auto missing = [&](const std::string& name) {
        return Error(SourceLocation{sourceName, 0, 0}, name, "point array missing from the particle file");
    };
    auto wrongShape = [&](const PointArray& a, const char* expected) {
        return Error(SourceLocation{sourceName, 0, 0}, a.name, std::string("point array is not ") + expected);
    };

    resize(n);
    for (std::size_t i = 0; i < n; ++i)
        for (int d = 0; d < Dim; ++d) position_[i][d] = t.points[3 * i + d];

    const PointArray* idArray = t.find("id");
    if (!idArray) throw missing("id");
    if (!idArray->integer || idArray->components != 1) throw wrongShape(*idArray, "an Int64 scalar");
    for (std::size_t i = 0; i < n; ++i) id_[i] = idArray->ints[i];

    for (const PointArray& a : t.arrays) {
        if (a.name == "id") continue;
        if (a.integer) {
            if (a.components != 1) throw wrongShape(a, "an integer scalar");
            ints_[addInt(a.name).slot].values = a.ints;
        } else if (a.components == 1) {
            scalars_[addScalar(a.name).slot].values = a.real;
        } else if (a.components == 3) {
            auto& values = vectors_[addVector(a.name).slot].values;
            values.resize(n);
            for (std::size_t i = 0; i < n; ++i)
                for (int d = 0; d < Dim; ++d) values[i][d] = a.real[3 * i + d];
        } else {
            throw wrongShape(a, "a scalar or a 3-vector");
        }
    }
    auto requireWritten = [&](const auto& list) {
        for (const auto& f : list)
            if (f.written && !t.find(f.name)) throw missing(f.name);
    };
    requireWritten(scalars_);
    requireWritten(vectors_);
    requireWritten(ints_);
}

template class ParticleSet<2>;
template class ParticleSet<3>;

}  // namespace spherule
