# Validation tests: the real applications on real case folders (label validation).

# Each test runs a Python script with Debian's interpreter (meshio, numpy) against this build.
set(SPHERULE_PYTHON /usr/bin/python3)
function(spherule_python_test name script label)
    add_test(NAME ${name} COMMAND ${SPHERULE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/${script} ${ARGN})
    set_tests_properties(${name} PROPERTIES LABELS ${label}
        ENVIRONMENT "SPHERULE_BUILD=${PROJECT_BINARY_DIR};OMP_NUM_THREADS=1"
        TIMEOUT 900)
endfunction()

spherule_python_test(badInput badInput/test_bad_input.py badInput)
spherule_python_test(restartBasic restart/test_restart.py validation basic/blockAndDisc 0.5 1)
spherule_python_test(runControl runControl/test_run_control.py validation)
