// A module for the module loader's tests (tests/platform/module_loader_test.cpp), built twice:
// with interface version 1 and with 2 (TEST_MODULE_ABI), each exporting `hillray_test_module`.

#include "tests/platform/modules/test_module.hpp"

namespace {
int answer() { return 42; }
const HillrayTestModule table{TEST_MODULE_ABI, &answer};
}  // namespace

extern "C" __attribute__((visibility("default"))) const HillrayTestModule* hillray_test_module() {
  return &table;
}
