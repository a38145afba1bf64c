# Regions of space read from a dictionary (particleDict's regions): one file pair per type.
add_library(spherule_geometry
    Regions.cpp
    BoxRegion.cpp
    SphereRegion.cpp
    CylinderRegion.cpp
)
target_link_libraries(spherule_geometry PUBLIC spherule_io)
