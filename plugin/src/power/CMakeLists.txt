# Sources of the power subsystem (target_sources into avalon): the battery the actuators draw from,
# read from a vehicle file's [battery] table.
target_sources(avalon PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/battery.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/battery_table.cc)
