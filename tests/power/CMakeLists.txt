# Tests of the power subsystem: the battery's energy against the draws it states, its [battery]
# table, the DSRV's sizing to its published range, and the runner's energy criterion.
avalon_add_test(avalon_power_tests SOURCES battery_test.cc LIBS avalon::docking)
