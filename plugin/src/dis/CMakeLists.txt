# avalon_dis: DIS 7 networking (Entity State PDUs, dead reckoning, UDP).
# A library of its own so that only programs that network pull in GeographicLib and sockets.
include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH /usr/share/cmake/geographiclib)
find_package(GeographicLib REQUIRED)

add_library(avalon_dis
  dead_reckoning.cc
  entity_state_pdu.cc
  fault_transport.cc
  geodesy.cc
  listener.cc
  player_ghost.cc
  publisher.cc
  udp_transport.cc)
add_library(avalon::dis ALIAS avalon_dis)
set_target_properties(avalon_dis PROPERTIES EXPORT_NAME dis POSITION_INDEPENDENT_CODE ON)
avalon_set_warnings(avalon_dis)
target_link_libraries(avalon_dis PUBLIC avalon::avalon PRIVATE ${GeographicLib_LIBRARIES})
target_include_directories(avalon_dis PRIVATE ${GeographicLib_INCLUDE_DIRS})

install(TARGETS avalon_dis EXPORT avalonTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
