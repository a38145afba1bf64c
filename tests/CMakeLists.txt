add_subdirectory(unit)
add_subdirectory(validation)
add_subdirectory(doc)
add_subdirectory(scripts)
