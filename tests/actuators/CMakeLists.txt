# Tests of the actuators subsystem (avalon_add_test(...)).
avalon_add_test(avalon_actuators_tests SOURCES
  ballast_trim_test.cc
  control_surface_test.cc
  dsrv_derivation_test.cc
  mass_change_test.cc
  ring_wing_test.cc
  thruster_test.cc
  vehicle_file_test.cc
  vehicle_validation_test.cc
  LIBS avalon::docking)  # vehicle_validation_test.cc runs the standard manoeuvres

avalon_add_benchmark(avalon_actuators_benchmark ${PROJECT_SOURCE_DIR}/tests/benchmarks/actuators_benchmark.cc)
if(TARGET avalon_actuators_benchmark)
  target_link_libraries(avalon_actuators_benchmark PRIVATE avalon::docking)  # the vehicle rig
endif()
