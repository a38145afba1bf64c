#pragma once
// volumeIntegrate: particle sums of the conserved quantities the active models define:
// mass, volume (sum m/rho), thermal energy (sum m C T, with heat), latent energy and liquid
// fraction (with phase change), momentum and angular momentum (with flow).
//   integrals { type volumeIntegrate; writeControl timeStep; writeInterval 1; }
#include <optional>

#include "functionObjects/FunctionObject.hpp"
#include "io/DatWriter.hpp"

namespace spherule {

template <int Dim>
class VolumeIntegrate : public FunctionObject<Dim> {
public:
    VolumeIntegrate(std::string name, const Dictionary& dict, const std::filesystem::path& file,
                    const ParticleSet<Dim>& particles);

private:
    void write(const FunctionObjectContext<Dim>& context) override;
    static std::vector<std::string> columns(const ParticleSet<Dim>& particles);
    ScalarField mass_, density_;
    std::optional<ScalarField> temperature_, capacity_, latentEnergy_, liquidFraction_, surfaceHeat_,
        sensibleEnergy_;  // sensibleEnergy: phase change (thermalEnergy then sums it)
    std::optional<VectorField> velocity_;
    std::vector<double> row_;
    LazyDatWriter out_;
};

}  // namespace spherule
