# Tests of the geometry subsystem: meshes, properties from geometry, exact partial submersion,
# collision shapes, and the floating and contact checks of issue 3.
add_library(avalon_geometry_test_support STATIC mesh_factory.cc)
target_include_directories(avalon_geometry_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(avalon_geometry_test_support PUBLIC avalon::avalon)
avalon_set_warnings(avalon_geometry_test_support)

if(AVALON_BUILD_TESTS)
  avalon_add_test(avalon_geometry_tests
    SOURCES
      assets_test.cc
      collision_shapes_test.cc
      floating_test.cc
      mass_properties_test.cc
      mesh_hull_test.cc
      mesh_import_config_test.cc
      mesh_parts_test.cc
      triangle_mesh_test.cc
    LIBS avalon_geometry_test_support tomlplusplus::tomlplusplus)
  # mesh_import_config_test.cc checks an internal reader (plugin/src/geometry/).
  target_include_directories(avalon_geometry_tests PRIVATE ${PROJECT_SOURCE_DIR}/plugin/src)
endif()

avalon_add_benchmark(avalon_geometry_benchmarks
  ${CMAKE_CURRENT_SOURCE_DIR}/../benchmarks/geometry_benchmark.cc)
if(TARGET avalon_geometry_benchmarks)
  target_link_libraries(avalon_geometry_benchmarks PRIVATE avalon_geometry_test_support)
endif()
