# The fuzz targets (fuzz_target.hpp) are a library every build compiles, so they keep building
# and the tests (tests/fuzz/) can feed them their seeds and past findings. With -DHILLRAY_FUZZ=ON
# (clang only; scripts/fuzz) each target also becomes a libFuzzer binary, fuzz_NAME.
add_library(hillray_fuzz STATIC
  fuzz_targets.cpp
  scratch_files.cpp
  diagnostic_checks.cpp
  scene_loading.cpp
  scene_targets.cpp
  mesh_targets.cpp
  image_target.cpp
  dictionaries.cpp
  seed_sources.cpp
)
target_include_directories(hillray_fuzz PUBLIC ${HILLRAY_INCLUDE_ROOT})
target_link_libraries(hillray_fuzz PUBLIC hillray_cli hillray_interpreter hillray_povray hillray_image
  hillray_platform)

# The rows of the target table (fuzz_targets.cpp); scripts/fuzz fails if a row has no fuzzer.
set(HILLRAY_FUZZ_TARGETS scene_check scene_render hill_mesh obj_mesh image_read)

# What scripts/fuzz asks (the targets, their seeds); it also writes every target's dictionary
# at build time, from the grammar's tables.
add_executable(hillray_fuzz_tool fuzz_tool.cpp)
target_link_libraries(hillray_fuzz_tool PRIVATE hillray_fuzz)
set(dictionaries ${CMAKE_CURRENT_BINARY_DIR}/dictionaries)
set(HILLRAY_FUZZ_DICTIONARIES ${dictionaries} PARENT_SCOPE)
set(dictionary_files)
foreach(target ${HILLRAY_FUZZ_TARGETS})
  list(APPEND dictionary_files ${dictionaries}/${target}.dict)
endforeach()
add_custom_command(OUTPUT ${dictionary_files}
  COMMAND hillray_fuzz_tool dictionaries ${dictionaries}
  DEPENDS hillray_fuzz_tool
  COMMENT "Writing the fuzz dictionaries")
add_custom_target(fuzz_dictionaries ALL DEPENDS ${dictionary_files})

if(HILLRAY_FUZZ)
  foreach(target ${HILLRAY_FUZZ_TARGETS})
    add_executable(fuzz_${target} libfuzzer_entry.cpp)
    target_compile_definitions(fuzz_${target} PRIVATE HILLRAY_FUZZ_TARGET="${target}")
    target_link_libraries(fuzz_${target} PRIVATE hillray_fuzz)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    add_dependencies(fuzz_${target} fuzz_dictionaries)
  endforeach()
endif()
