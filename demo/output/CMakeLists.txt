# avalon_demo_output: outputs written under a temporary name and renamed when complete, shared by
# avalon-sim, avalon-demo and the video writer.
add_library(avalon_demo_output STATIC safe_output.cc)
# Headers are included as "output/<name>.h".
target_include_directories(avalon_demo_output PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_features(avalon_demo_output PUBLIC cxx_std_17)
avalon_set_warnings(avalon_demo_output)
