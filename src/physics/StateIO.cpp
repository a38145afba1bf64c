#include "physics/StateIO.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "core/Format.hpp"
#include "particles/FieldNames.hpp"

namespace spherule {

std::filesystem::path seriesFile(const std::filesystem::path& caseDir)
{
    auto dir = std::filesystem::absolute(caseDir).lexically_normal();
    if (dir.filename().empty()) dir = dir.parent_path();
    return dir / (dir.filename().string() + ".pvd");
}

template <int Dim>
void writeState(const Simulation<Dim>& sim, const std::string& timeName, const TimeState& state,
                PvdSeries& series, bool binary)
{
    PointTable table = sim.particles.toTable();
    table.fieldData = {{"time", state.time},
                       {"timeIndex", static_cast<double>(state.timeIndex)},
                       {"deltaT", state.deltaT},
                       {"deltaT0", state.deltaT0},
                       {"spacing", sim.dx},
                       {"dimension", static_cast<double>(Dim)}};
    const std::string relative = timeName + "/particles.vtu";
    writeVtu(table, sim.caseDir / relative, binary);
    series.add(state.time, relative);
    series.write();
}

namespace {

Error fileError(const std::string& name, const std::string& entry, const std::string& message)
{
    return Error(SourceLocation{name, 0, 0}, entry, message);
}

// "particle 12 (id 57)": the index alone would not find it in ParaView.
std::string particleLabel(const PointTable& table, std::size_t i)
{
    const PointArray* ids = table.find("id");
    return "particle " + std::to_string(i) +
           (ids && ids->integer && i < ids->ints.size() ? " (id " + std::to_string(ids->ints[i]) + ")" : "");
}

// The largest distance of a time from the time its directory name gives and still the same
// time: half a unit of the name's last digit ("0.0525": 5e-5; "1e-05": 5e-6). "0" is 0 only.
double timeNameTolerance(const std::string& timeName)
{
    const std::size_t exponentAt = timeName.find_first_of("eE");
    const std::string mantissa = timeName.substr(0, exponentAt);
    const int exponent = exponentAt == std::string::npos ? 0 : std::atoi(timeName.c_str() + exponentAt + 1);
    const std::size_t point = mantissa.find('.');
    const int decimals = point == std::string::npos ? 0 : static_cast<int>(mantissa.size() - point - 1);
    return 0.5 * std::pow(10.0, exponent - decimals);
}

void checkTimeAgainstName(double time, const std::string& timeName, const std::string& name)
{
    char* end = nullptr;
    const double named = std::strtod(timeName.c_str(), &end);
    if (end == timeName.c_str() || *end != '\0') return;  // not a time directory (a test's file)
    const bool agree = named == 0 ? time == 0
                                  : std::abs(time - named) <= timeNameTolerance(timeName) * (1 + 1e-12);
    if (!agree)
        throw fileError(name, "time",
                        "the file's time " + formatShortest(time) + " is not the time of its directory " + timeName +
                            " (a file copied or edited from another time?)");
}

const double& requiredFieldData(const PointTable& table, const std::string& name, const char* entry)
{
    const double* value = table.findFieldData(entry);
    if (!value)
        throw fileError(name, entry,
                        "field data missing from the particle file (every written time carries time, timeIndex, "
                        "deltaT, deltaT0 and spacing)");
    if (!std::isfinite(*value)) throw fileError(name, entry, "field data is not finite: " + formatShortest(*value));
    return *value;
}

const PointArray& requiredArray(const PointTable& table, const std::string& name, const char* field, bool integer)
{
    const PointArray* array = table.find(field);
    if (!array) throw fileError(name, field, "point array missing from the particle file");
    if (array->integer != integer || array->components != 1)
        throw fileError(name, field, std::string("point array is not ") + (integer ? "an integer" : "a real") +
                                         " scalar");
    return *array;
}

// Fields whose every value must be > 0: a particle without mass, density or support, or a
// temperature at or below 0 K, makes every operator meaningless.
struct PositiveField {
    const char* name;
    const char* unit;
};
constexpr PositiveField positiveFields[] = {{fieldName::mass, "kg"},
                                            {fieldName::density, "kg/m^3"},
                                            {fieldName::smoothingLength, "m"},
                                            {fieldName::temperature, "K"}};

void checkFieldData(const PointTable& table, const std::string& name, const std::string& timeName, int dimension)
{
    if (const double* fileDimension = table.findFieldData("dimension"); fileDimension && *fileDimension != dimension)
        throw fileError(name, "dimension",
                        "the particle file is " + formatShortest(*fileDimension) +
                            "D but constant/physicsProperties says dimension " + std::to_string(dimension));
    const double time = requiredFieldData(table, name, "time");
    const double timeIndex = requiredFieldData(table, name, "timeIndex");
    if (timeIndex < 0 || timeIndex != std::floor(timeIndex))
        throw fileError(name, "timeIndex", "field data is not a step count >= 0: " + formatShortest(timeIndex));
    for (const char* step : {"deltaT", "deltaT0"}) {
        const double dt = requiredFieldData(table, name, step);
        if (dt < 0 || (timeIndex > 0 && std::string(step) == "deltaT" && !(dt > 0)))
            throw fileError(name, step,
                            "field data " + formatShortest(dt) + " is not a time step (> 0 after the first step)");
    }
    const double spacing = requiredFieldData(table, name, "spacing");
    if (!(spacing > 0))
        throw fileError(name, "spacing", "field data " + formatShortest(spacing) + " is not a particle spacing > 0");
    checkTimeAgainstName(time, timeName, name);
}

void checkPointValues(const PointTable& table, const std::string& name)
{
    for (std::size_t i = 0; i < table.points.size(); ++i)
        if (!std::isfinite(table.points[i]))
            throw fileError(name, "Points", particleLabel(table, i / 3) + " has a non-finite coordinate " +
                                                formatShortest(table.points[i]));
    for (const PointArray& array : table.arrays) {
        if (array.integer) continue;
        const auto components = static_cast<std::size_t>(array.components);
        for (std::size_t k = 0; k < array.real.size(); ++k)
            if (!std::isfinite(array.real[k]))
                throw fileError(name, array.name, particleLabel(table, k / components) + " has the non-finite value " +
                                                      formatShortest(array.real[k]));
    }
    for (const PositiveField& field : positiveFields) {
        const PointArray* array = table.find(field.name);
        if (!array) continue;  // m, rho, h are required: T only where present
        if (array->integer || array->components != 1)
            throw fileError(name, field.name, "point array is not a real scalar");
        for (std::size_t i = 0; i < array->real.size(); ++i)
            if (!(array->real[i] > 0))
                throw fileError(name, field.name, particleLabel(table, i) + " has " + field.name + " = " +
                                                      formatShortest(array->real[i]) + " " + field.unit +
                                                      "; it must be > 0");
    }
    if (const PointArray* phase = table.find(fieldName::phase)) {
        if (!phase->integer || phase->components != 1)
            throw fileError(name, fieldName::phase, "point array is not an integer scalar");
        for (std::size_t i = 0; i < phase->ints.size(); ++i)
            if (phase->ints[i] != 0 && phase->ints[i] != 1)
                throw fileError(name, fieldName::phase, particleLabel(table, i) + " has phase " +
                                                            std::to_string(phase->ints[i]) +
                                                            "; the phases are 0 (solid) and 1 (liquid)");
    }
}

void checkUniqueIds(const PointTable& table, const std::string& name)
{
    const std::vector<std::int64_t>& ids = requiredArray(table, name, "id", true).ints;
    std::vector<std::size_t> order(ids.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return ids[a] < ids[b]; });
    for (std::size_t k = 1; k < order.size(); ++k)
        if (ids[order[k]] == ids[order[k - 1]]) {
            const auto [first, second] = std::minmax(order[k - 1], order[k]);
            throw fileError(name, "id", "particles " + std::to_string(first) + " and " + std::to_string(second) +
                                            " have the same id " + std::to_string(ids[first]) +
                                            "; ids must be unique");
        }
}

void checkInsideDomain(const PointTable& table, const std::string& name, int dimension, const DomainSettings& domain)
{
    if (!domain.min || !domain.max) return;
    const auto& lo = *domain.min;
    const auto& hi = *domain.max;
    for (std::size_t i = 0; i < table.size(); ++i)
        for (int d = 0; d < dimension; ++d) {
            const double x = table.points[3 * i + d];
            if (domain.periodic[d] || (x >= lo[d] && x <= hi[d])) continue;
            auto vector = [&](auto value) {
                std::string text = "(";
                for (int k = 0; k < dimension; ++k) text += (k ? " " : "") + formatShortest(value(k));
                return text + ")";
            };
            throw fileError(name, "Points",
                            particleLabel(table, i) + " at " + vector([&](int k) { return table.points[3 * i + k]; }) +
                                " lies outside the domain box " + vector([&](int k) { return lo[k]; }) + " - " +
                                vector([&](int k) { return hi[k]; }) + " of constant/domain");
        }
}

}  // namespace

