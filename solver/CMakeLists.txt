# solver/: the towtank executable and its library.
add_library(towtank_solver STATIC
  case_schema.cpp
  cli/grid_report.cpp
  cli/grid_commands.cpp
  cli/prepare_command.cpp
  cli/run_context.cpp
  cli/plot.cpp
  cli/motion_commands.cpp
)
target_include_directories(towtank_solver PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(towtank_solver PUBLIC towtank_shared CLI11::CLI11 PRIVATE towtank_warnings)

add_executable(towtank cli/main.cpp)
target_link_libraries(towtank PRIVATE towtank_solver towtank_warnings)
target_compile_definitions(towtank PRIVATE TOWTANK_VERSION="${PROJECT_VERSION}")

# Motions (Eqs. 34-45), incident waves (Eqs. 46-51) and the propeller body force (Eqs. 28-33):
# libraries the flow solver calls, each verified on its own.
target_sources(towtank_solver PRIVATE
  motions/kinematics.cpp
  motions/rigid_body.cpp
  motions/predictor_corrector.cpp
  motions/prescribed_motion.cpp
  motions/six_dof_body.cpp
  motions/motion_case.cpp
)
target_sources(towtank_solver PRIVATE
  waves/wave_spectrum.cpp
  waves/incident_waves.cpp
  waves/wave_case.cpp
)
target_sources(towtank_solver PRIVATE propeller/hough_ordway.cpp propeller/propeller_case.cpp)

# The flow solver core: MPI, hypre, the dual mesh, the incompressible PISO solver.
target_sources(towtank_solver PRIVATE
  parallel/mpi_session.cpp
  parallel/node_partition.cpp
  linear/sparse_matrix.cpp
  linear/hypre_solver.cpp
  mesh/dual_mesh.cpp
  mesh/dual_mesh_gradients.cpp
  mesh/dual_mesh_motion.cpp
  mesh/grid_velocity.cpp
  flow/field_expression.cpp
  flow/incompressible_flow.cpp
  flow/flow_boundaries.cpp
  flow/quadratic_face_fluxes.cpp
  flow/edge_rows.cpp
  flow/pressure_correction.cpp
  flow/flow_overset.cpp
  flow/flow_motion.cpp
  flow/flow_checkpoint.cpp
  flow/wall_forces.cpp
  flow/point_probes.cpp
  flow/flow_case.cpp
  flow/corrector_count_watch.cpp
  overset/overset_case.cpp
  overset/overset_motion.cpp
  overset/object_motion.cpp
  overset/overlapping_walls.cpp
  cli/run_command.cpp
)
target_link_libraries(towtank_solver PUBLIC towtank::hypre MPI::MPI_CXX PRIVATE muparser::muparser)

# Connectivity: the backends (daemon over the protocol, in-process engine, replay) and the
# motion driver that plays prescribed motions through them.
target_sources(towtank_solver PRIVATE overset/connectivity_backend.cpp overset/overset_nodes.cpp cli/drive_command.cpp)
target_link_libraries(towtank_solver PUBLIC towtank_connectivity towtank_protocol)
