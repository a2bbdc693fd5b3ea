# avalon-manoeuvre: standard manoeuvres (turning circle, zig-zag, straight-line speed) for a vehicle file.
find_package(CLI11 REQUIRED)
add_executable(avalon-manoeuvre manoeuvre_main.cc)
target_link_libraries(avalon-manoeuvre PRIVATE avalon::docking CLI11::CLI11)
avalon_set_warnings(avalon-manoeuvre)
install(TARGETS avalon-manoeuvre RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

if(AVALON_BUILD_TESTS)
  # Smoke tests: the tool reports the figures, and rejects bad input with a message and exit code.
  add_test(NAME AvalonManoeuvre.ReportsTurningCircleAndZigZagFigures
    COMMAND avalon-manoeuvre ${PROJECT_SOURCE_DIR}/assets/vehicles/nps_auv2.toml
            --initial-speed 1.8 --approach 20 --max-time 120 --turn 20 --zigzag 20/20)
  set_tests_properties(AvalonManoeuvre.ReportsTurningCircleAndZigZagFigures PROPERTIES
    PASS_REGULAR_EXPRESSION "tactical diameter [0-9.]+ m.*zig-zag 20/20 deg: stable")
  add_test(NAME AvalonManoeuvre.RejectsAMalformedZigZag
    COMMAND avalon-manoeuvre ${PROJECT_SOURCE_DIR}/assets/vehicles/nps_auv2.toml
            --approach 1 --zigzag 20-20)
  set_tests_properties(AvalonManoeuvre.RejectsAMalformedZigZag PROPERTIES WILL_FAIL TRUE)
  add_test(NAME AvalonManoeuvre.RejectsAnUnknownConfiguration
    COMMAND avalon-manoeuvre ${PROJECT_SOURCE_DIR}/assets/vehicles/dsrv.toml --configuration sails)
  set_tests_properties(AvalonManoeuvre.RejectsAnUnknownConfiguration PROPERTIES WILL_FAIL TRUE)
endif()
