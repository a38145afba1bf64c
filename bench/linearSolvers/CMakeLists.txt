# benchmark: linear solvers on lattice Poisson systems (writes CSV; never fails a build)
add_executable(bench_linearSolvers benchLinearSolvers.cpp)
target_include_directories(bench_linearSolvers PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/linearSolvers)
target_link_libraries(bench_linearSolvers PRIVATE spherule_linearSolvers OpenMP::OpenMP_CXX)
