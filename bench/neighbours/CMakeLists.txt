# benchmark: neighbour lists
add_executable(bench_neighbours BenchNeighbours.cpp)
target_link_libraries(bench_neighbours PRIVATE spherule_neighbours)
