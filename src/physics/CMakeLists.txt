add_library(spherule_physics
    CaseSettings.cpp
    Simulation.cpp
    Modules.cpp
    StateIO.cpp
    heatConduction/ThermalProperties.cpp
    heatConduction/HeatConduction.cpp
    phaseChange/MeltingCurve.cpp
    phaseChange/PhaseChange.cpp
    flow/FlowSettings.cpp
    flow/Viscosity.cpp
    flow/PressureProjection.cpp
    flow/FlowModule.cpp
    flow/RigidBodies.cpp
    surfaceTension/SurfaceProperties.cpp
    surfaceTension/SurfaceTension.cpp
)
target_link_libraries(spherule_physics PUBLIC spherule_operators spherule_linearSolvers spherule_io)
