#include "physics/CaseSettings.hpp"

#include <algorithm>

namespace spherule {

namespace {

ModelSwitch readSwitch(const Dictionary& dict, const std::string& key)
{
    ModelSwitch s;
    if (!dict.found(key)) return s;
    if (dict.isDict(key)) {
        s.on = true;
        s.options = dict.subDict(key);
    } else {
        s.on = dict.getSwitch(key);
    }
    return s;
}

void requirePositive(const Dictionary& dict, const std::string& key, double value)
{
    if (!(value > 0)) throw dict.error(key, "must be positive, got " + std::to_string(value));
}

}  // namespace

Dictionary readCaseDictionary(const std::filesystem::path& caseDir, const std::string& relative)
{
    const auto file = caseDir / relative;
    if (!std::filesystem::exists(file))
        throw Error(SourceLocation{relative, 0, 0}, "", "file not found (looked for " + file.string() + ")");
    return Dictionary::read(file, relative);
}

PhysicsProperties readPhysicsProperties(const std::filesystem::path& caseDir)
{
    const Dictionary dict = readCaseDictionary(caseDir, "constant/physicsProperties");
    dict.checkKeywords({"dimension", "heatTransfer", "phaseChange", "flow", "surfaceTension", "gravity"});
    PhysicsProperties p;
    p.where = dict.where();
    const long long dimension = dict.getInt("dimension");
    if (dimension != 2 && dimension != 3) throw dict.error("dimension", "must be 2 or 3");
    p.dimension = static_cast<int>(dimension);
    p.heatTransfer = readSwitch(dict, "heatTransfer");
    p.phaseChange = readSwitch(dict, "phaseChange");
    p.flow = readSwitch(dict, "flow");
    p.surfaceTension = readSwitch(dict, "surfaceTension");
    p.gravity = readSwitch(dict, "gravity");
    if (p.phaseChange.on && !p.heatTransfer.on)
        throw dict.error("phaseChange", "phase change needs heatTransfer on");
    if (p.surfaceTension.on && !p.flow.on)
        throw dict.error("surfaceTension", "surface tension needs flow on");
    return p;
}

SphSchemes readSphSchemes(const std::filesystem::path& caseDir)
{
    SphSchemes s;
    const auto file = caseDir / "system/sphSchemes";
    if (!std::filesystem::exists(file)) return s;  // every entry has a default
    const Dictionary dict = readCaseDictionary(caseDir, "system/sphSchemes");
    dict.checkKeywords({"kernel", "hByDx", "eta2ByH2", "freeSurface", "timeStep"});
    const auto names = kernelNames();
    s.kernel = kernelTypeFromName(dict.getChoiceOr("kernel", names, kernelName(s.kernel)));
    s.hByDx = dict.getScalarOr("hByDx", s.hByDx, dim::none);
    requirePositive(dict, "hByDx", s.hByDx);
    s.eta2ByH2 = dict.getScalarOr("eta2ByH2", s.eta2ByH2, dim::none);
    if (!(s.eta2ByH2 >= 0)) throw dict.error("eta2ByH2", "must not be negative");
    if (dict.found("freeSurface")) {
        const Dictionary& fs = dict.subDict("freeSurface");
        fs.checkKeywords({"shepardThreshold", "bandWidthByDx"});
        s.shepardThreshold = fs.getScalarOr("shepardThreshold", s.shepardThreshold, dim::none);
        if (!(s.shepardThreshold > 0 && s.shepardThreshold < 1))
            throw fs.error("shepardThreshold", "must lie in (0, 1)");
        if (fs.found("bandWidthByDx")) {
            s.bandWidthByDx = fs.getScalar("bandWidthByDx", dim::none);
            if (!(*s.bandWidthByDx >= 0)) throw fs.error("bandWidthByDx", "must not be negative");
        }
    }
    if (dict.found("timeStep")) {
        const Dictionary& ts = dict.subDict("timeStep");
        ts.checkKeywords({"cfl", "force", "capillary", "capillaryViscous", "viscous", "heat", "latentBand",
                          "maxGrowth"});
        TimeStepFactors& f = s.timeStep;
        for (auto [key, value] : {std::pair<const char*, double*>{"cfl", &f.cfl},
                                  {"force", &f.force},
                                  {"capillary", &f.capillary},
                                  {"viscous", &f.viscous},
                                  {"heat", &f.heat},
                                  {"latentBand", &f.latentBand},
                                  {"maxGrowth", &f.maxGrowth}}) {
            *value = ts.getScalarOr(key, *value, dim::none);
            requirePositive(ts, key, *value);
        }
        if (f.maxGrowth < 1) throw ts.error("maxGrowth", "must be at least 1");
        if (ts.found("capillaryViscous")) {
            const auto c = ts.getScalarList("capillaryViscous");
            if (c.size() != 2) throw ts.error("capillaryViscous", "expected two constants (c1 c2)");
            f.capillaryViscous = {c[0], c[1]};
        }
    }
    return s;
}

PhaseDensities readDensities(const std::filesystem::path& caseDir)
{
    const Dictionary dict = readCaseDictionary(caseDir, "constant/transportProperties");
    dict.checkKeywords({"solid", "liquid", "viscosityMean"});
    PhaseDensities rho;
    for (auto [phase, value] : {std::pair<const char*, double*>{"solid", &rho.solid}, {"liquid", &rho.liquid}}) {
        if (!dict.found(phase)) throw dict.error(phase, "missing required sub-dictionary");
        const Dictionary& sub = dict.subDict(phase);
        sub.checkKeywords({"rho", "mu"});
        *value = sub.getScalar("rho", dim::density);
        requirePositive(sub, "rho", *value);
    }
    return rho;
}

DomainSettings readDomain(const std::filesystem::path& caseDir)
{
    DomainSettings d;
    if (!std::filesystem::exists(caseDir / "constant/domain")) return d;
    const Dictionary dict = readCaseDictionary(caseDir, "constant/domain");
    dict.checkKeywords({"min", "max", "periodic"});
    d.where = dict.where();
    if (dict.found("min")) d.min = dict.getVector("min", dim::length);
    if (dict.found("max")) d.max = dict.getVector("max", dim::length);
    if (dict.found("periodic")) {
        for (const std::string& axis : dict.getWordList("periodic")) {
            if (axis == "x") d.periodic[0] = true;
            else if (axis == "y") d.periodic[1] = true;
            else if (axis == "z") d.periodic[2] = true;
            else throw dict.error("periodic", "unknown axis '" + axis + "' (expected x, y or z)");
        }
        if (!d.min || !d.max) throw dict.error("periodic", "periodic axes need the domain's min and max");
    }
    if (d.min && d.max)
        for (int i = 0; i < 3; ++i)
            if ((*d.max)[i] < (*d.min)[i]) throw dict.error("max", "max lies below min on an axis");
    return d;
}

}  // namespace spherule
