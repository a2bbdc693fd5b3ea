# Sources of the scenario subsystem (target_sources into avalon_docking, plugin/src/docking): scenario
# files, the docking world they describe (bodies, shapes, contacts, clearance; on the meshes or on
# primitives), the headless runner, its CSV telemetry, and the criteria and summary report.
target_sources(avalon_docking PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/docking_world.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/flight_recording.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/mesh_world.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/mission.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/mission_file.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/operator_command.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/operator_console.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/runner.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/scenario.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/summary.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/telemetry.cc)
