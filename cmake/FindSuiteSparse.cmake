# FindSuiteSparse: CHOLMOD and UMFPACK with their dependencies (SuiteSparse 5.x ships no
# CMake config). Defines SuiteSparse::CHOLMOD and SuiteSparse::UMFPACK imported targets.
find_path(SuiteSparse_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
set(_ss_components cholmod umfpack amd colamd camd ccolamd suitesparseconfig)
set(_ss_vars SuiteSparse_INCLUDE_DIR)
foreach(c IN LISTS _ss_components)
    string(TOUPPER ${c} C)
    find_library(SuiteSparse_${C}_LIBRARY NAMES ${c})
    list(APPEND _ss_vars SuiteSparse_${C}_LIBRARY)
endforeach()
find_package(BLAS QUIET)
find_package(LAPACK QUIET)
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(SuiteSparse REQUIRED_VARS ${_ss_vars})
if(SuiteSparse_FOUND AND NOT TARGET SuiteSparse::CHOLMOD)
    add_library(SuiteSparse::config UNKNOWN IMPORTED)
    set_target_properties(SuiteSparse::config PROPERTIES
        IMPORTED_LOCATION ${SuiteSparse_SUITESPARSECONFIG_LIBRARY}
        INTERFACE_INCLUDE_DIRECTORIES ${SuiteSparse_INCLUDE_DIR})
    foreach(c amd colamd camd ccolamd)
        string(TOUPPER ${c} C)
        add_library(SuiteSparse::${C} UNKNOWN IMPORTED)
        set_target_properties(SuiteSparse::${C} PROPERTIES
            IMPORTED_LOCATION ${SuiteSparse_${C}_LIBRARY}
            INTERFACE_LINK_LIBRARIES SuiteSparse::config)
    endforeach()
    set(_ss_lapack "")
    if(LAPACK_FOUND)
        set(_ss_lapack ${LAPACK_LIBRARIES} ${BLAS_LIBRARIES})
    endif()
    add_library(SuiteSparse::CHOLMOD UNKNOWN IMPORTED)
    set_target_properties(SuiteSparse::CHOLMOD PROPERTIES
        IMPORTED_LOCATION ${SuiteSparse_CHOLMOD_LIBRARY}
        INTERFACE_INCLUDE_DIRECTORIES ${SuiteSparse_INCLUDE_DIR}
        INTERFACE_LINK_LIBRARIES "SuiteSparse::AMD;SuiteSparse::COLAMD;SuiteSparse::CAMD;SuiteSparse::CCOLAMD;SuiteSparse::config;${_ss_lapack}")
    add_library(SuiteSparse::UMFPACK UNKNOWN IMPORTED)
    set_target_properties(SuiteSparse::UMFPACK PROPERTIES
        IMPORTED_LOCATION ${SuiteSparse_UMFPACK_LIBRARY}
        INTERFACE_INCLUDE_DIRECTORIES ${SuiteSparse_INCLUDE_DIR}
        INTERFACE_LINK_LIBRARIES "SuiteSparse::CHOLMOD;SuiteSparse::AMD;SuiteSparse::config;${_ss_lapack}")
endif()
mark_as_advanced(${_ss_vars})
