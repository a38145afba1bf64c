# FindHypre: hypre's BoomerAMG (Debian's libhypre-dev ships no CMake config). Debian builds
# hypre on MPI, so its headers include mpi.h: MPI comes along, found through its C++
# component (the project enables CXX only), which carries the C headers and library.
# Defines Hypre::Hypre.
find_path(Hypre_INCLUDE_DIR HYPRE_parcsr_ls.h PATH_SUFFIXES hypre)
find_library(Hypre_LIBRARY NAMES HYPRE)
find_package(MPI QUIET COMPONENTS CXX)  # the project enables CXX only
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(Hypre REQUIRED_VARS Hypre_LIBRARY Hypre_INCLUDE_DIR MPI_CXX_FOUND)
if(Hypre_FOUND AND NOT TARGET Hypre::Hypre)
    add_library(Hypre::Hypre UNKNOWN IMPORTED)
    set_target_properties(Hypre::Hypre PROPERTIES
        IMPORTED_LOCATION ${Hypre_LIBRARY}
        INTERFACE_INCLUDE_DIRECTORIES ${Hypre_INCLUDE_DIR}
        INTERFACE_LINK_LIBRARIES MPI::MPI_CXX)
endif()
mark_as_advanced(Hypre_INCLUDE_DIR Hypre_LIBRARY)
