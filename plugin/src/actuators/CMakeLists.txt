# Sources of the actuators subsystem (target_sources into avalon): thrusters, the vectored
# propulsor, control surfaces and planes, ballast and trim, vehicle files with actuators, and the
# standard manoeuvres.
target_sources(avalon PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/ballast.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/control_plane.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/manoeuvres.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/control_surface.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/propulsor.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/servo.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/thruster.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/trim.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/vehicle_rig.cc
  ${PROJECT_SOURCE_DIR}/plugin/src/vehicle.cc)
