# Finds LAMMPS's C library interface (liblammps and lammps/library.h) without LAMMPS's own CMake
# package: Debian's liblammps-dev ships LAMMPSConfig.cmake, but that package also imports the
# `lmp` executable of the separate `lammps` package and stops configure with a FATAL_ERROR when
# it is missing. drpack links only the library, so it looks for the library alone.
#
# Defines LAMMPSLibrary_FOUND and, when found, the imported target LAMMPS::lammps with the same
# usage requirements as LAMMPS's package (its headers, LAMMPS_SMALLBIG, MPI::MPI_CXX).
find_path(LAMMPSLibrary_INCLUDE_DIR lammps/library.h)
find_library(LAMMPSLibrary_LIBRARY NAMES lammps lammps_mpi)
find_package(MPI QUIET COMPONENTS CXX)

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(LAMMPSLibrary
  REQUIRED_VARS LAMMPSLibrary_LIBRARY LAMMPSLibrary_INCLUDE_DIR MPI_CXX_FOUND)

if(LAMMPSLibrary_FOUND AND NOT TARGET LAMMPS::lammps)
  add_library(LAMMPS::lammps UNKNOWN IMPORTED)
  set_target_properties(LAMMPS::lammps PROPERTIES
    IMPORTED_LOCATION "${LAMMPSLibrary_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${LAMMPSLibrary_INCLUDE_DIR}"
    INTERFACE_COMPILE_DEFINITIONS LAMMPS_SMALLBIG
    INTERFACE_LINK_LIBRARIES MPI::MPI_CXX)
endif()
mark_as_advanced(LAMMPSLibrary_INCLUDE_DIR LAMMPSLibrary_LIBRARY)
