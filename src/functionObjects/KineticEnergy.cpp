#include "functionObjects/KineticEnergy.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "particles/FieldNames.hpp"

namespace spherule {

namespace {
template <int Dim>
VectorField velocityOf(const Dictionary& dict, const ParticleSet<Dim>& particles)
{
    const auto U = particles.findVector(fieldName::velocity);
    if (!U) throw dict.error("type", "kineticEnergy needs the velocity field U (flow on)");
    return *U;
}
}  // namespace

template <int Dim>
KineticEnergy<Dim>::KineticEnergy(std::string name, const Dictionary& dict, const std::filesystem::path& file,
                                  const ParticleSet<Dim>& particles)
    : FunctionObject<Dim>(std::move(name), dict),
      mass_(*particles.findScalar(fieldName::mass)),
      velocity_(velocityOf(dict, particles)),
      out_(file, {"kineticEnergy", "maxSpeed"})
{
}

template <int Dim>
void KineticEnergy<Dim>::write(const FunctionObjectContext<Dim>& context)
{
    const auto& m = context.particles[mass_];
    const auto& U = context.particles[velocity_];
    double energy = 0, speed2 = 0;
    for (std::size_t a = 0; a < m.size(); ++a) {
        const double u2 = U[a].squaredNorm();
        energy += 0.5 * m[a] * u2;
        speed2 = std::max(speed2, u2);
    }
    const std::array<double, 2> row{energy, std::sqrt(speed2)};
    out_.write(context.time, row);
}

template class KineticEnergy<2>;
template class KineticEnergy<3>;

}  // namespace spherule
