# Sources of the docking subsystem (target_sources into avalon): the mating state machine and skirt
# seal physics, the thesis's kinematic submarine, and the DSRV's autopilot and docking guidance.
target_sources(avalon PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/autopilot.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/mating.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/submarine_model.cc)
