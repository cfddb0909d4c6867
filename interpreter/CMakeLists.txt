# Evaluates an AST into the scene graph that render/ defines.
add_library(hillray_interpreter STATIC
  interpreter.cpp
  expression_evaluator.cpp
  boolean_assembler.cpp
  file_search.cpp
  read_policy.cpp
  texture_warnings.cpp
  strip_file_reader.cpp
  mesh_files/text_chunks.cpp
  mesh_files/mesh_text.cpp
  mesh_files/hill_mesh_reader.cpp
  mesh_files/obj_mesh_reader.cpp
  mesh_files/mesh_library.cpp
)
target_include_directories(hillray_interpreter PUBLIC ${HILLRAY_INCLUDE_ROOT})
target_link_libraries(hillray_interpreter PUBLIC hillray_grammar hillray_render)
