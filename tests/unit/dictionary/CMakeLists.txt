# unit tests: dictionary
