# Images: linear-colour images and their 8- and 16-bit quantisation, image files (the format
# family image_file_formats.cpp lists), comparison and error measures. Knows nothing of scenes:
# the renderer writes into an Image, so render/ depends on image/, never the other way.
# PNG files go through libpng directly (image_files_png.cpp), not OpenImageIO: see below.
find_package(PNG REQUIRED)
# PNG files are compressed with libdeflate (Debian's libdeflate-dev), linked in from its static
# archive: its memory allocator is a setting of the whole library, which image_files_png.cpp
# sets for its own copy (a shared copy would be OpenImageIO's libtiff's too).
find_library(HILLRAY_LIBDEFLATE NAMES libdeflate.a REQUIRED)
find_path(HILLRAY_LIBDEFLATE_INCLUDE libdeflate.h REQUIRED)
# libpng and zlib (reading PNG files) are linked in from their static archives too: two shared
# objects fewer for every process to map and relocate (13 page faults of an empty scene's
# process; docs/performance.md, "What every render pays besides its trace, a second round").
# The binary exports none of their symbols, so OpenImageIO's module, where it is loaded, binds
# to the shared libraries as before.
find_library(HILLRAY_LIBPNG_STATIC NAMES libpng16.a REQUIRED)
find_library(HILLRAY_LIBZ_STATIC NAMES libz.a REQUIRED)

add_library(hillray_image STATIC
  image.cpp
  image_io.cpp
  quantised_frame.cpp
  image_file_formats.cpp
  image_files_png.cpp
  image_files_pnm.cpp
  image_files_bmp.cpp
  image_files_oiio_loader.cpp
  image_compare.cpp
  image_difference_maps.cpp
  image_error.cpp
  error_map.cpp
)
target_include_directories(hillray_image PUBLIC ${HILLRAY_INCLUDE_ROOT})
target_include_directories(hillray_image PRIVATE ${PNG_INCLUDE_DIRS} ${HILLRAY_LIBDEFLATE_INCLUDE})
target_compile_definitions(hillray_image PRIVATE ${PNG_DEFINITIONS})
target_link_libraries(hillray_image PUBLIC glm::glm hillray_platform PRIVATE ${HILLRAY_LIBPNG_STATIC} ${HILLRAY_LIBZ_STATIC} m ${HILLRAY_LIBDEFLATE})

# OpenImageIO binds ~260 shared libraries at load time (0.3 s per process), so hillray_image
# does not link it: this module holds every OpenImageIO call and image_files_oiio_loader.cpp
# dlopens it when a format other than PNG or PPM is first written or read. Its build location
# is compiled in; an installed copy is looked for relative to the executable (below).
add_library(hillray_oiio_images MODULE image_files_oiio.cpp)
target_include_directories(hillray_oiio_images PRIVATE ${HILLRAY_INCLUDE_ROOT})
target_link_libraries(hillray_oiio_images PRIVATE OpenImageIO::OpenImageIO)
set_target_properties(hillray_oiio_images PROPERTIES
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
# Installed, the module goes to PREFIX/lib/hillray (HILLRAY_MODULE_INSTALL_DIR, top-level
# CMakeLists.txt), the executable to PREFIX/bin: the loader looks for it there relative to the
# executable, so the tree can be moved.
target_compile_definitions(hillray_image PRIVATE
  HILLRAY_OIIO_MODULE_PATH="$<TARGET_FILE:hillray_oiio_images>"
  HILLRAY_OIIO_MODULE_INSTALL_DIRECTORY="${HILLRAY_MODULE_FROM_BINDIR}")
install(TARGETS hillray_oiio_images LIBRARY DESTINATION ${HILLRAY_MODULE_INSTALL_DIR})
# Whatever links hillray_image can load the module, so building it builds the module.
add_dependencies(hillray_image hillray_oiio_images)
