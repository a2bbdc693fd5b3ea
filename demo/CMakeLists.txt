# The renderer (avalon_render), the headless scenario runner (avalon-sim) and the docking demo
# (avalon-demo). The demo depends on the library, never the other way round.
add_subdirectory(output)
add_subdirectory(render)
add_subdirectory(plots)
add_subdirectory(sim)
add_subdirectory(manoeuvre)
add_subdirectory(app)
add_subdirectory(dis_tool)
add_subdirectory(sweep)

# Outputs that never lie: a full disk, an unwritable folder, a disk that fills mid-run, a video
# ffmpeg cannot finish (demo/output/output_safety_test.sh says what each checks).
if(AVALON_BUILD_TESTS)
  foreach(mode full-disk unwritable file-limit video-fails complete)
    add_test(NAME OutputSafety.${mode}
      COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/output/output_safety_test.sh ${mode}
              $<TARGET_FILE:avalon-sim> $<TARGET_FILE:avalon-demo>
              ${PROJECT_SOURCE_DIR}/assets/scenarios/aligned_approach.toml
              ${CMAKE_CURRENT_BINARY_DIR}/output_safety_${mode})
    set_tests_properties(OutputSafety.${mode} PROPERTIES TIMEOUT 300
      SKIP_REGULAR_EXPRESSION "SKIPPED:")
  endforeach()
endif()

# Determinism across front ends: avalon-sim and the headless demo write identical telemetry.
if(AVALON_BUILD_TESTS)
  foreach(scenario aligned_approach cross_current)
    add_test(NAME Determinism.SimAndHeadlessDemoWriteIdenticalTelemetry.${scenario}
      COMMAND ${CMAKE_COMMAND} -DSIM=$<TARGET_FILE:avalon-sim> -DDEMO=$<TARGET_FILE:avalon-demo>
              -DSCENARIO=${PROJECT_SOURCE_DIR}/assets/scenarios/${scenario}.toml
              -DOUT=${CMAKE_CURRENT_BINARY_DIR}/determinism_${scenario}
              -P ${CMAKE_CURRENT_SOURCE_DIR}/determinism_test.cmake)
    set_tests_properties(Determinism.SimAndHeadlessDemoWriteIdenticalTelemetry.${scenario}
      PROPERTIES TIMEOUT 600)
  endforeach()
  # The flight recorder: a scripted hand flight replays identically in both front ends.
  add_test(NAME Determinism.RecordedHandFlightReplaysIdenticallyInSimAndHeadlessDemo
    COMMAND ${CMAKE_COMMAND} -DFLY=$<TARGET_FILE:avalon-scripted-flight>
            -DSIM=$<TARGET_FILE:avalon-sim> -DDEMO=$<TARGET_FILE:avalon-demo>
            -DOUT=${CMAKE_CURRENT_BINARY_DIR}/replay
            -P ${CMAKE_CURRENT_SOURCE_DIR}/replay_test.cmake)
  set_tests_properties(Determinism.RecordedHandFlightReplaysIdenticallyInSimAndHeadlessDemo
    PROPERTIES TIMEOUT 600)
endif()
