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
  rank_scene.cpp
  view_command.cpp
  watch_command.cpp
  commands.cpp
  command_choice.cpp
  error_reporting.cpp
  diagnostics_json.cpp
  frames.cpp
  options_file.cpp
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
  accuracy/distributed_accuracy.cpp
  accuracy/summary.cpp
  accuracy/csv_writer.cpp
  accuracy/error_map_writer.cpp
  accuracy/markdown_writer.cpp
  accuracy/gnuplot_writer.cpp
)
target_include_directories(hillray_cli PUBLIC ${HILLRAY_INCLUDE_ROOT})
target_link_libraries(hillray_cli PUBLIC hillray_interpreter hillray_povray hillray_platform hillray_cluster)
# Pictures in the terminal (cli/terminal_pictures.cpp) are drawn by libchafa (found through
# pkg-config), which binds glib and pcre2 too at start-up: so hillray_cli does not link it. The
# module hillray_chafa holds every libchafa call (chafa_module.cpp), and terminal_pictures.cpp
# opens it the first time a picture is fitted or drawn (platform/module_loader.hpp), at the
# build location compiled in or, installed, in PREFIX/lib/hillray.
add_library(hillray_chafa MODULE chafa_module.cpp)
target_include_directories(hillray_chafa PRIVATE ${HILLRAY_INCLUDE_ROOT})
target_link_libraries(hillray_chafa PRIVATE PkgConfig::CHAFA)
set_target_properties(hillray_chafa PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
install(TARGETS hillray_chafa LIBRARY DESTINATION ${HILLRAY_MODULE_INSTALL_DIR})
set_source_files_properties(terminal_pictures.cpp PROPERTIES COMPILE_DEFINITIONS
  "HILLRAY_CHAFA_MODULE_PATH=\"$<TARGET_FILE:hillray_chafa>\";HILLRAY_MODULE_INSTALL_DIRECTORY=\"${HILLRAY_MODULE_FROM_BINDIR}\"")
# Whatever links hillray_cli can load the module, so building it builds the module.
add_dependencies(hillray_cli hillray_chafa)

# main.cpp, terminal_options.cpp and man_page.cpp are the only files that know CLI11.
add_executable(hillray main.cpp terminal_options.cpp man_page.cpp)
target_link_libraries(hillray PRIVATE hillray_cli CLI11::CLI11)
install(TARGETS hillray RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# libstdc++ and libgcc linked into the binary: binding libstdc++.so (its 4000-odd symbol
# relocations) was about 1 ms of every process's start-up, and once Embree, TBB, OpenImageIO,
# Open MPI and libchafa are opened only when needed, nothing else at start-up needs it
# (docs/performance.md, "Start-up"). The modules and Embree keep the shared libstdc++, loaded
# with them: only C types cross to them (module_loader.hpp), so the two copies never meet.
# Not in sanitizer or fuzz builds, whose runtimes expect the shared one.
if(NOT HILLRAY_SANITIZE AND NOT HILLRAY_FUZZ)
  target_link_options(hillray PRIVATE -static-libstdc++ -static-libgcc)
endif()

# The man page, by help2man from `hillray --help`, with two include files: hillray.h2m (the
# prose: DESCRIPTION, ENVIRONMENT, FILES, EXAMPLES, SEE ALSO) and the sections `hillray
# --man-sections` generates from the command line itself (SYNOPSIS, COMMANDS, OPTIONS, EXIT
# STATUS: man_page.hpp). Built with the binary and installed beside it. Without help2man
# (scripts/install-deps installs it) there is no man page; the rest builds and installs.
find_program(HELP2MAN help2man)
if(HELP2MAN)
  set(HILLRAY_MAN_SECTIONS ${CMAKE_CURRENT_BINARY_DIR}/hillray-sections.h2m)
  add_custom_command(
    OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/hillray.1
    COMMAND sh -c "\"$1\" --man-sections > \"$2\"" sh $<TARGET_FILE:hillray> ${HILLRAY_MAN_SECTIONS}
    COMMAND ${HELP2MAN} --no-info --help-option=--help --version-option=--version
            --name "ray tracer for F.S. Hill's SDL scene scripts"
            --include ${CMAKE_CURRENT_SOURCE_DIR}/hillray.h2m
            --include ${HILLRAY_MAN_SECTIONS}
            --output ${CMAKE_CURRENT_BINARY_DIR}/hillray.1 $<TARGET_FILE:hillray>
    DEPENDS hillray ${CMAKE_CURRENT_SOURCE_DIR}/hillray.h2m
    BYPRODUCTS ${HILLRAY_MAN_SECTIONS}
    COMMENT "Writing the man page hillray.1 (help2man)"
    VERBATIM)
  add_custom_target(hillray_man_page ALL DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/hillray.1)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/hillray.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
else()
  message(STATUS "help2man not found: no man page (scripts/install-deps installs help2man)")
endif()
