#pragma once
// The one explicit registration point of physics modules: which module a case's
// constant/physicsProperties switches on.
#include <memory>
#include <vector>

#include "physics/PhysicsModule.hpp"

namespace spherule {

template <int Dim>
std::vector<std::unique_ptr<PhysicsModule<Dim>>> createModules(const Simulation<Dim>& sim);

}  // namespace spherule
