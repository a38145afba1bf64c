# unit tests: neighbours
spherule_unit_test(test_neighbours NeighbourListTest.cpp)
target_link_libraries(test_neighbours PRIVATE spherule_neighbours)
