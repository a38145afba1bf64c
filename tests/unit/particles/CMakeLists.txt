# unit tests: particles
