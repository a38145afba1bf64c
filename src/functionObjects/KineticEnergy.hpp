#pragma once
// kineticEnergy: sum_a m_a |u_a|^2 / 2 and the largest speed (flow cases, VALIDATION.md F2).
//   energy { type kineticEnergy; writeControl timeStep; writeInterval 1; }
#include "functionObjects/FunctionObject.hpp"

namespace spherule {

template <int Dim>
class KineticEnergy : public FunctionObject<Dim> {
public:
    KineticEnergy(std::string name, const Dictionary& dict, const std::filesystem::path& file,
                  const ParticleSet<Dim>& particles);

private:
    void write(const FunctionObjectContext<Dim>& context) override;
    ScalarField mass_;
    VectorField velocity_;
    LazyDatWriter out_;
};

}  // namespace spherule
