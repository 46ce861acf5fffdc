# Catch2 v2 unit tests, one file per concept, registered with ctest test by test.
include(Catch)
add_executable(unit_tests
  main.cpp
  test_plot3d_roundtrip.cpp
  test_plot3d_handmade.cpp
  test_plot3d_damaged.cpp
  test_grid_quality.cpp
  test_grid_generators.cpp
  test_vtk_writer.cpp
  test_transforms.cpp
  test_object_hierarchy.cpp
  test_config_schema.cpp
  test_timers.cpp
  test_motions.cpp
  test_waves.cpp
  test_propeller.cpp
  test_hdf5_checkpoint.cpp
  test_hypre_solver.cpp
  test_flow_2d.cpp
  test_corrector_count_watch.cpp
  test_flow_2d_mms.cpp
  test_flow_multiblock.cpp
  test_flow_mpi.cpp
  test_flow_periodic.cpp
  test_dual_mesh_3d.cpp
  test_flow_3d.cpp
  test_flow_overset.cpp
  test_moving_grids.cpp
  test_wall_weights.cpp
  test_field_expression.cpp
  test_connectivity_geometry.cpp
  test_connectivity_assembly.cpp
  test_assembly_report.cpp
  test_protocol.cpp
)
target_link_libraries(unit_tests PRIVATE towtank_solver towtank_connectivity Catch2::Catch2 towtank_warnings)
target_compile_definitions(unit_tests PRIVATE TOWTANK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# -w NoTests: a test whose name ctest and Catch read differently (a ';' splits it into two, each
# matching nothing) fails instead of passing with no test run.
catch_discover_tests(unit_tests EXTRA_ARGS -w NoTests)

# The flow solver on two MPI ranks (OpenMPI refuses root without the two variables; CI runs as root).
find_program(MPIEXEC_PROGRAM NAMES mpiexec mpirun REQUIRED)
add_test(NAME mpi.flow_two_ranks COMMAND ${MPIEXEC_PROGRAM} -np 2 --oversubscribe $<TARGET_FILE:unit_tests> "[mpi]")
# (a rank left waiting in a collective would hang: the timeout ends it as a failure)
set_tests_properties(mpi.flow_two_ranks PROPERTIES ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1" PROCESSORS 2 TIMEOUT 300)

# Command-line checks against the real executable (exit codes, messages, files written).
add_test(NAME cli.grid_tool COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/grid_tool.sh $<TARGET_FILE:towtank>)
add_test(NAME cli.case_files COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/case_files.sh $<TARGET_FILE:towtank> ${PROJECT_SOURCE_DIR})
# ParaView's own readers (VTK's Python bindings) open what towtank writes.
add_test(NAME vtk.paraview_reads_output
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/paraview_reads.sh $<TARGET_FILE:towtank> ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME cli.motions_and_waves COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/motion_commands.sh $<TARGET_FILE:towtank> ${PROJECT_SOURCE_DIR})
add_test(NAME cli.run_flow COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_flow.sh $<TARGET_FILE:towtank>)
add_test(NAME cli.dfg_wall_pressure COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/dfg_wall_pressure.sh $<TARGET_FILE:towtank> ${PROJECT_SOURCE_DIR})
add_test(NAME cli.run_flow_mpi COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_flow_mpi.sh $<TARGET_FILE:towtank>)
set_tests_properties(cli.run_flow_mpi PROPERTIES PROCESSORS 2)
add_test(NAME cli.suggar_like COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/suggar_like.sh $<TARGET_FILE:suggar_like> ${PROJECT_SOURCE_DIR})
add_test(NAME cli.run_overset COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_overset.sh $<TARGET_FILE:towtank> $<TARGET_FILE:suggar_like>)
add_test(NAME cli.run_moving_overset COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_moving_overset.sh $<TARGET_FILE:towtank> $<TARGET_FILE:suggar_like>)
add_test(NAME cli.protocol COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/protocol.sh $<TARGET_FILE:towtank> $<TARGET_FILE:suggar_like> ${PROJECT_SOURCE_DIR})
