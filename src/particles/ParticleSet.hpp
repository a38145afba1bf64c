#pragma once
// Particle data as a structure of arrays: one contiguous array per named field, addressed
// through typed handles obtained once (no string look-ups in loops).
#include <optional>
#include <string>
#include <vector>

#include "core/Types.hpp"
#include "io/PointTable.hpp"

namespace spherule {

struct ScalarField { int slot = -1; };
struct VectorField { int slot = -1; };
struct IntField { int slot = -1; };

// A NaN or infinity in the particle state: the field ("position" for the coordinates) and the
// first particle (index) holding one.
struct NonFiniteValue {
    std::string field;
    std::size_t particle = 0;
    std::size_t particles = 0;  // how many particles hold one in that field
};

template <int Dim>
class ParticleSet {
public:
    using VecD = Vec<Dim>;

    std::size_t size() const { return position_.size(); }
    void resize(std::size_t n);

    std::vector<VecD>& positions() { return position_; }
    const std::vector<VecD>& positions() const { return position_; }
    std::vector<Index>& ids() { return id_; }
    const std::vector<Index>& ids() const { return id_; }

    // Registers a field (or returns the existing one of that name). `written` fields go to
    // the .vtu output and are read back on restart.
    ScalarField addScalar(const std::string& name, double initial = 0.0, bool written = true);
    VectorField addVector(const std::string& name, bool written = true);
    IntField addInt(const std::string& name, std::int64_t initial = 0, bool written = true);

    std::optional<ScalarField> findScalar(const std::string& name) const;
    std::optional<VectorField> findVector(const std::string& name) const;
    std::optional<IntField> findInt(const std::string& name) const;

    std::vector<double>& operator[](ScalarField f) { return scalars_[f.slot].values; }
    const std::vector<double>& operator[](ScalarField f) const { return scalars_[f.slot].values; }
    std::vector<VecD>& operator[](VectorField f) { return vectors_[f.slot].values; }
    const std::vector<VecD>& operator[](VectorField f) const { return vectors_[f.slot].values; }
    std::vector<std::int64_t>& operator[](IntField f) { return ints_[f.slot].values; }
    const std::vector<std::int64_t>& operator[](IntField f) const { return ints_[f.slot].values; }

    // Applies a permutation to every field: new particle i is old particle newToOld[i].
    void reorder(const std::vector<Index>& newToOld);

    // The first real field (positions first, then in registration order, written or not)
    // with a non-finite value; empty when every value is finite.
    std::optional<NonFiniteValue> findNonFinite() const;

    // Output/restart: positions (z = 0 in 2D), `id` and every written field.
    PointTable toTable() const;
    // Replaces the particles by a table's content; every field registered before the call
    // must be present in the table (restart), others in the table are added as fields.
    void fromTable(const PointTable& table, const std::string& sourceName);

private:
    template <class T>
    struct Named {
        std::string name;
        bool written = true;
        T initial{};
        std::vector<T> values;
    };
    std::vector<VecD> position_;
    std::vector<Index> id_;
    std::vector<Named<double>> scalars_;
    std::vector<Named<VecD>> vectors_;
    std::vector<Named<std::int64_t>> ints_;
};

extern template class ParticleSet<2>;
extern template class ParticleSet<3>;

}  // namespace spherule
