# unit tests: vtk (.vtu write/read, .pvd series, atomic writes and their stale temporaries,
# function-object .dat tables) and the case lock
spherule_unit_test(test_vtk VtkIOTest.cpp PvdSeriesTest.cpp DatWriterTest.cpp FailureSnapshotTest.cpp CaseLockTest.cpp)
target_link_libraries(test_vtk PRIVATE spherule_io)
