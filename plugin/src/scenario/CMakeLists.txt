# Sources of the scenario subsystem (target_sources into avalon): scenario files, the world they
# describe, and the headless runner with its telemetry and summary.
target_sources(avalon PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/mesh_world.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/runner.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/scenario.cc)
