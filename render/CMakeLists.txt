# The tracer: scene types, shapes, camera, shading, antialiasing; it renders into an Image
# (image/). Knows nothing of text.
# Triangles go through Embree 3 (Debian's libembree-dev): render/accel/embree_triangles.hpp.
add_library(hillray_render STATIC
  transform.cpp
  scene.cpp
  default_camera.cpp
  camera.cpp
  shapes/cube.cpp
  shapes/sphere.cpp
  shapes/convex_polyhedron.cpp
  shapes/half_space_intersection.cpp
  shapes/platonic_solids.cpp
  shapes/tapered_cylinder.cpp
  shapes/tapered_tube.cpp
  shapes/tapered_tube_walls.cpp
  shapes/square.cpp
  shapes/plane.cpp
  shapes/quartic.cpp
  shapes/torus.cpp
  shapes/triangle_mesh.cpp
  shapes/triangle_edge_filter.cpp
  shapes/extrusion.cpp
  shapes/teapot_patches.cpp
  shapes/teapot.cpp
  intersection.cpp
  accel/bvh_builder.cpp
  accel/object_bvh.cpp
  accel/ray_box.cpp
  accel/embree_library.cpp
  accel/embree_device.cpp
  accel/embree_bvh.cpp
  accel/embree_triangles.cpp
  accel/triangle_run_list.cpp
  csg.cpp
  whitted.cpp
  shading_lanes.cpp
  ray_tree_budget.cpp
  textures/solid_texture.cpp
  textures/texture_points.cpp
  textures/checkerboard.cpp
  textures/noise_lattice.cpp
  textures/noise.cpp
  textures/noise_lanes.cpp
  textures/turbulence.cpp
  textures/waves.cpp
  textures/noise_pattern_parameters.cpp
  textures/wood.cpp
  textures/marble.cpp
  textures/image_texture.cpp
  backdrop.cpp
  render_statistics.cpp
  antialiasing/antialiasing.cpp
  antialiasing/centre_sampling.cpp
  antialiasing/sample_patterns.cpp
  antialiasing/reconstruction_filter.cpp
  antialiasing/supersampling.cpp
  antialiasing/pov_method1.cpp
  antialiasing/pov_method2.cpp
  antialiasing/adaptive.cpp
  renderer.cpp
)
target_include_directories(hillray_render PUBLIC ${HILLRAY_INCLUDE_ROOT})
# GCC clears and copies small structs (a ShapeHit, the nearest hit so far, a SurfaceInteraction:
# 100-130 bytes, once or more per ray) with `rep stos` / `rep movs`, on which perf put 5 % of
# the held-out Whitted scene's samples; 16-byte moves up to 512 bytes instead, the library's
# memset/memcpy beyond. (The whole render's CPU time moved by less than the noise of a busy
# machine, a few per cent.) Memory operations only: no arithmetic, so no image changes.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(hillray_render PRIVATE
    -mmemset-strategy=vector_loop:512:noalign,libcall:-1:noalign
    -mmemcpy-strategy=vector_loop:512:noalign,libcall:-1:noalign)
endif()
target_link_libraries(hillray_render PUBLIC hillray_image glm::glm Threads::Threads PRIVATE ${CMAKE_DL_LIBS})
# Embree and TBB cost about 1 ms of CPU at every process's start-up, and only scenes with a
# triangle mesh use them: hillray_render takes Embree's headers but does not link it.
# accel/embree_library.cpp defines the Embree functions hillray calls, each forwarding to
# libembree3 opened by its soname the first time one is called. (A program that links `embree`
# before hillray_render, as the mesh benchmark does, takes the library's own definitions.)
target_include_directories(hillray_render SYSTEM PUBLIC $<TARGET_PROPERTY:embree,INTERFACE_INCLUDE_DIRECTORIES>)
set_source_files_properties(accel/embree_library.cpp PROPERTIES COMPILE_DEFINITIONS
  "HILLRAY_EMBREE_LIBRARY=\"$<TARGET_SONAME_FILE_NAME:embree>\"")
