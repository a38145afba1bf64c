#pragma once
// Incompressible free-surface flow: owns U and p and runs the projection step of SPEC.md
// section 5 (the paper's Algorithm 1 with erratum 2 fixed):
//   forces:     u* = u^n + dt g (gravity on; surface tension adds dt F_int/m in the same hook)
//   viscosity:  u** from the viscous step on u* (Viscosity: implicit paper eq. 17 with u* on
//               the right-hand side, or explicit eq. 8): the implicit solve sees the forces
//   projection: PPE with the kernel-deficiency free-surface term (or exactly div grad, optionally
//               kernel-gradient corrected); u^{n+1} = u** - dt grad p/rho
//   solidMotion: rigid: each solid body gets the rigid motion with its particles' momenta
//               (RigidBodies, SPEC.md section 7); fixed: solids stay at rest; viscous: solids
//               are a liquid of viscosity mu_solid (nothing to do here)
//   advect:     r^{n+1} = r^n + dt u^{n+1} (or trapezoidal), wrapped on periodic axes; rigid
//               bodies by the exact rigid update (rotation about the centroid);
//               with `shifting on` plus the Fickian shift of Lind et al. 2012 (SPEC.md section 5)
// Time step (SPEC.md section 9): C_cfl h/|u|max, C_f sqrt(h/|a|max) and, with explicit
// viscosity, the Gershgorin limit. A non-finite U or p, a failed solve or a collapsing dt
// stops the run (NumericalFailure) with a diagnosis naming the binding limit, the last
// residuals and every limit a fixed dt exceeded; the solver writes the failure snapshot.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "physics/PhysicsModule.hpp"
#include "physics/flow/FlowSettings.hpp"
#include "physics/flow/PressureProjection.hpp"
#include "physics/flow/RigidBodies.hpp"
#include "physics/flow/Viscosity.hpp"

namespace spherule {

template <int Dim>
class FlowModule : public PhysicsModule<Dim> {
public:
    // Reads the flow settings; every input error is thrown here.
    explicit FlowModule(const Simulation<Dim>& sim);
    ~FlowModule() override;

    std::string name() const override { return "flow"; }
    void registerFields(Simulation<Dim>& sim) override;
    void initialise(Simulation<Dim>& sim) override;
    void describe(Log& log) const override;
    bool movesParticles() const override { return true; }

    void preStep(Simulation<Dim>& sim) override;
    TimeStepLimit maxDeltaT(const Simulation<Dim>& sim) const override;
    void viscosity(Simulation<Dim>& sim, double dt) override;
    void forces(Simulation<Dim>& sim, double dt) override;
    void projection(Simulation<Dim>& sim, double dt) override;
    void prepareOutput(Simulation<Dim>& sim) override;
    void solidMotion(Simulation<Dim>& sim, double dt) override;
    void advect(Simulation<Dim>& sim, double dt) override;

    std::string progress() const override;
    std::string timingSummary() const override;

    const FlowSettings& settings() const { return settings_; }
    // The limits of the coming step (after preStep), before the time-step factors' min.
    double cflDeltaT() const { return cflDeltaT_; }
    double forceDeltaT() const { return forceDeltaT_; }
    double viscousDeltaT() const { return viscousDeltaT_; }
    const RigidBodies<Dim>& rigidBodies() const { return bodies_; }

private:
    void updateProperties(const Simulation<Dim>& sim);
    void updateLimits(const Simulation<Dim>& sim);
    std::string diagnosis(double dt) const;
    void checkEscaped(const Simulation<Dim>& sim, double dt) const;
    void recordExceededLimits(double dt);
    std::vector<std::size_t> suspects(const Simulation<Dim>& sim, double dt) const;
    void checkFinite(const Simulation<Dim>& sim, double dt) const;
    void computeShift(const Simulation<Dim>& sim, double dt);
    void updateMotionLimits(const std::vector<Vec<Dim>>& U, double dt);

    // Steps in a row an explicit viscous step may add energy before the run stops (a single
    // one could be a transient of a marginal dt; within the limit none ever does).
    static constexpr int unstableViscousSteps = 10;

    FlowSettings settings_;
    TimeStepFactors factors_;
    double h_ = 0;
    Viscosity<Dim> viscous_;
    PressureProjection<Dim> pressure_;

    VectorField velocity_;
    ScalarField pressureField_;
    VectorField pressureGradient_;  // gradP: the pressure gradient the last projection applied
    std::optional<ScalarField> referenceShepard_;  // shepard0, with densityInvariance
    std::vector<Vec<Dim>> oldVelocity_;  // u^n (preStep): force limit, trapezoidal advection
    std::vector<Vec<Dim>> shift_;        // particle shifting displacement of this step
    std::vector<double> mu_;
    std::vector<char> fixed_;
    bool anyFixed_ = false;
    std::vector<char> rigid_;  // solid particles with solidMotion rigid
    bool anyRigid_ = false;
    RigidBodies<Dim> bodies_;
    std::vector<Vec<Dim>> rigidLag_;  // RigidBodies::advect's lag, added for viscosity and PPE

    double maxSpeed_ = 0, maxAcceleration_ = 0;
    double cflDeltaT_ = 0, forceDeltaT_ = 0, viscousDeltaT_ = 0;
    TimeStepLimit limit_;
    // Each limit a step's dt went beyond (adjustTimeStep no). The diagnosis names them: by the
    // blow-up the grown speeds make cfl the binding limit and would hide the one that failed.
    struct ExceededLimit {
        long long firstStep = 0, steps = 0;  // steps of this run, 1-based; 0: never exceeded
        double deltaT = 0, limit = 0;        // at the first step
    };
    ExceededLimit exceededCfl_, exceededForce_, exceededViscous_;
    double gravityMagnitude_ = 0;
    long long steps_ = 0;
    double propertySeconds_ = 0, forceSeconds_ = 0, advectSeconds_ = 0, rigidSeconds_ = 0;
};

extern template class FlowModule<2>;
extern template class FlowModule<3>;

}  // namespace spherule
