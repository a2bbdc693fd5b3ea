# avalon-demo: the docking demo (headless video by default, a window when there is a display).
