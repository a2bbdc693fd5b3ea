# avalon-sweep: a sweep of a scenario's fields on every local core or under MPI, its results in
# SQLite and CSV, and the envelope plot (scripts/sweep_envelope.py).
find_package(CLI11 REQUIRED)
find_package(SQLite3 REQUIRED)
set(MPI_CXX_SKIP_MPICXX ON)  # the C API from C++; not the deprecated C++ bindings
find_package(MPI COMPONENTS CXX)
find_package(tomlplusplus REQUIRED)

# The sweep file, the worker processes and the database, shared by the program and its tests.
add_library(avalon_sweep STATIC sweep_file.cc outcome.cc results_db.cc worker.cc)
target_include_directories(avalon_sweep PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(avalon_sweep PUBLIC avalon::docking tomlplusplus::tomlplusplus SQLite::SQLite3)
avalon_set_warnings(avalon_sweep)

add_executable(avalon-sweep sweep_main.cc)
target_link_libraries(avalon-sweep PRIVATE avalon_sweep CLI11::CLI11)
# The plot needs Debian's python3-matplotlib: prefer Debian's interpreter to one earlier on PATH.
find_program(AVALON_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(AVALON_PYTHON3 NAMES python3)
target_compile_definitions(avalon-sweep PRIVATE
  AVALON_SWEEP_PLOT_SCRIPT="${PROJECT_SOURCE_DIR}/scripts/sweep_envelope.py"
  AVALON_PYTHON3="${AVALON_PYTHON3}")
# MPI is optional: without it avalon-sweep runs on the local cores only (the CI installs it).
if(MPI_CXX_FOUND)
  target_sources(avalon-sweep PRIVATE mpi_driver.cc)
  target_link_libraries(avalon-sweep PRIVATE MPI::MPI_CXX)
  target_compile_definitions(avalon-sweep PRIVATE AVALON_SWEEP_MPI=1)
  find_program(AVALON_MPIEXEC NAMES mpirun mpiexec)
endif()
avalon_set_warnings(avalon-sweep)
install(TARGETS avalon-sweep RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
