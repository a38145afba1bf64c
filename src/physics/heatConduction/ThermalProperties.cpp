#include "physics/heatConduction/ThermalProperties.hpp"

#include "core/Format.hpp"

namespace spherule {

namespace {

double readPositive(const Dictionary& dict, const std::string& key, const Dimensions& dims)
{
    if (!dict.found(key)) throw dict.error(key, "missing required entry");
    const double v = dict.getScalar(key, dims);
    if (!(v > 0)) throw dict.error(key, "must be positive, got " + formatNumber(v));
    return v;
}

}  // namespace

std::string heatSchemeName(HeatScheme scheme)
{
    return scheme == HeatScheme::explicitEuler ? "explicit" : "implicit";
}

std::string heatFreeSurfaceName(HeatFreeSurface surface)
{
    return surface == HeatFreeSurface::dirichlet ? "dirichlet" : "robin";
}

HeatTransferOptions readHeatTransferOptions(const ModelSwitch& heatTransfer)
{
    HeatTransferOptions o;
    if (!heatTransfer.options) return o;
    const Dictionary& d = *heatTransfer.options;
    d.checkKeywords({"scheme", "freeSurface"});
    o.scheme = d.getChoiceOr("scheme", {"explicit", "implicit"}, "explicit") == "implicit"
                   ? HeatScheme::implicitEuler
                   : HeatScheme::explicitEuler;
    o.freeSurface = d.getChoiceOr("freeSurface", {"dirichlet", "robin"}, "dirichlet") == "robin"
                        ? HeatFreeSurface::robin
                        : HeatFreeSurface::dirichlet;
    return o;
}

ThermalProperties readThermalProperties(const std::filesystem::path& caseDir, HeatFreeSurface freeSurface)
{
    const Dictionary dict = readCaseDictionary(caseDir, "constant/thermophysicalProperties");
    dict.checkKeywords({"solid", "liquid", "T0", "k0", "hConv", "emissivity", "Tm", "L", "dT"});
    ThermalProperties p;
    p.where = dict.where();
    for (auto [name, phase] : {std::pair<const char*, PhaseThermal*>{"solid", &p.solid}, {"liquid", &p.liquid}}) {
        if (!dict.found(name) || !dict.isDict(name))
            throw dict.error(name, "missing required sub-dictionary { k; C; } (heatTransfer is on)");
        const Dictionary& sub = dict.subDict(name);
        sub.checkKeywords({"k", "C"});
        phase->k = readPositive(sub, "k", dim::conductivity);
        phase->C = readPositive(sub, "C", dim::specificHeat);
    }
    if (!dict.found("T0")) throw dict.error("T0", "missing required entry: the ambient temperature (heatTransfer is on)");
    p.T0 = dict.getScalar("T0", dim::temperature);
    if (dict.found("k0")) p.k0 = readPositive(dict, "k0", dim::conductivity);

    if (freeSurface == HeatFreeSurface::robin) {
        if (!dict.found("hConv"))
            throw dict.error("hConv", "missing required entry: the convective heat-transfer coefficient "
                                      "(freeSurface robin)");
    }
    p.hConv = dict.getScalarOr("hConv", 0.0, dim::heatTransferCoeff);
    if (!(p.hConv >= 0)) throw dict.error("hConv", "must not be negative, got " + formatNumber(p.hConv));
    p.emissivity = dict.getScalarOr("emissivity", 0.0, dim::none);
    if (!(p.emissivity >= 0 && p.emissivity <= 1))
        throw dict.error("emissivity", "must lie in [0, 1], got " + formatNumber(p.emissivity));
    if (freeSurface == HeatFreeSurface::robin && p.emissivity > 0 && !(p.T0 > 0))
        throw dict.error("T0", "radiation needs an absolute temperature (K): T0 must be positive");

    if (dict.found("Tm")) p.Tm = dict.getScalar("Tm", dim::temperature);
    if (dict.found("L")) {
        p.L = dict.getScalar("L", dim::specificEnergy);
        if (!(*p.L >= 0)) throw dict.error("L", "must not be negative, got " + formatNumber(*p.L));
    }
    if (dict.found("dT")) p.dT = readPositive(dict, "dT", dim::temperature);
    return p;
}

}  // namespace spherule
