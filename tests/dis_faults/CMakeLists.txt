# Network faults between Player and Ghost (FaultyLink, simulated time) and hostile traffic
# (docs/dis.md, "Network faults"); the flood's frame-time cost in a benchmark.
avalon_add_test(avalon_dis_fault_tests SOURCES network_faults_test.cc LIBS avalon::dis)

avalon_add_benchmark(avalon_dis_flood_benchmark
  ${CMAKE_CURRENT_SOURCE_DIR}/../benchmarks/dis_flood_benchmark.cc)
if(TARGET avalon_dis_flood_benchmark)
  target_link_libraries(avalon_dis_flood_benchmark PRIVATE avalon::dis)
endif()
