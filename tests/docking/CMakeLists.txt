# Tests of the docking subsystem: seal physics and mating phases, the thesis's submarine model,
# thrust allocation, the autopilot's loops and the trim controller.
avalon_add_test(avalon_docking_tests SOURCES
  autopilot_test.cc
  mating_test.cc
  submarine_model_test.cc
  trim_controller_test.cc
  LIBS avalon::docking)
