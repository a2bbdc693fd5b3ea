# avalon_docking (avalon::docking): the DSRV docking layer on top of the hydrodynamics library.
# This folder holds the mating state machine and skirt seal physics, the thesis's kinematic
# submarine, the DSRV's autopilot and docking guidance, its trim controller, the vehicle rig (one
# vehicle alone in open water) and the standard manoeuvres run on it; plugin/src/scenario adds the
# scenario files and the headless runner. Headers live under plugin/include/avalon/docking/ and .../scenario/.
include(GNUInstallDirs)

add_library(avalon_docking
  autopilot.cc
  manoeuvres.cc
  mating.cc
  submarine_model.cc
  trim_controller.cc
  vehicle_rig.cc)
add_library(avalon::docking ALIAS avalon_docking)
set_target_properties(avalon_docking PROPERTIES EXPORT_NAME docking POSITION_INDEPENDENT_CODE ON)
avalon_set_warnings(avalon_docking)
# The scenario reader shares the core's configuration reader (plugin/src/internal/config_reader.h).
target_include_directories(avalon_docking PRIVATE ${PROJECT_SOURCE_DIR}/plugin/src)
target_link_libraries(avalon_docking PUBLIC avalon::avalon PRIVATE tomlplusplus::tomlplusplus)

install(TARGETS avalon_docking EXPORT avalonTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
