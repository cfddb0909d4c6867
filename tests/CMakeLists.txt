# One GoogleTest binary; its folders mirror the source tree.
find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB_RECURSE HILLRAY_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(hillray_tests ${HILLRAY_TEST_SOURCES})
target_link_libraries(hillray_tests PRIVATE
  hillray_cli hillray_interpreter hillray_povray hillray_platform hillray_fuzz GTest::gtest
  GTest::gtest_main)
target_compile_definitions(hillray_tests PRIVATE
  HILLRAY_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  HILLRAY_SHARED_DIR="${CMAKE_SOURCE_DIR}/../shared"
  HILLRAY_BINARY="$<TARGET_FILE:hillray>"
  HILLRAY_FUZZ_DICTIONARIES="${HILLRAY_FUZZ_DICTIONARIES}"
  HILLRAY_BUILD_DIR="${CMAKE_BINARY_DIR}"
  HILLRAY_CMAKE_COMMAND="${CMAKE_COMMAND}"
  HILLRAY_HAS_MAN_PAGE=$<BOOL:${HELP2MAN}>)
add_dependencies(hillray_tests hillray fuzz_dictionaries hillray_editor_files_generated)
if(HELP2MAN)
  add_dependencies(hillray_tests hillray_man_page)
endif()
gtest_discover_tests(hillray_tests DISCOVERY_TIMEOUT 60)
