# Determinism across front ends, run by ctest as
#   cmake -DSIM=<avalon-sim> -DDEMO=<avalon-demo> -DSCENARIO=<file> -DOUT=<dir> -P determinism_test.cmake
# The same scenario through avalon-sim and through the headless demo (no video) must give telemetry
# that is identical byte for byte: both front ends drive the same ScenarioRunner, the demo in
# chunks of its frame and DIS intervals, and the result must not depend on that. A recorded hand
# flight and its replays in both front ends are compared the same way in replay_test.cmake.
if(NOT SIM OR NOT DEMO OR NOT SCENARIO OR NOT OUT)
  message(FATAL_ERROR "usage: cmake -DSIM=... -DDEMO=... -DSCENARIO=... -DOUT=... -P ${CMAKE_SCRIPT_MODE_FILE}")
endif()
file(REMOVE_RECURSE "${OUT}")
file(MAKE_DIRECTORY "${OUT}/demo")
set(duration 20)
execute_process(COMMAND "${SIM}" "${SCENARIO}" --duration ${duration} --quiet
                        --telemetry "${OUT}/sim.csv"
                RESULT_VARIABLE sim_rc ERROR_VARIABLE sim_err TIMEOUT 240)
execute_process(COMMAND "${DEMO}" --headless --no-video --quiet --duration ${duration}
                        --scenario "${SCENARIO}" --output-dir "${OUT}/demo"
                RESULT_VARIABLE demo_rc ERROR_VARIABLE demo_err TIMEOUT 240)
# 0 or 1: the scenario ran (its criteria are for the whole duration, not these 20 s).
foreach(front sim demo)
  if(NOT ${front}_rc MATCHES "^[01]$")
    message(FATAL_ERROR "${front}: exit status ${${front}_rc}\n${${front}_err}")
  endif()
endforeach()
file(STRINGS "${OUT}/sim.csv" sim_lines)
file(STRINGS "${OUT}/demo/telemetry.csv" demo_lines)
list(LENGTH sim_lines sim_count)
list(LENGTH demo_lines demo_count)
if(sim_count LESS 100)
  message(FATAL_ERROR "avalon-sim wrote ${sim_count} lines of telemetry for ${duration} s")
endif()
if(NOT sim_count EQUAL demo_count)
  message(FATAL_ERROR "avalon-sim wrote ${sim_count} lines, the demo ${demo_count}")
endif()
math(EXPR last "${sim_count} - 1")
foreach(i RANGE ${last})
  list(GET sim_lines ${i} a)
  list(GET demo_lines ${i} b)
  if(NOT a STREQUAL b)
    math(EXPR line "${i} + 1")
    message(FATAL_ERROR "telemetry differs first at line ${line}:\n  avalon-sim:  ${a}\n  avalon-demo: ${b}")
  endif()
endforeach()
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files "${OUT}/sim.csv"
                        "${OUT}/demo/telemetry.csv" RESULT_VARIABLE differ)
if(differ)
  message(FATAL_ERROR "the telemetry files differ in bytes that are not lines (line ends?)")
endif()
message("avalon-sim and avalon-demo wrote the same ${sim_count} lines of telemetry, byte for byte")
