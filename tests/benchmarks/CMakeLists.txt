find_package(benchmark REQUIRED)
# avalon_add_benchmark(<name> <sources...>): a Google Benchmark program (run it from a Release build).
function(avalon_add_benchmark name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE avalon_test_support benchmark::benchmark_main)
  avalon_set_warnings(${name})
endfunction()

avalon_add_benchmark(avalon_core_benchmarks hydrodynamics_benchmark.cc)
