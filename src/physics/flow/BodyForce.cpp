#include "physics/flow/BodyForce.hpp"

#include <sstream>

#include "core/Format.hpp"
#include "particles/FieldNames.hpp"
#include "physics/flow/SolidMotionStep.hpp"

namespace spherule {

template <int Dim>
BodyForce<Dim>::BodyForce(const Simulation<Dim>& sim, const FlowSettings& settings) : g_(settings.g)
{
}

template <int Dim>
void BodyForce<Dim>::registerFields(Simulation<Dim>& sim)
{
    velocity_ = sim.particles.addVector(fieldName::velocity);
    motion_ = sim.particles.addInt(fieldName::motion, 0, false);
}

template <int Dim>
void BodyForce<Dim>::forces(Simulation<Dim>& sim, double dt)
{
    Stopwatch watch;
    Vec<Dim> g;
    for (int d = 0; d < Dim; ++d) g[d] = g_[d];
    auto& U = sim.particles[velocity_];
    const auto& motion = sim.particles[motion_];
    constexpr auto fixed = static_cast<std::int64_t>(Motion::fixed);
    for (std::size_t a = 0; a < U.size(); ++a)
        if (motion[a] != fixed) U[a] += dt * g;  // u* = u^n + dt g (SPEC.md section 5, step 1)
    seconds_ += watch.seconds();
}

template <int Dim>
std::string BodyForce<Dim>::timingSummary() const
{
    return "  gravity: forces " + formatNumber(seconds_, 4) + " s\n";
}

template <int Dim>
void BodyForce<Dim>::describe(Log& log) const
{
    std::ostringstream o;
    o << "    g                  (" << g_[0] << ' ' << g_[1] << ' ' << g_[2] << ") m/s^2\n";
    log.stream() << o.str();
}

template class BodyForce<2>;
template class BodyForce<3>;

}  // namespace spherule
