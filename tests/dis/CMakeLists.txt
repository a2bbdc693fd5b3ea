# Tests of the dis subsystem: unit tests, loopback network tests, robustness (corpus replay and
# fixed-seed mutations), interop with open-dis (node) and Wireshark (tshark), and a libFuzzer
# target when the compiler is clang.
add_library(avalon_dis_test_util STATIC dis_test_util.cc)
target_link_libraries(avalon_dis_test_util PUBLIC avalon_test_support avalon::dis)
avalon_set_warnings(avalon_dis_test_util)

avalon_add_test(avalon_dis_tests SOURCES
  dead_reckoning_test.cc
  entity_state_pdu_test.cc
  geodesy_test.cc
  network_test.cc
  player_ghost_test.cc
  robustness_test.cc
  LIBS avalon_dis_test_util)

# Interop peers. CI installs them with `apt-get install -y nodejs npm tshark`; open-dis comes from
# the npm registry into the build tree (never committed).
find_program(AVALON_NODE node)
find_program(AVALON_NPM npm)
find_program(AVALON_TSHARK tshark)
set(_open_dis_dir ${CMAKE_CURRENT_BINARY_DIR}/npm)
set(_open_dis_stamp ${_open_dis_dir}/node_modules/open-dis/package.json)
if(AVALON_NODE AND AVALON_NPM)
  add_custom_command(OUTPUT ${_open_dis_stamp}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${_open_dis_dir}
    COMMAND ${CMAKE_COMMAND} -DNPM=${AVALON_NPM} -DDIR=${_open_dis_dir}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/interop/npm_install.cmake
    COMMENT "npm install open-dis@1.3.6 (interop peer for the DIS tests)"
    VERBATIM)
  add_custom_target(avalon_dis_open_dis ALL DEPENDS ${_open_dis_stamp})
endif()

avalon_add_test(avalon_dis_interop_tests SOURCES interop_test.cc LIBS avalon_dis_test_util)
target_compile_definitions(avalon_dis_interop_tests PRIVATE
  AVALON_NODE_EXECUTABLE="$<$<BOOL:${AVALON_NODE}>:${AVALON_NODE}>"
  AVALON_TSHARK_EXECUTABLE="$<$<BOOL:${AVALON_TSHARK}>:${AVALON_TSHARK}>"
  AVALON_OPEN_DIS_MODULES="${_open_dis_dir}/node_modules")
if(TARGET avalon_dis_open_dis)
  add_dependencies(avalon_dis_interop_tests avalon_dis_open_dis)
endif()

# libFuzzer: the dis sources are compiled into the fuzzer so that they are instrumented.
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  get_target_property(_dis_sources avalon_dis SOURCES)
  get_target_property(_dis_dir avalon_dis SOURCE_DIR)
  list(TRANSFORM _dis_sources PREPEND ${_dis_dir}/)
  add_executable(dis_fuzz_decoder fuzz_decoder.cc ${_dis_sources})
  target_compile_options(dis_fuzz_decoder PRIVATE -fsanitize=fuzzer,address,undefined -g)
  target_link_options(dis_fuzz_decoder PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(dis_fuzz_decoder PRIVATE avalon::avalon ${GeographicLib_LIBRARIES})
  target_include_directories(dis_fuzz_decoder PRIVATE ${GeographicLib_INCLUDE_DIRS})
  avalon_set_warnings(dis_fuzz_decoder)
  # A short, deterministic run in ctest: every corpus file plus 20 000 mutations.
  # New inputs go to the first (scratch) directory, never into the committed corpus.
  set(_fuzz_scratch ${CMAKE_CURRENT_BINARY_DIR}/fuzz_corpus)
  file(MAKE_DIRECTORY ${_fuzz_scratch})
  add_test(NAME DisFuzz.DecoderSurvivesCorpusAndMutations
    COMMAND dis_fuzz_decoder -runs=20000 -seed=1278 ${_fuzz_scratch}
            ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
endif()

# Google Benchmark program (Release builds): codec, dead reckoning, Player check, listener frame.
avalon_add_benchmark(avalon_dis_benchmark ${CMAKE_CURRENT_SOURCE_DIR}/../benchmarks/dis_benchmark.cc)
if(TARGET avalon_dis_benchmark)
  target_link_libraries(avalon_dis_benchmark PRIVATE avalon::dis)
endif()

# The Player/Ghost loop on a vehicle simulated by the hydrodynamics action (tests/support world),
# and on the docking scenario's DSRV (avalon::docking's runner).
avalon_add_test(avalon_dis_vehicle_tests SOURCES simulated_vehicle_test.cc docking_run_test.cc
  LIBS avalon::dis avalon::docking)
