# unit tests of src/physics, one folder per model
spherule_unit_test(test_particleFile ParticleFileTest.cpp)
target_link_libraries(test_particleFile PRIVATE spherule_physics)
add_subdirectory(flow)
add_subdirectory(heatConduction)
add_subdirectory(surfaceTension)
