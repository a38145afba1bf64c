#pragma once
// The flow's stability guard (SPEC.md section 9, ARCHITECTURE.md "Errors and output safety"):
// the flow modules' time-step limits of the coming step, the speeds they derive from, the record
// of every limit a fixed dt went beyond, and the checks that stop a run with a diagnosis naming
// all of it (NumericalFailure; the solver writes the failure snapshot). One guard is shared by
// the flow modules (createModules makes it): each reports its limit or solve to it, and every
// failure message of the flow is composed here.
#include <string>
#include <vector>

#include "physics/Simulation.hpp"
#include "particles/FieldNames.hpp"

namespace spherule {

template <int Dim>
class PressureProjection;
template <int Dim>
class Viscosity;

template <int Dim>
class FlowGuard {
public:
    // referenceDeltaT: collapseReferenceDeltaT of the controlDict (io/TimeControls.hpp), the
    // scale of the dt-collapse check.
    explicit FlowGuard(double referenceDeltaT) : referenceDeltaT_(referenceDeltaT) {}

    // The velocity fields the checks read: U (u^{n+1} as it is being made) and u^n.
    void setFields(VectorField velocity, VectorField startVelocity);
    // The solvers whose last reports a diagnosis names.
    void setPressureSolver(const PressureProjection<Dim>& pressure) { pressure_ = &pressure; }
    void setViscousSolver(const Viscosity<Dim>& viscous) { viscous_ = &viscous; }

    // This step's limits (SPEC.md section 9), before the time-step factors' min.
    void setMotionLimits(double cfl, double force) { cflDeltaT_ = cfl, forceDeltaT_ = force; }
    void setViscousLimit(double viscous) { viscousDeltaT_ = viscous; }
    double cflDeltaT() const { return cflDeltaT_; }
    double forceDeltaT() const { return forceDeltaT_; }
    double viscousDeltaT() const { return viscousDeltaT_; }
    // The binding one of cfl, force and viscous (in that order on ties).
    TimeStepLimit bindingLimit() const;

    // |u|max and |a|max of the last step (u^{n+1} and |u^{n+1} - u^n|/dt, at least |g|).
    void setMotion(double maxSpeed, double maxAcceleration) { maxSpeed_ = maxSpeed, maxAcceleration_ = maxAcceleration; }
    double maxSpeed() const { return maxSpeed_; }
    double maxAcceleration() const { return maxAcceleration_; }

    // Throws when the binding flow limit fell below collapsedStepFraction (StepGuard.hpp) of the
    // reference dt (a blow-up on its way).
    void checkCollapse(const Simulation<Dim>& sim) const;
    // The first hook that sees a step's dt calls this once per step: with a fixed dt
    // (adjustTimeStep no) the step may exceed this step's limits.
    void recordExceededLimits(double dt);
    bool viscousLimitExceeded() const { return exceededViscous_.steps > 0; }
    // Non-finite U or p: a blow-up.
    void checkFinite(const Simulation<Dim>& sim, ScalarField pressure, double dt) const;
    // An explicit term beyond its stability limit: its particle-scale mode flips sign and grows
    // every step, so the mass-weighted correlation C = sum m u^{n+1}.u^n / sum m |u^n|^2 falls
    // below -1 (a resolved flow keeps C near 1; a decaying oscillation at the step's Nyquist
    // frequency has -1 < C < 0). Three such steps in a row stop the run as a blow-up. The
    // Stokes-regime capillary step has no energy to check (SPEC.md 8): this is its guard.
    void checkReversal(const Simulation<Dim>& sim, double dt);
    // A particle outside the constant/domain box on a non-periodic axis has escaped.
    void checkEscaped(const Simulation<Dim>& sim, double dt) const;

    // The failure text: dt, the binding limit with all three, the last solves, the exceeded limits.
    std::string diagnosis(double dt) const;
    // The particles a failure is blamed on while U is finite (CASES.md "Output").
    std::vector<std::size_t> suspects(const Simulation<Dim>& sim, double dt) const;

private:
    // Each limit a step's dt went beyond (adjustTimeStep no). The diagnosis names them: by the
    // blow-up the grown speeds make cfl the binding limit and would hide the one that failed.
    struct ExceededLimit {
        long long firstStep = 0, steps = 0;  // steps of this run, 1-based; 0: never exceeded
        double deltaT = 0, limit = 0;        // at the first step
    };

    double referenceDeltaT_ = 0;
    VectorField velocity_, startVelocity_;
    const PressureProjection<Dim>* pressure_ = nullptr;
    const Viscosity<Dim>* viscous_ = nullptr;
    double cflDeltaT_ = 0, forceDeltaT_ = 0, viscousDeltaT_ = 0;
    double maxSpeed_ = 0, maxAcceleration_ = 0;
    ExceededLimit exceededCfl_, exceededForce_, exceededViscous_;
    long long steps_ = 0;  // steps of this run whose dt was recorded
    int reversals_ = 0;    // consecutive steps with C < -1 (checkReversal)
    static constexpr int reversalsToFail_ = 3;
};

extern template class FlowGuard<2>;
extern template class FlowGuard<3>;

}  // namespace spherule
