# Benchmarks: never fail the build.
add_subdirectory(neighbours)
add_subdirectory(linearSolvers)
