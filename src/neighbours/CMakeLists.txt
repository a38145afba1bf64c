add_library(spherule_neighbours
    CellList.cpp
    NeighbourList.cpp
)
target_link_libraries(spherule_neighbours PUBLIC spherule_kernels spherule_core)
