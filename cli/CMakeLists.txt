# The `hillray` command.
add_executable(hillray
  main.cpp
  progress_bar.cpp
  commands.cpp
  scene_loading.cpp
  accuracy_command.cpp
  scene_json.cpp
)
target_link_libraries(hillray PRIVATE hillray_interpreter hillray_povray hillray_platform CLI11::CLI11)
