# The tracer: scene types, shapes, camera, shading, antialiasing, images. Knows nothing of text.
# Triangles go through Embree 3 (Debian's libembree-dev): render/accel/embree_triangles.hpp.
# PNG files go through libpng directly (png_files.cpp), not OpenImageIO: see below.
find_package(PNG REQUIRED)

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
  shapes/teapot_patches.cpp
  shapes/teapot.cpp
  intersection.cpp
  accel/bvh_builder.cpp
  accel/object_bvh.cpp
  accel/embree_device.cpp
  accel/embree_bvh.cpp
  accel/embree_triangles.cpp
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
  image.cpp
  image_io.cpp
  image_files_oiio_loader.cpp
  image_files_pnm.cpp
  png_files.cpp
  image_compare.cpp
  image_error.cpp
)
target_include_directories(hillray_render PUBLIC ${HILLRAY_INCLUDE_ROOT})
target_link_libraries(hillray_render PUBLIC glm::glm Threads::Threads embree PRIVATE PNG::PNG ${CMAKE_DL_LIBS})

# OpenImageIO binds ~260 shared libraries at load time (0.3 s per process), so hillray_render
# does not link it: this module holds every OpenImageIO call and image_files_oiio_loader.cpp
# dlopens it when a format other than PNG or PPM is first written or read. Its build location
# is compiled in; an installed copy is looked for beside the executable.
add_library(hillray_oiio_images MODULE image_files_oiio.cpp)
target_include_directories(hillray_oiio_images PRIVATE ${HILLRAY_INCLUDE_ROOT})
target_link_libraries(hillray_oiio_images PRIVATE OpenImageIO::OpenImageIO)
set_target_properties(hillray_oiio_images PROPERTIES
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_compile_definitions(hillray_render PRIVATE
  HILLRAY_OIIO_MODULE_PATH="$<TARGET_FILE:hillray_oiio_images>")
# Whatever links hillray_render can load the module, so building it builds the module.
add_dependencies(hillray_render hillray_oiio_images)
