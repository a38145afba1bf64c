# unit tests: heat conduction and its latent-heat models
spherule_unit_test(test_latentHeat LatentHeatModelTest.cpp)
target_link_libraries(test_latentHeat PRIVATE spherule_physics)
