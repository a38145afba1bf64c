# GoogleTest unit tests, one executable per concern, each registered with CTest (label unit);
# the folders mirror src/.
include(GoogleTest)
# The sanitizer build's leak check: Open MPI (under hypre's BoomerAMG) never frees what it
# allocates at MPI_Init; etc/sanitizer/lsan.supp suppresses its libraries, and the full
# unwinder lets the suppressions see through their frames. Spherule's code stays checked.
if(SPHERULE_SANITIZE)
    set(SPHERULE_UNIT_TEST_ENVIRONMENT
        ENVIRONMENT "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/etc/sanitizer/lsan.supp:fast_unwind_on_malloc=0")
endif()
function(spherule_unit_test name)
    add_executable(${name} ${ARGN})
    target_link_libraries(${name} PRIVATE GTest::gtest_main)
    gtest_discover_tests(${name} PROPERTIES LABELS unit ${SPHERULE_UNIT_TEST_ENVIRONMENT} DISCOVERY_TIMEOUT 60)
endfunction()
add_subdirectory(io)
add_subdirectory(time)
add_subdirectory(geometry)
add_subdirectory(kernels)
add_subdirectory(neighbours)
add_subdirectory(linearSolvers)
add_subdirectory(particles)
add_subdirectory(functionObjects)
add_subdirectory(operators)
add_subdirectory(physics)
