# unit tests: vtk
