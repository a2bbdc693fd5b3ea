# Golden-image and window tests of the renderer, the controls mapping, and the render benchmark.
add_library(avalon_render_test_support STATIC image_compare.cc)
target_link_libraries(avalon_render_test_support PUBLIC avalon_render)
avalon_set_warnings(avalon_render_test_support)

avalon_add_test(render_golden_test SOURCES render_golden_test.cc
  LIBS avalon_render avalon_render_test_support)
avalon_add_test(render_unit_test SOURCES controls_test.cc render_unit_test.cc
  LIBS avalon_render)

# The window smoke test needs a display: ctest runs it under xvfb-run when that is installed;
# otherwise it runs bare and skips with the reason unless a display is already there.
add_executable(render_window_test window_smoke_test.cc)
target_link_libraries(render_window_test PRIVATE avalon_test_support GTest::gtest_main avalon_render)
avalon_set_warnings(render_window_test)
find_program(AVALON_XVFB_RUN xvfb-run)
if(AVALON_XVFB_RUN)
  add_test(NAME RenderWindow.SmokeUnderXvfb
    COMMAND ${AVALON_XVFB_RUN} -a -s "-screen 0 1280x720x24" $<TARGET_FILE:render_window_test>)
else()
  add_test(NAME RenderWindow.SmokeUnderXvfb COMMAND render_window_test)
endif()
set_tests_properties(RenderWindow.SmokeUnderXvfb PROPERTIES TIMEOUT 120)

avalon_add_benchmark(render_benchmark ${PROJECT_SOURCE_DIR}/tests/benchmarks/render_benchmark.cc)
if(TARGET render_benchmark)
  target_link_libraries(render_benchmark PRIVATE avalon_render)
endif()

# The instructor station's thousand Ghosts, drawn (the scene of demo/app) and timed.
if(TARGET avalon_demo_app)
  avalon_add_test(instructor_station_test SOURCES instructor_station_test.cc
    LIBS avalon_demo_app)
  avalon_add_benchmark(instructor_benchmark
    ${PROJECT_SOURCE_DIR}/tests/benchmarks/instructor_benchmark.cc)
  if(TARGET instructor_benchmark)
    target_link_libraries(instructor_benchmark PRIVATE avalon_demo_app)
  endif()
endif()

# The collision overlay against the physics world of a scenario (issue 12 item 6).
if(TARGET avalon_demo_app)
  avalon_add_test(collision_overlay_test SOURCES collision_overlay_test.cc
    LIBS avalon_demo_app avalon_render)
  target_compile_definitions(collision_overlay_test PRIVATE
    AVALON_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
endif()
