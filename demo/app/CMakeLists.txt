# avalon-demo: the docking demo (headless video by default, a window when there is a display).
find_package(CLI11 REQUIRED)
# The session and scene glue, shared by the program and its tests.
add_library(avalon_demo_app STATIC demo_scene.cc demo_session.cc scripted_flight.cc)
target_include_directories(avalon_demo_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(avalon_demo_app PUBLIC avalon::docking avalon::dis avalon_render)
avalon_set_warnings(avalon_demo_app)

add_executable(avalon-demo app_main.cc)
target_link_libraries(avalon-demo PRIVATE avalon_demo_app avalon_demo_output avalon_plots CLI11::CLI11)
target_compile_definitions(avalon-demo PRIVATE AVALON_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
avalon_set_warnings(avalon-demo)
install(TARGETS avalon-demo RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

if(AVALON_BUILD_TESTS)
  # tests/ is added after demo/, so avalon_add_test is not defined yet here: the same by hand.
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_executable(avalon_demo_session_test demo_session_test.cc)
  target_link_libraries(avalon_demo_session_test PRIVATE avalon_demo_app GTest::gtest_main)
  target_compile_definitions(avalon_demo_session_test PRIVATE
    AVALON_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
  avalon_set_warnings(avalon_demo_session_test)

  # The flight recorder's scripted hand flight, for replay_test.cmake (demo/CMakeLists.txt).
  add_executable(avalon-scripted-flight scripted_flight_main.cc)
  target_link_libraries(avalon-scripted-flight PRIVATE avalon_demo_app avalon_demo_output)
  target_compile_definitions(avalon-scripted-flight PRIVATE
    AVALON_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
  avalon_set_warnings(avalon-scripted-flight)
  gtest_discover_tests(avalon_demo_session_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

  # Headless smoke test: a short run at small size with PNG frames, checked by demo_smoke.cmake.
  add_test(NAME AvalonDemo.HeadlessRunWritesFramesTelemetryAndSummary
    COMMAND ${CMAKE_COMMAND}
      -DDEMO=$<TARGET_FILE:avalon-demo>
      -DOUT=${CMAKE_CURRENT_BINARY_DIR}/smoke_headless
      -DMODE=headless
      -P ${CMAKE_CURRENT_SOURCE_DIR}/demo_smoke.cmake)
  # The same through the window under Xvfb (skipped, with the reason, without xvfb-run).
  add_test(NAME AvalonDemo.WindowRunUnderXvfbWritesSummary
    COMMAND ${CMAKE_COMMAND}
      -DDEMO=$<TARGET_FILE:avalon-demo>
      -DOUT=${CMAKE_CURRENT_BINARY_DIR}/smoke_window
      -DMODE=window
      -P ${CMAKE_CURRENT_SOURCE_DIR}/demo_smoke.cmake)
  # A NaN flag and a malformed scenario file give exit status 2 and a message naming the problem.
  add_test(NAME AvalonDemo.RejectsNonFiniteFlagsAndMalformedScenarios
    COMMAND ${CMAKE_COMMAND}
      -DDEMO=$<TARGET_FILE:avalon-demo>
      -DOUT=${CMAKE_CURRENT_BINARY_DIR}/smoke_badinput
      -DMODE=badinput
      -P ${CMAKE_CURRENT_SOURCE_DIR}/demo_smoke.cmake)
  set_tests_properties(AvalonDemo.HeadlessRunWritesFramesTelemetryAndSummary
    AvalonDemo.WindowRunUnderXvfbWritesSummary
    AvalonDemo.RejectsNonFiniteFlagsAndMalformedScenarios PROPERTIES TIMEOUT 300 SKIP_REGULAR_EXPRESSION "SKIPPED:")
endif()
