# The flight recorder across front ends, run by ctest as
#   cmake -DFLY=<avalon-scripted-flight> -DSIM=<avalon-sim> -DDEMO=<avalon-demo> -DOUT=<dir>
#         -P replay_test.cmake
# A manual flight scripted through the window's input path (DemoSession) writes its telemetry and
# its flight recording; `avalon-sim --replay` and `avalon-demo --headless --replay` must write the
# same telemetry byte for byte. A truncated recording and hostile ones are refused with exit
# status 2 and a message naming the file, the line and the field.
if(NOT FLY OR NOT SIM OR NOT DEMO OR NOT OUT)
  message(FATAL_ERROR "usage: cmake -DFLY=... -DSIM=... -DDEMO=... -DOUT=... -P ${CMAKE_SCRIPT_MODE_FILE}")
endif()
file(REMOVE_RECURSE "${OUT}")
file(MAKE_DIRECTORY "${OUT}/demo")
execute_process(COMMAND "${FLY}" "${OUT}/flight" RESULT_VARIABLE rc ERROR_VARIABLE err TIMEOUT 240)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the scripted flight failed (${rc}):\n${err}")
endif()
set(recording "${OUT}/flight/flight_recording.txt")
file(STRINGS "${recording}" inputs REGEX "^input ")
list(LENGTH inputs input_count)
if(input_count LESS 10)
  message(FATAL_ERROR "the recording holds ${input_count} inputs")
endif()
execute_process(COMMAND "${SIM}" --replay "${recording}" --quiet --telemetry "${OUT}/sim.csv"
                RESULT_VARIABLE sim_rc ERROR_VARIABLE sim_err TIMEOUT 240)
execute_process(COMMAND "${DEMO}" --headless --no-video --quiet --replay "${recording}"
                        --output-dir "${OUT}/demo"
                RESULT_VARIABLE demo_rc ERROR_VARIABLE demo_err TIMEOUT 240)
# 0 or 1: the flight ran (a 16 s hand flight does not meet the scenario's docking criteria).
foreach(front sim demo)
  if(NOT ${front}_rc MATCHES "^[01]$")
    message(FATAL_ERROR "${front} --replay: exit status ${${front}_rc}\n${${front}_err}")
  endif()
endforeach()
file(STRINGS "${OUT}/flight/telemetry.csv" flown)
list(LENGTH flown flown_count)
if(flown_count LESS 100)
  message(FATAL_ERROR "the flight wrote ${flown_count} lines of telemetry")
endif()
foreach(replay "${OUT}/sim.csv" "${OUT}/demo/telemetry.csv")
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files "${OUT}/flight/telemetry.csv" "${replay}"
                  RESULT_VARIABLE differ)
  if(differ)
    file(STRINGS "${replay}" replayed)
    list(LENGTH replayed replayed_count)
    message(FATAL_ERROR "${replay} (${replayed_count} lines) differs from the flight's telemetry "
                        "(${flown_count} lines)")
  endif()
endforeach()

# Refusals: each recording, the message it must give (file:line: field: ...).
file(READ "${recording}" whole)
string(LENGTH "${whole}" size)
math(EXPR half "${size} / 2")
string(SUBSTRING "${whole}" 0 ${half} truncated)
file(WRITE "${OUT}/truncated.txt" "${truncated}")
string(REGEX REPLACE "end [0-9]+\n$" "end 3\n" early "${whole}")
file(WRITE "${OUT}/early_end.txt" "${early}")
file(WRITE "${OUT}/hostile.txt" "avalon-flight-recording 1\nscenario /etc/passwd\ninput 5 rm_-rf\n")
file(WRITE "${OUT}/version.txt" "avalon-flight-recording 99\n")
set(cases
  "truncated.txt@:[0-9]+: (input|input.command|input.substep|end): "
  "early_end.txt@:[0-9]+: end: the flight ends before its last input"
  "hostile.txt@:3: input.command: unknown command 'rm_-rf'"
  "version.txt@:1: version: version 99 is not supported")
foreach(case IN LISTS cases)
  string(REPLACE "@" ";" parts "${case}")
  list(GET parts 0 name)
  list(GET parts 1 expected)
  foreach(front SIM DEMO)
    if(front STREQUAL "SIM")
      set(command "${SIM}" --replay "${OUT}/${name}" --quiet)
    else()
      set(command "${DEMO}" --headless --no-video --quiet --replay "${OUT}/${name}"
                  --output-dir "${OUT}/demo_refused")
    endif()
    execute_process(COMMAND ${command} RESULT_VARIABLE rc ERROR_VARIABLE err TIMEOUT 60)
    if(NOT rc EQUAL 2)
      message(FATAL_ERROR "${front} --replay ${name}: exit status ${rc}, not 2\n${err}")
    endif()
    if(NOT err MATCHES "${name}${expected}")
      message(FATAL_ERROR "${front} --replay ${name}: message does not match '${expected}':\n${err}")
    endif()
  endforeach()
endforeach()
message("the recorded flight (${input_count} inputs, ${flown_count} lines of telemetry) replays "
        "identically in avalon-sim and avalon-demo; bad recordings are refused")
