#pragma once
// fieldMinMax: minimum and maximum (magnitude for vectors) of the named fields.
//   minMax { type fieldMinMax; fields (T U); writeControl timeStep; writeInterval 10; }
#include <optional>

#include "functionObjects/FunctionObject.hpp"
#include "io/DatWriter.hpp"

namespace spherule {

struct FieldMinMaxSettings {
    std::vector<std::string> fields;
};
const SettingsTable<FieldMinMaxSettings>& fieldMinMaxTable();

template <int Dim>
class FieldMinMax : public FunctionObject<Dim> {
public:
    FieldMinMax(std::string name, const Dictionary& dict, const std::filesystem::path& file,
                const ParticleSet<Dim>& particles);

private:
    void write(const FunctionObjectContext<Dim>& context) override;
    FieldMinMaxSettings settings_;
    struct Selected {
        std::optional<ScalarField> scalar;
        std::optional<VectorField> vector;
        std::optional<IntField> integer;
    };
    std::vector<Selected> fields_;
    std::vector<double> row_;
    LazyDatWriter out_;
};

}  // namespace spherule
