#pragma once
// A physics module fills the hooks of the step it needs (ARCHITECTURE.md "The step", the
// paper's Algorithm 1). Each hook is a barrier: within one hook no module reads a field
// another writes in that hook. A module the case does not switch on is never constructed.
#include <string>
#include <vector>

#include "physics/Simulation.hpp"

namespace spherule {

template <int Dim>
class PhysicsModule {
public:
    virtual ~PhysicsModule() = default;
    virtual std::string name() const = 0;

    // Before the initial state is read: register the fields this module owns.
    virtual void registerFields(Simulation<Dim>& sim) = 0;
    // After the initial state is read: derived quantities, checks against the particles.
    virtual void initialise(Simulation<Dim>& sim) {}
    // The resolved-settings block of the log: every setting with its default applied and
    // every derived value.
    virtual void describe(Log& log) const = 0;
    // Whether this module moves particles (then neighbours are rebuilt every step).
    virtual bool movesParticles() const { return false; }

    // Hooks in step order. U is u^n until `forces`, which adds the explicit body forces
    // (u* = u^n + dt (g + F_int/m)); `viscosity` then solves the Helmholtz system with u* on
    // the right-hand side (u**, SPEC.md 6) and `projection` makes u** divergence-free.
    virtual void preStep(Simulation<Dim>& sim) {}
    virtual TimeStepLimit maxDeltaT(const Simulation<Dim>& sim) const { return {}; }
    virtual void heat(Simulation<Dim>& sim, double dt) {}
    virtual void forces(Simulation<Dim>& sim, double dt) {}
    virtual void viscosity(Simulation<Dim>& sim, double dt) {}
    virtual void projection(Simulation<Dim>& sim, double dt) {}
    virtual void solidMotion(Simulation<Dim>& sim, double dt) {}
    virtual void advect(Simulation<Dim>& sim, double dt) {}
    virtual void phase(Simulation<Dim>& sim) {}
    // Before a time directory is written: derived output fields (not part of the state).
    virtual void prepareOutput(Simulation<Dim>& sim) {}

    // Appended to the progress line: linear-solver iterations and residuals of this step.
    virtual std::string progress() const { return {}; }
    // Appended to the final summary: where this module's time went.
    virtual std::string timingSummary() const { return {}; }
    // Appended to a failure the run's StepGuard finds (a non-finite value, a collapsed step):
    // what this module's limit and fields were made of, for the diagnosis.
    virtual std::string failureDiagnosis(const Simulation<Dim>& sim) const { return {}; }
};

}  // namespace spherule
