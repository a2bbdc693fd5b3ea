# CMAKE_INSTALL_INCLUDEDIR and the other install folders, before any target reads them: read
# before this, $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}> would export no include folder.
include(GNUInstallDirs)

# avalon::avalon — the hydrodynamics library. Each subsystem folder under src/ adds its own sources
# with target_sources(), so the folder layout is the library's architecture.
add_library(avalon)
add_library(avalon::avalon ALIAS avalon)
avalon_set_warnings(avalon)
target_compile_features(avalon PUBLIC cxx_std_17)
target_include_directories(avalon PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(avalon PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(avalon
  PUBLIC avalon::bullet Eigen3::Eigen
  PRIVATE tomlplusplus::tomlplusplus assimp::assimp)
set_target_properties(avalon PROPERTIES POSITION_INDEPENDENT_CODE ON)

# Core: water, vehicle model, hydrodynamics action, vehicle files (the model, and the vehicle with
# its actuators).
target_sources(avalon PRIVATE
  src/added_mass.cc
  src/error.cc
  src/coefficients.cc
  src/effector.cc
  src/frames.cc
  src/hull.cc
  src/hydrodynamics_action.cc
  src/hydrodynamics_fleet.cc
  src/vehicle.cc
  src/vehicle_file.cc
  src/vehicle_geometry.cc
  src/vehicle_model.cc
  src/water.cc
  src/internal/compiled_model.cc
  src/internal/config_reader.cc)

# The substep's sources compute bit for bit what each other computes (plugin/src/internal/lanes.h):
# no fused multiply-add contraction, whatever the compiler's default. On x86-64 the fleet's
# four-lane substep is built a second time for AVX and chosen at run time.
set_source_files_properties(src/hydrodynamics_action.cc src/hydrodynamics_fleet.cc
  PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
# Pack4 values never cross a translation unit, so GCC's note on their ABI does not apply.
target_compile_options(avalon PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-psabi>)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  target_sources(avalon PRIVATE src/hydrodynamics_fleet_avx.cc)
  set_source_files_properties(src/hydrodynamics_fleet_avx.cc
    PROPERTIES COMPILE_OPTIONS "-mavx;-mno-fma;-ffp-contract=off")
  set_source_files_properties(src/hydrodynamics_fleet.cc src/hydrodynamics_fleet_avx.cc
    PROPERTIES COMPILE_DEFINITIONS AVALON_FLEET_AVX)
endif()

# Subsystems.
add_subdirectory(src/geometry)
add_subdirectory(src/actuators)
add_subdirectory(src/power)

# Docking (mating, submarine, autopilot, vehicle rig, manoeuvres) and scenarios are their own
# library on top of this one: avalon::docking.
add_subdirectory(src/docking)
add_subdirectory(src/scenario)

# DIS networking is its own library (it brings GeographicLib): avalon::dis.
add_subdirectory(src/dis)

include(CMakePackageConfigHelpers)
install(TARGETS avalon EXPORT avalonTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/avalon DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT avalonTargets NAMESPACE avalon:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/avalon)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/avalonConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/avalonConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/avalon)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/avalonConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES
  ${CMAKE_CURRENT_BINARY_DIR}/avalonConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/avalonConfigVersion.cmake
  ${PROJECT_SOURCE_DIR}/cmake/AvalonBullet.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/avalon)
