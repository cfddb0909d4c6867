# The `hillray` command: main.cpp parses the command line (CLI11) and calls the subcommands,
# which live in hillray_cli so the tests can call them and their parts too.
add_library(hillray_cli STATIC
  progress_bar.cpp
  terminal_pictures.cpp
  render_display.cpp
  image_region.cpp
  render_state.cpp
  render_job.cpp
  distributed_render.cpp
  view_command.cpp
  watch_command.cpp
  commands.cpp
  antialiasing_options.cpp
  scene_loading.cpp
  scene_json.cpp
  accuracy/accuracy_command.cpp
  accuracy/trials.cpp
  accuracy/measurement.cpp
  accuracy/summary.cpp
  accuracy/csv_writer.cpp
  accuracy/markdown_writer.cpp
  accuracy/gnuplot_writer.cpp
)
target_include_directories(hillray_cli PUBLIC ${HILLRAY_INCLUDE_ROOT})
target_link_libraries(hillray_cli PUBLIC hillray_interpreter hillray_povray hillray_platform hillray_cluster)
# Pictures in the terminal (cli/terminal_pictures.cpp): libchafa, found through pkg-config.
target_link_libraries(hillray_cli PRIVATE PkgConfig::CHAFA)

# main.cpp and terminal_options.cpp are the only files that know CLI11.
add_executable(hillray main.cpp terminal_options.cpp)
target_link_libraries(hillray PRIVATE hillray_cli CLI11::CLI11)
