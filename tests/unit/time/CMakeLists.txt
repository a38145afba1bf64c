# unit tests: time (controlDict semantics: names, stepping, write times, stop, restart)
spherule_unit_test(test_time TimeNameTest.cpp TimeSteppingTest.cpp TimeRunControlTest.cpp TimeControlsReadTest.cpp)
target_link_libraries(test_time PRIVATE spherule_io)
