# Sources of the actuators subsystem (target_sources into avalon): thrusters, the vectored
# propulsor, control surfaces and planes, ballast and trim, and the readers of their tables in a
# vehicle file's [actuators] section.
target_sources(avalon PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/actuator_tables.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/ballast.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/control_plane.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/control_surface.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/propulsor.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/servo.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/thruster.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/trim.cc)
