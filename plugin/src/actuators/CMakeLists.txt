# Sources of the actuators subsystem (target_sources into avalon).
