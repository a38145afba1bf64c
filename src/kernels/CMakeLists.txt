add_library(spherule_kernels
    Kernel.cpp
    LatticeSums.cpp
)
target_link_libraries(spherule_kernels PUBLIC spherule_core)
