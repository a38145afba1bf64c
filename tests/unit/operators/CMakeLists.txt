# unit tests: the SPH operators of src/operators
spherule_unit_test(test_operators PairMatrixTest.cpp GradientTest.cpp LaplacianTest.cpp ExactProjectionMatrixTest.cpp)
target_link_libraries(test_operators PRIVATE spherule_operators)
