# Wraps Debian's Bullet 3.24 in one imported target, avalon::bullet.
#
# Debian's BulletConfig.cmake gives include paths relative to the prefix and plain library names,
# so it cannot be used as a target directly. The single-precision libraries are libBullet*.so; the
# double-precision build ships the same libraries with a -float64 suffix, and every translation unit
# that includes a Bullet header must then define BT_USE_DOUBLE_PRECISION (PUBLIC, so users inherit it).
if(TARGET avalon::bullet)
  return()
endif()

if(AVALON_DOUBLE_PRECISION)
  set(_avalon_bullet_suffix "-float64")
else()
  set(_avalon_bullet_suffix "")
endif()

find_path(AVALON_BULLET_INCLUDE_DIR btBulletDynamicsCommon.h PATH_SUFFIXES bullet REQUIRED)
set(_avalon_bullet_libs)
foreach(_lib BulletDynamics BulletCollision LinearMath HACD)
  find_library(AVALON_BULLET_${_lib}${_avalon_bullet_suffix}
               NAMES ${_lib}${_avalon_bullet_suffix} REQUIRED)
  list(APPEND _avalon_bullet_libs ${AVALON_BULLET_${_lib}${_avalon_bullet_suffix}})
endforeach()

add_library(avalon::bullet INTERFACE IMPORTED)
set_target_properties(avalon::bullet PROPERTIES
  INTERFACE_INCLUDE_DIRECTORIES "${AVALON_BULLET_INCLUDE_DIR}"
  INTERFACE_LINK_LIBRARIES "${_avalon_bullet_libs}")
if(AVALON_DOUBLE_PRECISION)
  set_property(TARGET avalon::bullet PROPERTY INTERFACE_COMPILE_DEFINITIONS BT_USE_DOUBLE_PRECISION)
endif()
