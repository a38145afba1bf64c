#pragma once
// constant/thermophysicalProperties (CASES.md settings table) and the heatTransfer options
// of constant/physicsProperties: what the heat-conduction module of SPEC.md sections 2-4
// needs, read with located, dimension-checked errors.
#include <filesystem>
#include <optional>
#include <string>

#include "core/Error.hpp"
#include "physics/CaseSettings.hpp"

namespace spherule {

enum class HeatScheme { explicitEuler, implicitEuler };
enum class HeatFreeSurface { dirichlet, robin };

std::string heatSchemeName(HeatScheme scheme);            // "explicit" | "implicit"
std::string heatFreeSurfaceName(HeatFreeSurface surface);  // "dirichlet" | "robin"

// `heatTransfer on;` or `heatTransfer { scheme explicit|implicit; freeSurface dirichlet|robin; }`.
struct HeatTransferOptions {
    HeatScheme scheme = HeatScheme::explicitEuler;
    HeatFreeSurface freeSurface = HeatFreeSurface::dirichlet;
};

HeatTransferOptions readHeatTransferOptions(const ModelSwitch& heatTransfer);
const SettingsTable<HeatTransferOptions>& heatTransferOptionsTable();

struct PhaseThermal {
    double k = 0;  // conductivity W/(m K)
    double C = 0;  // specific heat capacity J/(kg K)
};

struct ThermalProperties {
    PhaseThermal solid, liquid;
    double T0 = 0;              // ambient temperature (K), required
    std::optional<double> k0;   // ambient conductivity; absent: the particle's own k (SPEC.md 3)
    double hConv = 0;           // W/(m^2 K), Robin surface (SPEC.md 4)
    double emissivity = 0;      // -, Robin surface radiation
    // Phase change (read and checked here; used by the phase-change module).
    std::optional<double> Tm, L, dT;
    SourceLocation where;

    const PhaseThermal& phase(long long phaseIndex) const { return phaseIndex == 1 ? liquid : solid; }
};

const SettingsTable<ThermalProperties>& thermalPropertiesTable();
const SettingsTable<PhaseThermal>& phaseThermalTable();  // solid { }, liquid { }

// Reads caseDir/constant/thermophysicalProperties. `freeSurface` decides which ambient
// entries are required (hConv with robin).
ThermalProperties readThermalProperties(const std::filesystem::path& caseDir, HeatFreeSurface freeSurface);

}  // namespace spherule
