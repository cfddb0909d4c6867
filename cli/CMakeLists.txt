# The `hillray` command: main.cpp parses the command line (CLI11) and calls the subcommands,
# which live in hillray_cli so the tests can call them and their parts too.
add_library(hillray_cli STATIC
  progress_bar.cpp
  commands.cpp
  antialiasing_options.cpp
  scene_loading.cpp
  scene_json.cpp
  accuracy/accuracy_command.cpp
  accuracy/trials.cpp
  accuracy/dials.cpp
  accuracy/scene_variants.cpp
  accuracy/pilot.cpp
  accuracy/target_render.cpp
  accuracy/measurement.cpp
  accuracy/summary.cpp
  accuracy/csv_writer.cpp
  accuracy/error_map_writer.cpp
  accuracy/markdown_writer.cpp
  accuracy/gnuplot_writer.cpp
)
target_include_directories(hillray_cli PUBLIC ${HILLRAY_INCLUDE_ROOT})
target_link_libraries(hillray_cli PUBLIC hillray_interpreter hillray_povray hillray_platform)

add_executable(hillray main.cpp)
target_link_libraries(hillray PRIVATE hillray_cli CLI11::CLI11)
