# Every third-party library comes from a Debian 12 package (scripts/setup.sh installs them).
# Find hints are in ../shared/design/BUILD-NOTES.md of the project material.

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(MPI REQUIRED COMPONENTS C CXX)
set(HDF5_PREFER_PARALLEL TRUE)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(Boost 1.74 REQUIRED)
find_package(Threads REQUIRED)
find_package(nanoflann REQUIRED)
find_package(spdlog REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(muparser REQUIRED)  # case-file expressions (inlet profiles as functions of x, y, t)

# hypre ships neither a CMake config nor a pkg-config file on Debian 12.
find_path(HYPRE_INCLUDE_DIR HYPRE.h PATH_SUFFIXES hypre REQUIRED)
find_library(HYPRE_LIBRARY HYPRE REQUIRED)
if(NOT TARGET towtank::hypre)
  add_library(towtank::hypre UNKNOWN IMPORTED)
  set_target_properties(towtank::hypre PROPERTIES
    IMPORTED_LOCATION "${HYPRE_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${HYPRE_INCLUDE_DIR}"
    INTERFACE_LINK_LIBRARIES MPI::MPI_C)
endif()

if(TOWTANK_BUILD_TESTS)
  find_package(Catch2 2 REQUIRED)
endif()
