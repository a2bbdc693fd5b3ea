# avalon-sweep: sweep files (unit tests) and the program run as a user runs it (process tests:
# workers, mpirun, a killed worker, a resumed sweep, the envelope plot).
find_package(SQLite3 REQUIRED)
avalon_add_test(avalon_sweep_file_tests SOURCES sweep_file_test.cc LIBS avalon_sweep)
avalon_add_test(avalon_sweep_run_tests SOURCES sweep_run_test.cc LIBS SQLite::SQLite3)
add_dependencies(avalon_sweep_run_tests avalon-sweep)
target_compile_definitions(avalon_sweep_run_tests PRIVATE
  AVALON_SWEEP_EXE="$<TARGET_FILE:avalon-sweep>" AVALON_PYTHON3="${AVALON_PYTHON3}")
if(AVALON_MPIEXEC)
  target_compile_definitions(avalon_sweep_run_tests PRIVATE AVALON_MPIRUN="${AVALON_MPIEXEC}")
endif()

# Throughput against the number of workers (runs/min): run it from a Release build on an idle
# machine.
avalon_add_benchmark(avalon_sweep_benchmark ${PROJECT_SOURCE_DIR}/tests/benchmarks/sweep_benchmark.cc)
if(TARGET avalon_sweep_benchmark)
  add_dependencies(avalon_sweep_benchmark avalon-sweep)
  target_compile_definitions(avalon_sweep_benchmark PRIVATE
    AVALON_SWEEP_EXE="$<TARGET_FILE:avalon-sweep>")
endif()
