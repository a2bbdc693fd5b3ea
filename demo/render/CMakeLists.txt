# avalon_render: OpenGL 3.3 renderer with OSMesa (offscreen) and GLFW (window) backends, the Dear
# ImGui instruments, the operator controls, video/PNG output and the headless progress bar.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(GLFW3 REQUIRED IMPORTED_TARGET glfw3)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)

add_library(avalon_render STATIC
  camera.cc
  collision_overlay.cc
  controls.cc
  docking_scene.cc
  gl_api.cc
  image_io.cc
  instruments.cc
  internal/gl_program.cc
  internal/imgui_gl3.cc
  mesh.cc
  offscreen.cc
  overlay.cc
  progress_bar.cc
  renderer.cc
  scene.cc
  skirt_camera.cc
  video_writer.cc
  window.cc)
add_library(avalon::render ALIAS avalon_render)
avalon_set_warnings(avalon_render)
# Headers are included as "render/<name>.h".
target_include_directories(avalon_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(avalon_render
  PUBLIC avalon::docking Eigen3::Eigen PkgConfig::IMGUI
  PRIVATE avalon_demo_output assimp::assimp PkgConfig::OSMESA PkgConfig::GLFW3 PkgConfig::STB)

# Renders the docking scene from assets/meshes/ in every view, to PNGs, for a visual check.
add_executable(avalon-render-preview preview_main.cc)
target_link_libraries(avalon-render-preview PRIVATE avalon_render)
target_compile_definitions(avalon-render-preview PRIVATE
  AVALON_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
avalon_set_warnings(avalon-render-preview)
