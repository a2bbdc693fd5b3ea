# Tests of the geometry subsystem (avalon_add_test(...)).
