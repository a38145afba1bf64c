# unit tests: linearSolvers
