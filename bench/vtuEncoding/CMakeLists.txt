# benchmark: size and write time of the .vtu encodings (doc/ARCHITECTURE.md "Output encoding")
add_executable(bench_vtuEncoding BenchVtuEncoding.cpp)
target_link_libraries(bench_vtuEncoding PRIVATE spherule_io)
