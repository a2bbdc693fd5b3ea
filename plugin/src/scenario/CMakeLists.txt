# Sources of the scenario subsystem (target_sources into avalon).
