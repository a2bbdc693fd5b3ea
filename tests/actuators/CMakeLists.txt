# Tests of the actuators subsystem (avalon_add_test(...)).
