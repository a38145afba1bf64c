# unit tests: flow operators
spherule_unit_test(test_viscousOperator ViscousOperatorTest.cpp)
target_link_libraries(test_viscousOperator PRIVATE spherule_physics)
