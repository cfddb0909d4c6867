# One GoogleTest binary; its folders mirror the source tree.
find_package(GTest REQUIRED)
include(GoogleTest)

# What the tests share (tests/support): running a command and capturing what it writes,
# files, scratch directories, a pseudo-terminal, example shapes, a JSON reader.
file(GLOB HILLRAY_TEST_SUPPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_library(hillray_test_support STATIC ${HILLRAY_TEST_SUPPORT_SOURCES})
target_link_libraries(hillray_test_support PUBLIC hillray_interpreter hillray_platform GTest::gtest)
target_compile_definitions(hillray_test_support PRIVATE HILLRAY_BINARY="$<TARGET_FILE:hillray>")

file(GLOB_RECURSE HILLRAY_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER HILLRAY_TEST_SOURCES EXCLUDE REGEX "/tests/support/[^/]+\\.cpp$")
list(FILTER HILLRAY_TEST_SOURCES EXCLUDE REGEX "/tests/platform/modules/")
add_executable(hillray_tests ${HILLRAY_TEST_SOURCES})
target_link_libraries(hillray_tests PRIVATE
  hillray_test_support hillray_cli hillray_interpreter hillray_povray hillray_platform hillray_fuzz
  GTest::gtest GTest::gtest_main)
target_compile_definitions(hillray_tests PRIVATE
  HILLRAY_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  HILLRAY_SHARED_DIR="${CMAKE_SOURCE_DIR}/../shared"
  HILLRAY_BINARY="$<TARGET_FILE:hillray>"
  HILLRAY_FUZZ_DICTIONARIES="${HILLRAY_FUZZ_DICTIONARIES}"
  HILLRAY_BUILD_DIR="${CMAKE_BINARY_DIR}"
  HILLRAY_CMAKE_COMMAND="${CMAKE_COMMAND}"
  HILLRAY_HAS_MAN_PAGE=$<BOOL:${HELP2MAN}>)
add_dependencies(hillray_tests hillray fuzz_dictionaries hillray_editor_files_generated)

# Two builds of one small module for the module loader's tests: interface versions 1 and 2.
foreach(abi 1 2)
  add_library(hillray_test_module_v${abi} MODULE platform/modules/test_module.cpp)
  target_compile_definitions(hillray_test_module_v${abi} PRIVATE TEST_MODULE_ABI=${abi})
  target_include_directories(hillray_test_module_v${abi} PRIVATE ${HILLRAY_INCLUDE_ROOT})
  set_target_properties(hillray_test_module_v${abi} PROPERTIES CXX_VISIBILITY_PRESET hidden)
  add_dependencies(hillray_tests hillray_test_module_v${abi})
endforeach()
target_compile_definitions(hillray_tests PRIVATE
  HILLRAY_TEST_MODULE_V1="$<TARGET_FILE:hillray_test_module_v1>"
  HILLRAY_TEST_MODULE_V2="$<TARGET_FILE:hillray_test_module_v2>")
if(HELP2MAN)
  add_dependencies(hillray_tests hillray_man_page)
endif()
gtest_discover_tests(hillray_tests DISCOVERY_TIMEOUT 60)
