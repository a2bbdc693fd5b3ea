# Plots of a run (--plots in avalon-sim and avalon-demo): plot_run.py draws the telemetry CSV with
# matplotlib; avalon_plots runs it.
include(GNUInstallDirs)
add_library(avalon_plots STATIC plots.cc)
target_include_directories(avalon_plots PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(avalon_plots PRIVATE
  AVALON_PLOT_SCRIPT_SOURCE="${CMAKE_CURRENT_SOURCE_DIR}/plot_run.py"
  AVALON_PLOT_SCRIPT_INSTALLED="${CMAKE_INSTALL_FULL_DATADIR}/avalon/plot_run.py")
avalon_set_warnings(avalon_plots)
install(PROGRAMS plot_run.py DESTINATION ${CMAKE_INSTALL_DATADIR}/avalon)

if(AVALON_BUILD_TESTS)
  # Debian's interpreter, which has python3-matplotlib (a pyenv python3 on PATH would not).
  find_program(AVALON_SYSTEM_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
  if(AVALON_SYSTEM_PYTHON3)
    add_test(NAME Plots.AvalonSimWritesPanelsWithTheSummarysPhases
      COMMAND ${AVALON_SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/plot_run_test.py
        $<TARGET_FILE:avalon-sim> ${PROJECT_SOURCE_DIR}/assets/scenarios/aligned_approach.toml
        ${CMAKE_CURRENT_BINARY_DIR}/plot_test)
    set_tests_properties(Plots.AvalonSimWritesPanelsWithTheSummarysPhases PROPERTIES TIMEOUT 300)
  endif()
endif()
