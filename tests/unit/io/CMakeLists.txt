# unit tests of src/io: dictionaries, settings tables, VTK and .dat output
add_subdirectory(dictionary)
add_subdirectory(settings)
add_subdirectory(vtk)
