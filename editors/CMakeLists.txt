# Editor support for the scene language, generated from the grammar's tables (vim/, vscode/).
# hillray_editor_files writes the files into the build tree at every build that changes the
# tables; the committed copies beside this file are what users install without building, and
# tests/editors/editor_files_test.cpp checks they are the same. After changing a keyword:
#   cmake --build build --target update-editor-files
add_executable(hillray_editor_files generate_editor_files.cpp)
target_link_libraries(hillray_editor_files PRIVATE hillray_grammar hillray_interpreter)

set(HILLRAY_EDITOR_FILES
  vim/ftdetect/hillray.vim
  vim/syntax/hillray.vim
  vscode/package.json
  vscode/language-configuration.json
  vscode/syntaxes/hillray-sdl.tmLanguage.json
)
list(TRANSFORM HILLRAY_EDITOR_FILES PREPEND ${CMAKE_CURRENT_BINARY_DIR}/ OUTPUT_VARIABLE generated)
add_custom_command(
  OUTPUT ${generated}
  COMMAND hillray_editor_files ${CMAKE_CURRENT_BINARY_DIR}
  DEPENDS hillray_editor_files
  COMMENT "Generating the Vim and VS Code files from grammar/keyword_table.hpp"
  VERBATIM)
add_custom_target(hillray_editor_files_generated ALL DEPENDS ${generated})

set(copies)
foreach(file IN LISTS HILLRAY_EDITOR_FILES)
  list(APPEND copies COMMAND ${CMAKE_COMMAND} -E copy_if_different
       ${CMAKE_CURRENT_BINARY_DIR}/${file} ${CMAKE_CURRENT_SOURCE_DIR}/${file})
endforeach()
add_custom_target(update-editor-files ${copies}
  DEPENDS hillray_editor_files_generated
  COMMENT "Copying the generated editor files into editors/"
  VERBATIM)

install(DIRECTORY vim vscode DESTINATION ${CMAKE_INSTALL_DATADIR}/hillray/editors)
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DATADIR}/hillray/editors)
