# The docking demo (avalon-demo) and the headless scenario runner (avalon-sim).
