# libFuzzer targets (docs/reliability.md, "Fuzzing"). Configured only with AVALON_BUILD_FUZZERS,
# by clang: the top-level CMakeLists.txt then instruments every project source for coverage,
# AddressSanitizer and UndefinedBehaviorSanitizer (-fno-sanitize-recover), and these programs
# link libFuzzer's main. scripts/fuzz builds and runs them; seeds are in corpus/<target>/,
# inputs that once found a fault in regressions/<target>/.
set(_fuzz_link -fsanitize=fuzzer,address,undefined)

# avalon_add_fuzzer(<name> <source> <libs...>)
function(avalon_add_fuzzer name source)
  add_executable(${name} ${source})
  target_link_options(${name} PRIVATE ${_fuzz_link})
  target_link_libraries(${name} PRIVATE ${ARGN})
  avalon_set_warnings(${name})
endfunction()

avalon_add_fuzzer(fuzz_mesh fuzz_mesh.cc avalon::avalon)
target_include_directories(fuzz_mesh PRIVATE ${PROJECT_SOURCE_DIR}/plugin/src)  # off_scan.h
avalon_add_fuzzer(fuzz_vehicle_file fuzz_vehicle_file.cc avalon::avalon)
avalon_add_fuzzer(fuzz_scenario fuzz_scenario.cc avalon::docking)
target_compile_definitions(fuzz_scenario PRIVATE
  AVALON_FUZZ_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
avalon_add_fuzzer(fuzz_flight_recording fuzz_flight_recording.cc avalon::docking)
# The DIS decoder and listener: the target tests/dis has always had (its corpus is tests/dis/corpus).
avalon_add_fuzzer(fuzz_dis ${PROJECT_SOURCE_DIR}/tests/dis/fuzz_decoder.cc avalon::dis)
