add_library(spherule_physics
    PhysicsModule.cpp
)
target_link_libraries(spherule_physics PUBLIC spherule_operators spherule_linearSolvers spherule_io)
