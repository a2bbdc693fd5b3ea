# Tests of the scenario runner (avalon_add_test(...)).
