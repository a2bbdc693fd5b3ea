# Tests of the dis subsystem (avalon_add_test(...)).
