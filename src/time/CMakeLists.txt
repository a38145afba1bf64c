# The run's clock and time-step policy (SPEC.md section 9) over the controlDict settings of io.
add_library(spherule_time
    Time.cpp
)
target_link_libraries(spherule_time PUBLIC spherule_io)
