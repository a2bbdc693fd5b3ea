# Sources of the docking subsystem (target_sources into avalon).
