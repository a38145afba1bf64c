# unit tests: time (controlDict semantics: names, stepping, write times, stop, restart) and the
# units it stands on: io/TimeControls, io/TimeDirectories, io/FileWatcher, core/StopSignals.
spherule_unit_test(test_time TimeNameTest.cpp TimeSteppingTest.cpp TimeRunControlTest.cpp TimeControlsTest.cpp
                   TimeDirectoriesTest.cpp FileWatcherTest.cpp StopSignalsTest.cpp)
target_link_libraries(test_time PRIVATE spherule_time)
