# The shell scripts' logic, on simulated machines (offline, installs nothing).
add_test(NAME installDependencies COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_install_dependencies.sh)
set_tests_properties(installDependencies PROPERTIES LABELS unit TIMEOUT 60)
