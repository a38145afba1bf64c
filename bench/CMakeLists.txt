# Benchmarks: never fail the build.
add_subdirectory(neighbours)
