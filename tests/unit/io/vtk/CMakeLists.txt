# unit tests: vtk (.vtu write/read, .pvd series, atomic writes, function-object .dat tables)
spherule_unit_test(test_vtk VtkIOTest.cpp PvdSeriesTest.cpp DatWriterTest.cpp FailureSnapshotTest.cpp)
target_link_libraries(test_vtk PRIVATE spherule_io)
