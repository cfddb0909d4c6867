# Evaluates an AST into the scene graph that render/ defines.
add_library(hillray_interpreter STATIC
  interpreter.cpp
)
target_include_directories(hillray_interpreter PUBLIC ${HILLRAY_INCLUDE_ROOT})
target_link_libraries(hillray_interpreter PUBLIC hillray_grammar hillray_render)
