# Tests of the actuators subsystem (avalon_add_test(...)).
avalon_add_test(avalon_actuators_tests SOURCES
  ballast_trim_test.cc
  control_surface_test.cc
  dsrv_derivation_test.cc
  mass_change_test.cc
  thruster_test.cc
  vehicle_file_test.cc
  vehicle_validation_test.cc)

avalon_add_benchmark(avalon_actuators_benchmark ${PROJECT_SOURCE_DIR}/tests/benchmarks/actuators_benchmark.cc)
