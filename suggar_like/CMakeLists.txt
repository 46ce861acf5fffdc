# suggar_like/: the overset domain-connectivity engine (library) and its command line.
find_package(OpenMP REQUIRED)
add_library(towtank_connectivity STATIC
  trilinear_cell.cpp
  grid_locator.cpp
  body_surface.cpp
  assembly.cpp
  assembly_file.cpp
  connectivity_engine.cpp
  free_surface_conformation.cpp
  assembly_report.cpp
  dci_vtk.cpp
  sphere_in_box.cpp
  wall_weights.cpp
  assembly_digest.cpp
  daemon.cpp
)
target_include_directories(towtank_connectivity PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(towtank_connectivity PUBLIC towtank_shared towtank_protocol OpenMP::OpenMP_CXX PRIVATE hdf5::hdf5 MPI::MPI_C towtank_warnings)

add_executable(suggar_like cli/main.cpp cli/assemble_command.cpp cli/inspect_command.cpp cli/bench_command.cpp cli/serve_command.cpp)
target_link_libraries(suggar_like PRIVATE towtank_connectivity CLI11::CLI11 towtank_warnings)
