#include "physics/flow/FlowSettings.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include "io/Dictionary.hpp"

namespace spherule {

std::string viscositySchemeName(ViscosityScheme s)
{
    return s == ViscosityScheme::implicitEuler ? "implicit" : "explicit";
}
std::string viscousOperatorName(ViscousOperator o)
{
    return o == ViscousOperator::laplacian ? "laplacian" : "momentumConserving";
}
std::string solidMotionName(SolidMotion m)
{
    switch (m) {
    case SolidMotion::rigid: return "rigid";
    case SolidMotion::fixed: return "fixed";
    case SolidMotion::viscous: return "viscous";
    }
    return "?";
}
std::string viscosityMeanName(ViscosityMean m) { return m == ViscosityMean::harmonic ? "harmonic" : "arithmetic"; }
std::string advectionName(Advection a) { return a == Advection::implicit ? "implicit" : "trapezoidal"; }

namespace {

void readFlowOptions(const Dictionary& o, FlowSettings& s)
{
    o.checkKeywords(
        {"viscosity", "viscousOperator", "solidMotion", "shifting", "advection", "gradientCorrection", "projection",
         "densityInvariance", "artificialStress", "incrementalPressure", "pressureCorrection"});
    s.viscosity = o.getChoiceOr("viscosity", {"implicit", "explicit"}, "implicit") == "implicit"
                      ? ViscosityScheme::implicitEuler
                      : ViscosityScheme::explicitEuler;
    s.viscousOperator =
        o.getChoiceOr("viscousOperator", {"laplacian", "momentumConserving"}, "momentumConserving") == "laplacian"
            ? ViscousOperator::laplacian
            : ViscousOperator::momentumConserving;
    const std::string motion = o.getChoiceOr("solidMotion", {"rigid", "fixed", "viscous"}, "rigid");
    s.solidMotion = motion == "fixed" ? SolidMotion::fixed : motion == "viscous" ? SolidMotion::viscous : SolidMotion::rigid;
    s.advection = o.getChoiceOr("advection", {"implicit", "trapezoidal"}, "implicit") == "implicit"
                      ? Advection::implicit
                      : Advection::trapezoidal;
    s.shifting = o.getSwitchOr("shifting", false);
    s.gradientCorrection = o.getSwitchOr("gradientCorrection", false);
    s.densityInvariance = o.getScalarOr("densityInvariance", 0.0);
    if (!(s.densityInvariance >= 0 && s.densityInvariance <= 1))
        throw o.error("densityInvariance", "must lie in [0, 1] (the fraction of the density error removed per step)");
    s.artificialStress = o.getScalarOr("artificialStress", 0.0);
    if (!(s.artificialStress >= 0 && s.artificialStress <= 1))
        throw o.error("artificialStress", "must lie in [0, 1] (Monaghan 2000 uses 0.2)");
    // The density-invariance source is a per-step position correction: carried in p^n into the
    // next step it would be applied again and again, an integrating spring that freezes the
    // particles (S4: the drop no longer spreads, 139 / 138 / 136 degrees for 120 / 90 / 60).
    if (o.found("incrementalPressure")) {
        s.incrementalPressure = o.getSwitch("incrementalPressure");
        if (s.incrementalPressure && s.densityInvariance > 0)
            throw o.error("incrementalPressure", "cannot be combined with densityInvariance > 0 (the increment would "
                                                 "carry its position correction from step to step): set one of them off");
    } else if (s.densityInvariance > 0) {
        s.incrementalPressure = false;
    }
    if (o.found("pressureCorrection")) {
        s.rotationalPressure = o.getChoiceOr("pressureCorrection", {"standard", "rotational"}, "rotational") == "rotational";
        if (s.rotationalPressure && !s.incrementalPressure)
            throw o.error("pressureCorrection", "rotational is a form of the incremental pressure correction: set "
                                                "incrementalPressure on, or remove the entry");
    }
    s.projection = o.getChoiceOr("projection", {"approximate", "exact"}, "approximate") == "exact"
                       ? ProjectionScheme::exact
                       : ProjectionScheme::approximate;
}

void readViscosities(const std::filesystem::path& caseDir, FlowSettings& s)
{
    // readDensities has checked the keywords and the densities.
    const Dictionary dict = readCaseDictionary(caseDir, "constant/transportProperties");
    for (auto [phase, value] :
         {std::pair<const char*, double*>{"solid", &s.muSolid}, {"liquid", &s.muLiquid}}) {
        const Dictionary& sub = dict.subDict(phase);
        if (!sub.found("mu")) throw sub.error("mu", "missing required entry (dynamic viscosity, Pa s) with flow on");
        *value = sub.getScalar("mu", dim::dynamicViscosity);
        if (!(*value >= 0)) throw sub.error("mu", "viscosity must not be negative");
    }
    // SPEC.md section 7: a viscous solid is a liquid that is more viscous than the liquid
    // (>= 1e3 times is recommended: FlowModule warns below that).
    if (s.solidMotion == SolidMotion::viscous && !(s.muSolid > s.muLiquid)) {
        std::ostringstream o;
        o << "solidMotion viscous needs solid.mu above liquid.mu (" << s.muSolid << " <= " << s.muLiquid
          << " Pa s; at least 1e3 times liquid.mu is recommended)";
        throw dict.subDict("solid").error("mu", o.str());
    }
    s.viscosityMean = dict.getChoiceOr("viscosityMean", {"harmonic", "arithmetic"}, "harmonic") == "harmonic"
                          ? ViscosityMean::harmonic
                          : ViscosityMean::arithmetic;
}

void readGravity(const std::filesystem::path& caseDir, FlowSettings& s)
{
    if (!std::filesystem::exists(caseDir / "constant/g")) return;  // CASES.md: default (0 0 0)
    const Dictionary dict = readCaseDictionary(caseDir, "constant/g");
    dict.checkKeywords({"value", "dimensions"});
    if (dict.found("value")) s.g = dict.getVector("value", dim::acceleration);
}

void readSolution(const std::filesystem::path& caseDir, FlowSettings& s)
{
    if (!std::filesystem::exists(caseDir / "system/sphSolution")) return;
    const Dictionary dict = readCaseDictionary(caseDir, "system/sphSolution");
    for (auto [key, settings] :
         {std::pair<const char*, LinearSolverSettings*>{"p", &s.pSolver}, {"U", &s.uSolver}}) {
        if (!dict.found(key)) continue;
        if (!dict.isDict(key))
            throw dict.error(key, "expected a sub-dictionary { solver; preconditioner; tolerance; maxIter; }");
        *settings = readLinearSolverSettings(dict.subDict(key));
    }
    if (dict.found("pRef")) {
        if (!dict.isDict("pRef")) throw dict.error("pRef", "expected a sub-dictionary { point (x y z); value v; }");
        const Dictionary& ref = dict.subDict("pRef");
        ref.checkKeywords({"point", "value"});
        PressureReference r;
        r.point = ref.getVector("point", dim::length);
        r.value = ref.getScalarOr("value", 0.0, dim::pressure);
        s.pRef = r;
    }
}

void readReferenceDeltaT(const std::filesystem::path& caseDir, FlowSettings& s)
{
    const Dictionary dict = readCaseDictionary(caseDir, "system/controlDict");
    const bool adjust = dict.getSwitchOr("adjustTimeStep", true);
    s.referenceDeltaT = adjust ? dict.getScalarOr("maxDeltaT", std::numeric_limits<double>::infinity(), dim::time)
                               : dict.getScalarOr("deltaT", 0.0, dim::time);
    if (!std::isfinite(s.referenceDeltaT)) s.referenceDeltaT = dict.getScalarOr("deltaT", 0.0, dim::time);
}

}  // namespace

FlowSettings readFlowSettings(const std::filesystem::path& caseDir, const PhysicsProperties& physics)
{
    FlowSettings s;
    s.physicsWhere = physics.where;
    // The cohesion pressure of the pairwise force (~7 sigma/H) is large against the capillary
    // pressures that move the liquid: carried into the viscous solve as part of u*, its
    // gradient is smeared by the implicit operator and leaks into the projected flow (SPEC.md
    // 5: halving dt changed the S3 relaxation rate by 41% without it, by 1.7% with it).
    s.incrementalPressure = physics.surfaceTension.on;
    if (physics.flow.options) readFlowOptions(*physics.flow.options, s);
    readViscosities(caseDir, s);
    s.gravity = physics.gravity.on;
    if (s.gravity) readGravity(caseDir, s);
    readSolution(caseDir, s);
    readReferenceDeltaT(caseDir, s);
    return s;
}

}  // namespace spherule
