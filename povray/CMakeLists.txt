# POV-Ray 3.7 as the reference: export a scene graph as a .pov file and run povray on it.
add_library(hillray_povray STATIC
  pov_format.cpp
  pov_material.cpp
  pov_image_map.cpp
  pov_backdrop.cpp
  pov_shapes.cpp
  pov_export.cpp
  povray_runner.cpp
  povray_antialiasing.cpp
)
target_include_directories(hillray_povray PUBLIC ${HILLRAY_INCLUDE_ROOT})
target_link_libraries(hillray_povray PUBLIC hillray_render PRIVATE hillray_platform)
