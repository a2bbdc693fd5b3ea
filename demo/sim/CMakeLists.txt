# avalon-sim: runs a scenario file headless, prints its summary, writes telemetry CSV, and exits
# non-zero when the scenario fails.
find_package(CLI11 REQUIRED)
add_executable(avalon-sim sim_main.cc)
target_link_libraries(avalon-sim PRIVATE avalon::docking CLI11::CLI11)
avalon_set_warnings(avalon-sim)
install(TARGETS avalon-sim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
