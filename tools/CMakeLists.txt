# The asset generator: writes assets/meshes/*.off and features.toml (plain C++17 and Eigen; it
# does not use the avalon library). Regenerate with
#   avalon-make-assets ${PROJECT_SOURCE_DIR}/assets/meshes
add_executable(avalon-make-assets
  make_assets/main.cc
  make_assets/assets.cc
  make_assets/dsrv.cc
  make_assets/submarine.cc
  make_assets/scenery.cc
  make_assets/shapes.cc
  make_assets/asset_mesh.cc)
target_link_libraries(avalon-make-assets PRIVATE Eigen3::Eigen)
avalon_set_warnings(avalon-make-assets)

if(AVALON_BUILD_TESTS)
  # The committed meshes must be what the generator makes, closed and outward facing; and the
  # checks must be able to fail.
  add_test(NAME assets_are_up_to_date
           COMMAND avalon-make-assets --check ${PROJECT_SOURCE_DIR}/assets/meshes)
  add_test(NAME assets_are_watertight
           COMMAND avalon-make-assets --verify ${PROJECT_SOURCE_DIR}/assets/meshes)
  add_test(NAME asset_checks_reject_broken_meshes COMMAND avalon-make-assets --self-test)
endif()

# The soak (docs/reliability.md): not run in CI; an hour by default.
#   nice avalon-soak --seconds 3600 > soak.txt
find_package(CLI11 REQUIRED)
add_executable(avalon-soak soak/soak_main.cc)
target_link_libraries(avalon-soak PRIVATE avalon::docking CLI11::CLI11)
target_compile_definitions(avalon-soak PRIVATE AVALON_SOAK_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
avalon_set_warnings(avalon-soak)
