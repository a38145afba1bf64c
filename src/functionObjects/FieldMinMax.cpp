#include "functionObjects/FieldMinMax.hpp"

#include <algorithm>
#include <limits>

namespace spherule {

const SettingsTable<FieldMinMaxSettings>& fieldMinMaxTable()
{
    SettingInfo fields{"fields", SettingType::list, {}, {}, dim::any, "", "",
                       "the fields to monitor, e.g. `(T U)` (vectors: the magnitude); the active models define them"};
    static const SettingsTable<FieldMinMaxSettings> table =
        SettingsTable<FieldMinMaxSettings>("functions.fieldMinMax", "system/controlDict",
                                           "`type fieldMinMax;`: minimum and maximum of fields.")
            .custom(fields, [](const Dictionary& d, FieldMinMaxSettings& s) { s.fields = d.getWordList("fields"); })
            .required();
    return table;
}

namespace {
template <int Dim>
std::vector<std::string> columnsFor(const Dictionary& dict, const FieldMinMaxSettings& settings,
                                    const ParticleSet<Dim>& particles)
{
    std::vector<std::string> columns;
    for (const std::string& f : settings.fields) {
        if (!particles.findScalar(f) && !particles.findVector(f) && !particles.findInt(f))
            throw dict.error("fields", "no field '" + f + "' in this case (the active models define it)");
        columns.push_back("min(" + f + ")");
        columns.push_back("max(" + f + ")");
    }
    return columns;
}

FieldMinMaxSettings readSettings(const Dictionary& dict)
{
    FieldMinMaxSettings s;
    fieldMinMaxTable().read(dict, s, executionControlTable().keys());
    return s;
}
}  // namespace

template <int Dim>
FieldMinMax<Dim>::FieldMinMax(std::string name, const Dictionary& dict, const std::filesystem::path& file,
                              const ParticleSet<Dim>& particles)
    : FunctionObject<Dim>(std::move(name), dict, fieldMinMaxTable().keys()),
      settings_(readSettings(dict)),
      out_(file, columnsFor(dict, settings_, particles))
{
    for (const std::string& f : settings_.fields)
        fields_.push_back({particles.findScalar(f), particles.findVector(f), particles.findInt(f)});
    row_.resize(2 * fields_.size());
}

template <int Dim>
void FieldMinMax<Dim>::write(const FunctionObjectContext<Dim>& context)
{
    const auto& p = context.particles;
    for (std::size_t i = 0; i < fields_.size(); ++i) {
        double lo = std::numeric_limits<double>::infinity(), hi = -lo;
        auto take = [&](double v) {
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        };
        if (fields_[i].scalar)
            for (double v : p[*fields_[i].scalar]) take(v);
        else if (fields_[i].vector)
            for (const auto& v : p[*fields_[i].vector]) take(v.norm());
        else
            for (auto v : p[*fields_[i].integer]) take(static_cast<double>(v));
        row_[2 * i] = lo;
        row_[2 * i + 1] = hi;
    }
    out_.write(context.time, row_);
}

template class FieldMinMax<2>;
template class FieldMinMax<3>;

}  // namespace spherule
