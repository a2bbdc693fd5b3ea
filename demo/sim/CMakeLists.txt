# avalon-sim: runs a scenario file headless.