void checkParticleFile(const PointTable& table, const std::string& name, const std::string& timeName, int dimension,
                       const DomainSettings& domain)
{
    if (table.size() == 0)
        throw fileError(name, "NumberOfPoints",
                        "the particle file holds no particles (run spheruleParticles to write the initial ones)");
    for (const char* field : {fieldName::mass, fieldName::density, fieldName::smoothingLength})
        requiredArray(table, name, field, false);
    checkFieldData(table, name, timeName, dimension);
    checkPointValues(table, name);
    checkUniqueIds(table, name);
    checkInsideDomain(table, name, dimension, domain);
}

ParticleFile readParticleFile(const std::filesystem::path& caseDir, const std::string& timeName, int dimension,
                              const DomainSettings& domain)
{
    ParticleFile file;
    file.name = timeName + "/particles.vtu";
    try {
        file.table = readVtu(caseDir / file.name);
    } catch (const Error& e) {  // named as the case's other files are: relative to the case
        throw fileError(file.name, e.entry(), e.message());
    }
    checkParticleFile(file.table, file.name, timeName, dimension, domain);
    const PointTable& t = file.table;
    file.state.time = *t.findFieldData("time");
    file.state.timeIndex = static_cast<long long>(*t.findFieldData("timeIndex"));
    file.state.deltaT = *t.findFieldData("deltaT");
    file.state.deltaT0 = *t.findFieldData("deltaT0");
    file.spacing = *t.findFieldData("spacing");
    return file;
}

template <int Dim>
void loadParticles(Simulation<Dim>& sim, const ParticleFile& file)
{
    sim.particles.fromTable(file.table, file.name);
}

template void writeState(const Simulation<2>&, const std::string&, const TimeState&, PvdSeries&, bool);
template void writeState(const Simulation<3>&, const std::string&, const TimeState&, PvdSeries&, bool);
template void loadParticles(Simulation<2>&, const ParticleFile&);
template void loadParticles(Simulation<3>&, const ParticleFile&);

}  // namespace spherule
