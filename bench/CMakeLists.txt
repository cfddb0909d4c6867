# Benchmarks (Google Benchmark, Debian libbenchmark-dev). Not part of the test suite, and
# optional: without the package the rest of the project builds and bench/ is skipped.
find_package(benchmark QUIET)
if(NOT benchmark_FOUND)
  message(STATUS "Google Benchmark not found (Debian: libbenchmark-dev): the benchmarks in bench/ are not built")
  return()
endif()
message(STATUS "Google Benchmark ${benchmark_VERSION} found: building the benchmarks in bench/")

add_executable(mesh_load_bench mesh_load_bench.cpp)
target_link_libraries(mesh_load_bench PRIVATE hillray_interpreter benchmark::benchmark)

add_executable(scene_parse_bench scene_parse_bench.cpp)
target_link_libraries(scene_parse_bench PRIVATE hillray_interpreter benchmark::benchmark)

add_executable(antialiasing_bench antialiasing_bench.cpp)
target_link_libraries(antialiasing_bench PRIVATE hillray_interpreter hillray_render benchmark::benchmark)
target_compile_definitions(antialiasing_bench PRIVATE HILLRAY_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# hillray against raw Embree on the same rays (docs/tracing-speed.md); needs no Google Benchmark.
add_executable(mesh_render_bench mesh_render_bench.cpp)
# Raw Embree from the library itself, linked first: not through hillray's forwarding functions
# (render/accel/embree_library.cpp), which the linker then leaves out.
target_link_libraries(mesh_render_bench PRIVATE embree hillray_render)
