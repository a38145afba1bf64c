add_library(spherule_operators
    FreeSurface.cpp
    PairMatrix.cpp
)
target_link_libraries(spherule_operators PUBLIC spherule_neighbours spherule_particles)
