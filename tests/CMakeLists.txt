find_package(GTest REQUIRED)
include(GoogleTest)

# Fixtures and scenes shared by the tests (and, where it helps, the benchmarks).
add_library(avalon_test_support STATIC
  support/models.cc
  support/test_world.cc)
target_include_directories(avalon_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(avalon_test_support PUBLIC avalon::avalon GTest::gtest)
target_compile_definitions(avalon_test_support PUBLIC
  AVALON_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  AVALON_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
avalon_set_warnings(avalon_test_support)

# avalon_add_test(<name> SOURCES <files...> [LIBS <targets...>])
# One GoogleTest executable; each TEST becomes its own ctest entry.
function(avalon_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE avalon_test_support GTest::gtest_main ${ARG_LIBS})
  avalon_set_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

# avalon_add_benchmark(<name> <sources...>): a Google Benchmark program (run it from a Release build).
if(AVALON_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()
function(avalon_add_benchmark name)
  if(NOT AVALON_BUILD_BENCHMARKS)
    return()
  endif()
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE avalon_test_support benchmark::benchmark)
  avalon_set_warnings(${name})
endfunction()

if(AVALON_BUILD_TESTS)
  avalon_add_test(avalon_core_tests SOURCES
    added_mass_test.cc
    bullet_range_test.cc
    coefficients_test.cc
    dsrv_convergence_test.cc
    frames_test.cc
    hydrodynamics_action_test.cc
    hydrodynamics_fleet_test.cc
    lifetime_test.cc
    physics_fidelity_test.cc
    physics_validation_test.cc
    readme_example_test.cc
    substep_test.cc
    vehicle_file_test.cc
    vehicle_geometry_test.cc
    water_test.cc
    # bullet_range_test.cc also reads scenario files (avalon::docking).
    LIBS avalon::docking)
  # substep_test.cc checks an internal header (plugin/src/internal/).
  target_include_directories(avalon_core_tests PRIVATE ${PROJECT_SOURCE_DIR}/plugin/src)
  target_compile_options(avalon_core_tests PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-psabi>)
  add_subdirectory(geometry)
  add_subdirectory(actuators)
  add_subdirectory(power)
  add_subdirectory(docking)
  add_subdirectory(dis)
  add_subdirectory(dis_faults)
  # Inputs the fuzzers once found faults with (tests/fuzz/, docs/reliability.md).
  avalon_add_test(avalon_fuzz_regression_tests SOURCES fuzz/regressions_test.cc LIBS avalon::docking)
  add_subdirectory(scenario)
  if(TARGET avalon_render)
    add_subdirectory(render)
  endif()
  if(TARGET avalon-sweep)
    add_subdirectory(sweep)
  endif()
endif()

avalon_add_benchmark(avalon_core_benchmarks benchmarks/hydrodynamics_benchmark.cc)

# The README's code is the code tests/readme_example_test.cc compiles and runs.
if(AVALON_BUILD_TESTS)
  add_test(NAME Docs.ReadmeShowsTheTestedExamples
    COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
            -P ${PROJECT_SOURCE_DIR}/cmake/CheckReadmeExamples.cmake)
endif()

# The house style is clang-format (Debian's version 14); CI runs this with the tests.
find_program(AVALON_CLANG_FORMAT NAMES clang-format-14 clang-format)
if(AVALON_BUILD_TESTS AND AVALON_CLANG_FORMAT)
  add_test(NAME Style.SourcesAreClangFormatted
    COMMAND ${CMAKE_COMMAND} -DCLANG_FORMAT=${AVALON_CLANG_FORMAT} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
            -P ${PROJECT_SOURCE_DIR}/cmake/CheckFormat.cmake)
endif()

# The repository is complete on its own: no doc or comment cites a file that is not in it.
find_program(AVALON_GIT git)
if(AVALON_BUILD_TESTS AND AVALON_GIT)
  add_test(NAME Docs.CiteOnlyFilesInTheRepository
    COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
            -P ${PROJECT_SOURCE_DIR}/cmake/CheckDocLinks.cmake)
endif()
