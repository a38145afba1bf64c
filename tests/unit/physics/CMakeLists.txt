# unit tests of src/physics, one folder per model
add_subdirectory(flow)
add_subdirectory(heatConduction)
add_subdirectory(surfaceTension)
