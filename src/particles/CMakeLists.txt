add_library(spherule_particles
    ParticleSet.cpp
)
target_link_libraries(spherule_particles PUBLIC spherule_io)
