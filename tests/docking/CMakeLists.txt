# Tests of the docking subsystem: seal physics and mating phases, the thesis's submarine model,
# thrust allocation and the autopilot's loops.
avalon_add_test(avalon_docking_tests SOURCES
  autopilot_test.cc
  mating_test.cc
  submarine_model_test.cc
  LIBS avalon::docking)
