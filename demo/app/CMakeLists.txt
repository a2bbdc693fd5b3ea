# avalon-demo: the docking demo (headless video by default, a window when there is a display).
find_package(CLI11 REQUIRED)
add_executable(avalon-demo
  app_main.cc
  demo_scene.cc
  demo_session.cc)
target_link_libraries(avalon-demo PRIVATE avalon::avalon avalon::dis avalon_render CLI11::CLI11)
target_compile_definitions(avalon-demo PRIVATE AVALON_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
avalon_set_warnings(avalon-demo)
install(TARGETS avalon-demo RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

if(AVALON_BUILD_TESTS)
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
  set_tests_properties(AvalonDemo.HeadlessRunWritesFramesTelemetryAndSummary
    AvalonDemo.WindowRunUnderXvfbWritesSummary PROPERTIES TIMEOUT 300 SKIP_REGULAR_EXPRESSION "SKIPPED:")
endif()
