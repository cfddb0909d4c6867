# The scene language: source text, diagnostics, the PEGTL grammar and the AST it builds.
# Knows nothing of the interpreter or the tracer.
add_library(hillray_grammar STATIC
  source.cpp
  diagnostic.cpp
  ast.cpp
  number_conversion.cpp
  error_text.cpp
  did_you_mean.cpp
  curly_quotes.cpp
  recovery.cpp
  errors.cpp
  errors_expression.cpp
  parser.cpp
)
target_include_directories(hillray_grammar PUBLIC ${HILLRAY_INCLUDE_ROOT})
target_link_libraries(hillray_grammar PUBLIC taocpp::pegtl hillray_platform)
