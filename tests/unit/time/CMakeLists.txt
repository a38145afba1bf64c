# unit tests: time
