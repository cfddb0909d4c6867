# The tracer: scene types, shapes, camera, shading, antialiasing, images. Knows nothing of text.
add_library(hillray_render STATIC
  transform.cpp
  scene.cpp
  default_camera.cpp
  camera.cpp
  shapes/cube.cpp
  shapes/sphere.cpp
  intersection.cpp
  whitted.cpp
  antialiasing.cpp
  renderer.cpp
  image.cpp
  image_io.cpp
  image_compare.cpp
)
target_include_directories(hillray_render PUBLIC ${HILLRAY_INCLUDE_ROOT})
target_link_libraries(hillray_render PUBLIC glm::glm Threads::Threads PRIVATE OpenImageIO::OpenImageIO)
