cmake_minimum_required(VERSION 3.25)
project(hillray VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# Every dependency comes from a Debian 12 package (scripts/install-deps); nothing is downloaded.
find_package(pegtl 3.2 REQUIRED)
find_package(glm REQUIRED)
find_package(OpenImageIO REQUIRED)
find_package(CLI11 REQUIRED)
find_package(embree 3 REQUIRED)  # libembree-dev 3.13: the triangle engine (render/accel/)
find_package(Threads REQUIRED)
# libchafa draws pictures in the terminal; Debian 12's chafa.pc requires glib-2.0, whose
# headers come from libglib2.0-dev (which libchafa-dev does not pull in).
find_package(PkgConfig REQUIRED)
pkg_check_modules(CHAFA REQUIRED IMPORTED_TARGET chafa)
# MPI (Open MPI: libopenmpi-dev) spreads one render over many processes and machines
# (cluster/, docs/cluster.md). Optional: HILLRAY_MPI=AUTO (the default) uses it when CMake finds
# it, ON requires it, OFF builds without it; without it `render` under mpirun is refused with
# a message, and everything else is the same.
set(HILLRAY_MPI AUTO CACHE STRING "MPI for distributed renders: AUTO, ON or OFF")
set_property(CACHE HILLRAY_MPI PROPERTY STRINGS AUTO ON OFF)
# hillray calls MPI's C functions from C++ (MPI_CXX_SKIP_MPICXX: not the deprecated C++ API).
set(MPI_CXX_SKIP_MPICXX ON)
if(HILLRAY_MPI STREQUAL "ON")
  find_package(MPI REQUIRED COMPONENTS CXX)
elseif(HILLRAY_MPI STREQUAL "AUTO")
  find_package(MPI COMPONENTS CXX)
endif()
if(MPI_CXX_FOUND)
  set(HILLRAY_HAVE_MPI ON)
  message(STATUS "hillray: distributed renders over MPI ${MPI_CXX_VERSION} (HILLRAY_MPI=${HILLRAY_MPI})")
else()
  set(HILLRAY_HAVE_MPI OFF)
  message(STATUS "hillray: built without MPI (HILLRAY_MPI=${HILLRAY_MPI}); `render` under mpirun is refused")
endif()

add_compile_options(-Wall -Wextra -Wpedantic)
# Closed families (ShapeKind, the antialiasing methods, ...) are switched on without `default:`;
# a member a switch forgets is then a build error, not a warning.
add_compile_options(-Werror=switch)
# No fused multiply-adds the source does not spell out. The plain x86-64 target has none, but
# a function compiled for AVX-512 or FMA (the lanes of the cube, the shading and the noise,
# chosen at run time: render/cpu_features.hpp) would otherwise have a * b + c contracted,
# ISO C++ mode or not (GCC 12; clang contracts within an expression), and give other bits than
# the scalar code it must equal: the noise reproduces POV-Ray's rounding, and every fast path
# is tested bit for bit against its scalar form. An explicit std::fma or _mm*_fmadd_* stays.
add_compile_options(-ffp-contract=off)
# GCC 12 reports std::string appends inlined at -O2 as overlapping memcpy (a false positive,
# GCC bug 105329); it says nothing about our code.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict)
endif()

# Sanitizers over the whole build, tests included (docs/fuzzing.md; scripts/build-fuzz builds build-fuzz/
# with -DHILLRAY_SANITIZE=address,undefined). Any report stops the program: UB fails a test.
# HILLRAY_FUZZ (clang only, scripts/fuzz) adds libFuzzer's coverage instrumentation and builds
# the fuzzers of fuzz/.
set(HILLRAY_SANITIZE "" CACHE STRING "Sanitizers to build with (-fsanitize=...), e.g. address,undefined")
option(HILLRAY_FUZZ "Build the libFuzzer fuzzers of fuzz/ (clang)" OFF)
if(HILLRAY_SANITIZE)
  add_compile_options(-fsanitize=${HILLRAY_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${HILLRAY_SANITIZE})
endif()
if(HILLRAY_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "HILLRAY_FUZZ needs clang (CMAKE_CXX_COMPILER=clang++-14)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
# Where `cmake --install build --prefix PREFIX` (or scripts/install PREFIX) puts things:
# PREFIX/bin/hillray, PREFIX/lib/hillray/ (the modules: OpenImageIO, MPI, libchafa),
# PREFIX/share/man/man1, PREFIX/share/doc/hillray, PREFIX/share/hillray/editors.
include(GNUInstallDirs)
# hillray's modules (platform/module_loader.hpp), libraries opened with dlopen when first
# needed, are looked for in this directory relative to the executable's, so an installed tree
# can be moved.
set(HILLRAY_MODULE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/hillray)
file(RELATIVE_PATH HILLRAY_MODULE_FROM_BINDIR ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBDIR}/hillray)

# The source tree root is the include root: #include "render/scene.hpp".
set(HILLRAY_INCLUDE_ROOT ${CMAKE_CURRENT_SOURCE_DIR})
add_compile_definitions(HILLRAY_VERSION="${PROJECT_VERSION}")

add_subdirectory(grammar)
add_subdirectory(platform)
add_subdirectory(image)
add_subdirectory(render)
add_subdirectory(cluster)
add_subdirectory(interpreter)
add_subdirectory(povray)
add_subdirectory(cli)
add_subdirectory(fuzz)
add_subdirectory(editors)
add_subdirectory(bench)

install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY examples/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/examples)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
