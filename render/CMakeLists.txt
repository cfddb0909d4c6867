# The tracer: scene types, shapes, camera, shading, antialiasing; it renders into an Image
# (image/). Knows nothing of text.
add_library(hillray_render STATIC
  transform.cpp
  scene.cpp
  default_camera.cpp
  camera.cpp
  shapes/cube.cpp
  shapes/sphere.cpp
  shapes/convex_polyhedron.cpp
  shapes/platonic_solids.cpp
  shapes/tapered_cylinder.cpp
  shapes/square.cpp
  shapes/plane.cpp
  shapes/quartic.cpp
  shapes/torus.cpp
  shapes/triangle_mesh.cpp
  shapes/mesh_bvh.cpp
  shapes/teapot_patches.cpp
  shapes/teapot.cpp
  intersection.cpp
  scene_bvh.cpp
  csg.cpp
  whitted.cpp
  textures.cpp
  render_statistics.cpp
  antialiasing.cpp
  antialiasing/pov_method1.cpp
  antialiasing/pov_method2.cpp
  antialiasing/adaptive.cpp
  antialiasing/stochastic.cpp
  antialiasing/filtered.cpp
  renderer.cpp
)
target_include_directories(hillray_render PUBLIC ${HILLRAY_INCLUDE_ROOT})
target_link_libraries(hillray_render PUBLIC hillray_image glm::glm Threads::Threads)
