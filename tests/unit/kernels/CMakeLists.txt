# unit tests: kernels
spherule_unit_test(test_kernels KernelTest.cpp LatticeSumsTest.cpp)
target_link_libraries(test_kernels PRIVATE spherule_kernels)
