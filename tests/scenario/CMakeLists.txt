# Tests of the scenario runner: scenario files, and the issue's docking checks on the scenarios of
# assets/scenarios. The benchmarks run the full docking scenario without rendering, and the mesh
# world's design choices one by one.
avalon_add_test(avalon_scenario_tests SOURCES scenario_test.cc LIBS avalon::docking)
avalon_add_test(avalon_mesh_world_tests SOURCES mesh_world_test.cc LIBS avalon::docking)
avalon_add_test(avalon_mesh_geometry_tests SOURCES mesh_geometry_test.cc LIBS avalon::docking)
avalon_add_test(avalon_operator_tests SOURCES operator_test.cc LIBS avalon::docking)
avalon_add_benchmark(avalon_scenario_benchmark ${PROJECT_SOURCE_DIR}/tests/benchmarks/scenario_benchmark.cc)
avalon_add_benchmark(avalon_mesh_world_benchmark
  ${PROJECT_SOURCE_DIR}/tests/benchmarks/mesh_world_benchmark.cc)
foreach(benchmark avalon_scenario_benchmark avalon_mesh_world_benchmark)
  if(TARGET ${benchmark})
    target_link_libraries(${benchmark} PRIVATE avalon::docking)
  endif()
endforeach()
# The rescue mission (MOSUB to the disabled submarine and back until the crew is out), and its
# speed without rendering.
avalon_add_test(avalon_mission_tests SOURCES mission_test.cc LIBS avalon::docking)
avalon_add_benchmark(avalon_mission_benchmark ${PROJECT_SOURCE_DIR}/tests/benchmarks/mission_benchmark.cc)
if(TARGET avalon_mission_benchmark)
  target_link_libraries(avalon_mission_benchmark PRIVATE avalon::docking)
endif()
