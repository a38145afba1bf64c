# unit tests: neighbours
