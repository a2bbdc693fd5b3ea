# Smoke test of avalon-demo, run by ctest as
#   cmake -DDEMO=<exe> -DOUT=<dir> -DMODE=headless|window|badinput -P demo_smoke.cmake
# headless/window: runs a 3 s piece of the aligned docking scenario and checks what it wrote: the
# frames and plots (headless), the telemetry CSV and the summary, which must say that the scenario was the
# aligned approach, that 3 s were simulated, that the DSRV is still free (it starts well astern of
# and above the seat) and so the scenario failed (its criterion is SEALED within 140 s), with exit
# status 1. The window's flight recording replays headless to its telemetry, byte for byte.
# badinput: a NaN flag and a malformed scenario file are refused with exit status 2.
if(NOT DEMO OR NOT OUT OR NOT MODE)
  message(FATAL_ERROR "usage: cmake -DDEMO=<avalon-demo> -DOUT=<dir> -DMODE=headless|window|badinput -P ${CMAKE_SCRIPT_MODE_FILE}")
endif()
file(REMOVE_RECURSE "${OUT}")
file(MAKE_DIRECTORY "${OUT}")

if(MODE STREQUAL "badinput")
  # A non-finite flag and a malformed scenario file: exit status 2 and a message naming the problem.
  execute_process(COMMAND "${DEMO}" --headless --fps nan --output-dir "${OUT}"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 60)
  string(FIND "${out}${err}" "not a finite number: nan" at)
  if(rc EQUAL 0 OR at LESS 0)
    message(FATAL_ERROR "--fps nan: exit status ${rc}, output:\n${out}${err}")
  endif()
  file(WRITE "${OUT}/bad.toml" "name = \"bad\"\nduration = -5.0\n")
  execute_process(COMMAND "${DEMO}" --headless --scenario "${OUT}/bad.toml" --output-dir "${OUT}"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 60)
  string(FIND "${err}" "bad.toml" names_file)
  string(FIND "${err}" "duration" names_field)
  if(NOT rc EQUAL 2 OR names_file LESS 0 OR names_field LESS 0)
    message(FATAL_ERROR "malformed scenario: exit status ${rc}, stderr:\n${err}")
  endif()
  message("avalon-demo rejects bad input:\n${err}")
  return()
endif()

set(common --duration 3 --width 160 --height 96 --output-dir "${OUT}" --quiet)
if(MODE STREQUAL "headless")
  set(command "${DEMO}" --headless ${common} --fps 10 --time-lapse 1 --frames-dir "${OUT}/frames"
      --snapshot 1.5 --plots)
elseif(MODE STREQUAL "window")
  find_program(XVFB_RUN xvfb-run)
  if(NOT XVFB_RUN)
    message("SKIPPED: xvfb-run is not installed (Debian package xvfb), so no display for the window")
    return()
  endif()
  set(command "${XVFB_RUN}" -a -s "-screen 0 640x480x24" "${DEMO}" --window --exit-at-end
      --time-scale 8 ${common})
else()
  message(FATAL_ERROR "MODE must be headless, window or badinput, not '${MODE}'")
endif()

execute_process(COMMAND ${command} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err
                TIMEOUT 240)
if(NOT rc EQUAL 1)
  message(FATAL_ERROR "expected exit status 1 (criteria not met in 3 s), got '${rc}'\nstdout:\n${out}\nstderr:\n${err}")
endif()

function(require_file path)
  if(NOT EXISTS "${path}")
    message(FATAL_ERROR "missing output ${path}\nstderr:\n${err}")
  endif()
endfunction()

require_file("${OUT}/summary.txt")
require_file("${OUT}/telemetry.csv")
file(READ "${OUT}/summary.txt" summary)
foreach(expected "scenario: aligned approach" "outcome: FAIL" "simulated: 3.00 s"
                 "final phase: FREE")
  string(FIND "${summary}" "${expected}" at)
  if(at LESS 0)
    message(FATAL_ERROR "summary.txt does not mention '${expected}':\n${summary}")
  endif()
endforeach()
file(STRINGS "${OUT}/telemetry.csv" rows)
list(LENGTH rows row_count)
list(GET rows 0 header)
# One row every 0.1 s from t = 0 to 3 s, plus the header.
if(NOT header MATCHES "^time_s,phase,guidance,stage,north_m,east_m,depth_m,roll_deg,pitch_deg," OR row_count LESS 31)
  message(FATAL_ERROR "telemetry.csv: header '${header}', ${row_count} lines (want >= 31)")
endif()
list(GET rows -1 last_row)
string(REGEX MATCH "^[^,]+" last_time "${last_row}")
if(last_time LESS 2.9)
  message(FATAL_ERROR "telemetry.csv ends at t = ${last_time} s, not 3 s")
endif()

if(MODE STREQUAL "window")
  # Only the window path reports where it wrote on exit this way.
  string(FIND "${err}" "avalon-demo: telemetry" at)
  if(at LESS 0)
    message(FATAL_ERROR "the window run did not report its outputs:\n${err}")
  endif()
  # The flight recorder: the window's recording replays headless to the window's telemetry.
  require_file("${OUT}/flight_recording.txt")
  execute_process(COMMAND "${DEMO}" --headless --no-video --quiet
                          --replay "${OUT}/flight_recording.txt" --output-dir "${OUT}/replay"
                  RESULT_VARIABLE replay_rc ERROR_VARIABLE replay_err TIMEOUT 240)
  if(NOT replay_rc EQUAL 1)
    message(FATAL_ERROR "--replay of the window's recording: exit status ${replay_rc}\n${replay_err}")
  endif()
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files "${OUT}/telemetry.csv"
                          "${OUT}/replay/telemetry.csv" RESULT_VARIABLE replay_differs)
  if(replay_differs)
    message(FATAL_ERROR "the replay of the window's flight recording wrote other telemetry")
  endif()
endif()
if(MODE STREQUAL "headless")
  # 10 fps for 3 s of simulated time without time-lapse: frames at t = 0, 0.1, ..., 3.0.
  require_file("${OUT}/frames/frame_00000.png")
  require_file("${OUT}/frames/frame_00030.png")
  if(EXISTS "${OUT}/frames/frame_00031.png")
    message(FATAL_ERROR "more frames than 3 s at 10 fps")
  endif()
  require_file("${OUT}/snapshot_0001.5s.png")
  # --plots: the three panels' PNGs (their contents are checked by demo/plots/plot_run_test.py).
  foreach(plot motion actuators mating)
    require_file("${OUT}/plots/${plot}.png")
    file(SIZE "${OUT}/plots/${plot}.png" plot_size)
    if(plot_size LESS 10000)
      message(FATAL_ERROR "plots/${plot}.png is only ${plot_size} bytes")
    endif()
  endforeach()
  file(SIZE "${OUT}/frames/frame_00030.png" png_size)
  if(png_size LESS 1000)
    message(FATAL_ERROR "frame_00030.png is only ${png_size} bytes")
  endif()
endif()
message("avalon-demo ${MODE} smoke test passed:\n${summary}")
