# Tests of the docking subsystem (avalon_add_test(...)).
