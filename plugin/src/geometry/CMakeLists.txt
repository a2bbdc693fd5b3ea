# Sources of the geometry subsystem (target_sources into avalon): meshes, mass properties from
# geometry, exact partial submersion and Bullet collision shapes.
target_sources(avalon PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/collision_shapes.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/mass_properties.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/mesh_import_config.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/mesh_parts.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/mesh_hull.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/off_scan.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/triangle_mesh.cc)
