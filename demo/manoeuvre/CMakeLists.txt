# avalon-manoeuvre: standard manoeuvres (turning circle, zig-zag, straight-line speed) for a vehicle file.
find_package(CLI11 REQUIRED)
add_executable(avalon-manoeuvre manoeuvre_main.cc)
target_link_libraries(avalon-manoeuvre PRIVATE avalon::avalon CLI11::CLI11)
avalon_set_warnings(avalon-manoeuvre)
install(TARGETS avalon-manoeuvre RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
