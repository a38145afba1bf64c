add_library(spherule_operators
    FreeSurface.cpp
    PairMatrix.cpp
    KernelGradient.cpp
    ExactProjectionMatrix.cpp
)
target_link_libraries(spherule_operators PUBLIC spherule_neighbours spherule_particles)
