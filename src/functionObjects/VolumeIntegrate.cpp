#include "functionObjects/VolumeIntegrate.hpp"

#include <Eigen/Geometry>

#include "particles/FieldNames.hpp"

namespace spherule {

template <int Dim>
std::vector<std::string> VolumeIntegrate<Dim>::columns(const ParticleSet<Dim>& p)
{
    std::vector<std::string> c{"mass", "volume"};
    if (p.findScalar(fieldName::temperature) && p.findScalar(fieldName::capacity)) c.push_back("thermalEnergy");
    if (p.findScalar(fieldName::surfaceHeat)) c.push_back("surfaceHeat");
    if (p.findScalar(fieldName::latentEnergy)) c.push_back("latentEnergy");
    if (p.findScalar(fieldName::liquidFraction)) c.push_back("liquidFraction");
    if (p.findVector(fieldName::velocity)) {
        for (const char* axis : {"momentum_x", "momentum_y", "momentum_z"}) c.push_back(axis);
        if (Dim == 2) c.resize(c.size() - 1);
        if (Dim == 2) c.push_back("angularMomentum_z");
        else for (const char* axis : {"angularMomentum_x", "angularMomentum_y", "angularMomentum_z"}) c.push_back(axis);
    }
    return c;
}

template <int Dim>
VolumeIntegrate<Dim>::VolumeIntegrate(std::string name, const Dictionary& dict, const std::filesystem::path& file,
                                      const ParticleSet<Dim>& particles)
    : FunctionObject<Dim>(std::move(name), dict),
      mass_(*particles.findScalar(fieldName::mass)),
      density_(*particles.findScalar(fieldName::density)),
      temperature_(particles.findScalar(fieldName::temperature)),
      capacity_(particles.findScalar(fieldName::capacity)),
      latentEnergy_(particles.findScalar(fieldName::latentEnergy)),
      liquidFraction_(particles.findScalar(fieldName::liquidFraction)),
      surfaceHeat_(particles.findScalar(fieldName::surfaceHeat)),
      sensibleEnergy_(particles.findScalar(fieldName::sensibleEnergy)),
      velocity_(particles.findVector(fieldName::velocity)),
      out_(file, columns(particles))
{
    row_.resize(out_.columns().size());
}

template <int Dim>
void VolumeIntegrate<Dim>::write(const FunctionObjectContext<Dim>& context)
{
    const auto& p = context.particles;
    const auto& m = p[mass_];
    const auto& rho = p[density_];
    const std::size_t n = p.size();
    double mass = 0, volume = 0;
    for (std::size_t a = 0; a < n; ++a) {
        mass += m[a];
        volume += m[a] / rho[a];
    }
    std::size_t c = 0;
    row_[c++] = mass;
    row_[c++] = volume;
    if (sensibleEnergy_) {  // phase change: the sensible part of the enthalpy (SPEC.md 4)
        double e = 0;
        for (double v : p[*sensibleEnergy_]) e += v;
        row_[c++] = e;
    } else if (temperature_ && capacity_) {
        const auto& T = p[*temperature_];
        const auto& C = p[*capacity_];
        double e = 0;
        for (std::size_t a = 0; a < n; ++a) e += m[a] * C[a] * T[a];
        row_[c++] = e;
    }
    if (surfaceHeat_) {  // heat that entered through the free surface since the start
        double q = 0;
        for (double v : p[*surfaceHeat_]) q += v;
        row_[c++] = q;
    }
    if (latentEnergy_) {
        double e = 0;
        for (double v : p[*latentEnergy_]) e += v;
        row_[c++] = e;
    }
    if (liquidFraction_) {
        const auto& f = p[*liquidFraction_];
        double liquid = 0;
        for (std::size_t a = 0; a < n; ++a) liquid += m[a] * f[a];
        row_[c++] = mass > 0 ? liquid / mass : 0;
    }
    if (velocity_) {
        const auto& U = p[*velocity_];
        const auto& x = p.positions();
        Vec<Dim> momentum = Vec<Dim>::Zero();
        Eigen::Vector3d angular = Eigen::Vector3d::Zero();
        for (std::size_t a = 0; a < n; ++a) {
            momentum += m[a] * U[a];
            Eigen::Vector3d r = Eigen::Vector3d::Zero(), u = Eigen::Vector3d::Zero();
            r.template head<Dim>() = x[a];
            u.template head<Dim>() = U[a];
            angular += m[a] * r.cross(u);
        }
        for (int d = 0; d < Dim; ++d) row_[c++] = momentum[d];
        if (Dim == 2) row_[c++] = angular[2];
        else for (int d = 0; d < 3; ++d) row_[c++] = angular[d];
    }
    out_.write(context.time, row_);
}

template class VolumeIntegrate<2>;
template class VolumeIntegrate<3>;

}  // namespace spherule
