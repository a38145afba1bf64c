add_library(spherule_core
    Error.cpp
    Log.cpp
    StopSignals.cpp
)
target_include_directories(spherule_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(spherule_core PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX)
target_compile_definitions(spherule_core PUBLIC SPHERULE_VERSION="${PROJECT_VERSION}")
