# unit tests: the pair-force profiles and their calibration
spherule_unit_test(test_pairProfile PairProfileTest.cpp)
target_link_libraries(test_pairProfile PRIVATE spherule_physics)
