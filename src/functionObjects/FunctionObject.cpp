#include "functionObjects/FunctionObject.hpp"

#include <cmath>

#include "functionObjects/FieldMinMax.hpp"
#include "functionObjects/KineticEnergy.hpp"
#include "functionObjects/Shape.hpp"
#include "functionObjects/VolumeIntegrate.hpp"

namespace spherule {

bool ExecutionControl::due(double time, long long timeIndex, bool writeTime)
{
    switch (mode) {
    case Mode::timeStep:
        return timeIndex % static_cast<long long>(interval) == 0;
    case Mode::writeTime:
        return writeTime;
    case Mode::runTime:
        if (time + 1e-9 * interval < nextTime) return false;
        nextTime = (std::floor(time / interval + 1e-9) + 1) * interval;
        return true;
    }
    return false;
}

template <int Dim>
FunctionObject<Dim>::FunctionObject(std::string name, const Dictionary& dict) : name_(std::move(name))
{
    const std::string mode =
        dict.getChoiceOr("writeControl", {"timeStep", "writeTime", "adjustableRunTime", "runTime"}, "timeStep");
    if (mode == "timeStep") {
        control_.mode = ExecutionControl::Mode::timeStep;
        const long long n = dict.getIntOr("writeInterval", 1);
        if (n < 1) throw dict.error("writeInterval", "must be a step count of at least 1");
        control_.interval = static_cast<double>(n);
    } else if (mode == "writeTime") {
        control_.mode = ExecutionControl::Mode::writeTime;
    } else {
        control_.mode = ExecutionControl::Mode::runTime;
        control_.interval = dict.getScalar("writeInterval", dim::time);
        if (!(control_.interval > 0)) throw dict.error("writeInterval", "must be positive");
    }
}

template <int Dim>
void FunctionObject<Dim>::execute(const FunctionObjectContext<Dim>& context)
{
    if (control_.due(context.time, context.timeIndex, context.writeTime)) write(context);
}

template <int Dim>
std::vector<std::unique_ptr<FunctionObject<Dim>>> createFunctionObjects(const Dictionary& controlDict,
                                                                        const std::filesystem::path& outputDir,
                                                                        const std::string& startTimeName,
                                                                        const ParticleSet<Dim>& particles,
                                                                        const SphGeometry<Dim>& geometry)
{
    std::vector<std::unique_ptr<FunctionObject<Dim>>> objects;
    if (!controlDict.found("functions")) return objects;
    const Dictionary& functions = controlDict.subDict("functions");
    const std::vector<std::string> types{"fieldMinMax", "volumeIntegrate", "kineticEnergy", "shape"};
    for (const std::string& name : functions.keys()) {
        if (!functions.isDict(name)) throw functions.error(name, "expected a function-object sub-dictionary");
        const Dictionary& dict = functions.subDict(name);
        const std::string type = dict.getChoice("type", types);
        const auto file = outputDir / name / startTimeName / (name + ".dat");
        if (type == "fieldMinMax")
            objects.push_back(std::make_unique<FieldMinMax<Dim>>(name, dict, file, particles));
        else if (type == "volumeIntegrate")
            objects.push_back(std::make_unique<VolumeIntegrate<Dim>>(name, dict, file, particles));
        else if (type == "kineticEnergy")
            objects.push_back(std::make_unique<KineticEnergy<Dim>>(name, dict, file, particles));
        else if (type == "shape")
            objects.push_back(std::make_unique<Shape<Dim>>(name, dict, file, particles, geometry));
    }
    return objects;
}

template class FunctionObject<2>;
template class FunctionObject<3>;
template std::vector<std::unique_ptr<FunctionObject<2>>> createFunctionObjects(const Dictionary&,
                                                                              const std::filesystem::path&,
                                                                              const std::string&,
                                                                              const ParticleSet<2>&,
                                                                              const SphGeometry<2>&);
template std::vector<std::unique_ptr<FunctionObject<3>>> createFunctionObjects(const Dictionary&,
                                                                              const std::filesystem::path&,
                                                                              const std::string&,
                                                                              const ParticleSet<3>&,
                                                                              const SphGeometry<3>&);

}  // namespace spherule
