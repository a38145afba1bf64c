#include "physics/Simulation.hpp"

#include "particles/FieldNames.hpp"

namespace spherule {

namespace {
template <int Dim>
FreeSurfaceSettings freeSurfaceSettings(const SphSchemes& s, const Kernel<Dim>& kernel, double dx)
{
    FreeSurfaceSettings fs;
    fs.shepardThreshold = s.shepardThreshold;
    fs.bandWidth = s.bandWidthByDxOrDefault(kernel.support() / dx) * dx;
    return fs;
}
}  // namespace

template <int Dim>
Simulation<Dim>::Simulation(std::filesystem::path caseDir_, PhysicsProperties physics_, SphSchemes schemes_,
                            double dx_, Log& log_)
    : caseDir(std::move(caseDir_)),
      physics(std::move(physics_)),
      schemes(schemes_),
      dx(dx_),
      kernel(schemes_.kernel, schemes_.hByDx * dx_),
      eta2(schemes_.eta2ByH2 * kernel.h() * kernel.h()),
      freeSurface(kernel, dx_, eta2, freeSurfaceSettings(schemes_, kernel, dx_)),
      log(log_)
{
}

template <int Dim>
void Simulation<Dim>::registerStandardFields()
{
    fields.mass = particles.addScalar(fieldName::mass);
    fields.density = particles.addScalar(fieldName::density);
    fields.smoothingLength = particles.addScalar(fieldName::smoothingLength);
    fields.freeSurface = particles.addScalar(fieldName::freeSurface);
    fields.deficiency = particles.addScalar(fieldName::deficiency);
    fields.phase = particles.addInt(fieldName::phase);
}

template <int Dim>
void Simulation<Dim>::updateNeighbours()
{
    const auto& m = particles[fields.mass];
    const auto& rho = particles[fields.density];
    const std::size_t n = particles.size();
    volume.resize(n);
    for (std::size_t a = 0; a < n; ++a) volume[a] = m[a] / rho[a];
    neighbours.build(particles.positions(), kernel, domain, eta2);
    freeSurface.update(neighbours, volume);
    particles[fields.freeSurface] = freeSurface.gate();
    particles[fields.deficiency] = freeSurface.deficiencyFraction();
}

template <int Dim>
DomainBox<Dim> makeDomainBox(const DomainSettings& settings, const std::vector<Vec<Dim>>& x, double margin)
{
    DomainBox<Dim> box;
    if (settings.min && settings.max) {
        for (int d = 0; d < Dim; ++d) {
            box.min[d] = (*settings.min)[d];
            box.max[d] = (*settings.max)[d];
            box.periodic[d] = settings.periodic[d];
        }
        if (Dim == 2 && settings.periodic[2])
            throw Error(settings.where, "periodic", "axis z cannot be periodic in a 2D case");
        box.bounded = true;
        return box;
    }
    box.min.setConstant(0);
    box.max.setConstant(0);
    if (!x.empty()) {
        box.min = x[0];
        box.max = x[0];
        for (const auto& p : x) {
            box.min = box.min.cwiseMin(p);
            box.max = box.max.cwiseMax(p);
        }
    }
    box.min.array() -= margin;
    box.max.array() += margin;
    return box;
}

template DomainBox<2> makeDomainBox(const DomainSettings&, const std::vector<Vec<2>>&, double);
template DomainBox<3> makeDomainBox(const DomainSettings&, const std::vector<Vec<3>>&, double);

template struct Simulation<2>;
template struct Simulation<3>;

}  // namespace spherule
