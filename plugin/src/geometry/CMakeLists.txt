# Sources of the geometry subsystem (target_sources into avalon).
