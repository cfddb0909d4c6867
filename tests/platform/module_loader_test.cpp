// platform/module_loader.hpp: a module is opened from the first candidate path whose entry
// returns a table of the interface version asked for; a candidate refused (no table, another
// version) is closed again and named in the error; the module taken stays open.
#include "platform/module_loader.hpp"

#include "tests/platform/modules/test_module.hpp"

#include <dlfcn.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <stdexcept>
#include <string>

namespace hillray::platform {
namespace {

constexpr const char* kVariable = "HILLRAY_TEST_MODULE_PATH";

ModuleLocation testLocation(const char* entry = "hillray_test_module") {
  return {"the test library", "the module loader's tests use", kVariable, HILLRAY_TEST_MODULE_V1,
          "../lib/hillray", entry};
}

// Whether the process has the library at `path` loaded (RTLD_NOLOAD opens nothing new).
bool isLoaded(const char* path) {
  void* handle = ::dlopen(path, RTLD_NOW | RTLD_NOLOAD);
  if (!handle) return false;
  ::dlclose(handle);  // the reference RTLD_NOLOAD took
  return true;
}

// The message openModule throws for `location`, asking for interface version `abi`.
std::string refusal(const ModuleLocation& location, unsigned abi) {
  try {
    LazyModule<HillrayTestModule> module(location, abi);
    module.table();
  } catch (const std::runtime_error& error) {
    return error.what();
  }
  return "";
}

class ModuleLoaderTest : public ::testing::Test {
 protected:
  void TearDown() override { ::unsetenv(kVariable); }
};

TEST_F(ModuleLoaderTest, TheVariableNamesTheOnlyCandidate) {
  ::setenv(kVariable, HILLRAY_TEST_MODULE_V2, 1);
  const auto candidates = moduleCandidates(testLocation());
  ASSERT_EQ(candidates.size(), 1u);
  EXPECT_EQ(candidates.front(), HILLRAY_TEST_MODULE_V2);
}

TEST_F(ModuleLoaderTest, ACandidateOfAnotherInterfaceVersionIsRefusedAndClosedAgain) {
  ASSERT_FALSE(isLoaded(HILLRAY_TEST_MODULE_V2));
  ::setenv(kVariable, HILLRAY_TEST_MODULE_V2, 1);
  const std::string message = refusal(testLocation(), 1);
  EXPECT_NE(message.find("the test library, which the module loader's tests use, is not available"),
            std::string::npos)
      << message;
  EXPECT_NE(message.find(std::string(HILLRAY_TEST_MODULE_V2) + ": interface version 2, expected 1"),
            std::string::npos)
      << message;
  EXPECT_FALSE(isLoaded(HILLRAY_TEST_MODULE_V2));
}

TEST_F(ModuleLoaderTest, ACandidateWithoutTheEntryIsRefusedAndClosedAgain) {
  ASSERT_FALSE(isLoaded(HILLRAY_TEST_MODULE_V2));
  ::setenv(kVariable, HILLRAY_TEST_MODULE_V2, 1);
  const std::string message = refusal(testLocation("no_such_entry"), 2);
  EXPECT_NE(message.find(std::string(HILLRAY_TEST_MODULE_V2) + ": no no_such_entry table"),
            std::string::npos)
      << message;
  EXPECT_FALSE(isLoaded(HILLRAY_TEST_MODULE_V2));
}

TEST_F(ModuleLoaderTest, AMissingCandidateIsNamedWithWhyItCannotBeLoaded) {
  const std::string missing = std::string(HILLRAY_TEST_MODULE_V2) + ".missing";
  ::setenv(kVariable, missing.c_str(), 1);
  const std::string message = refusal(testLocation(), 2);
  EXPECT_NE(message.find(missing), std::string::npos) << message;
}

TEST_F(ModuleLoaderTest, TheModuleTakenStaysOpenAndItsTableWorks) {
  ::setenv(kVariable, HILLRAY_TEST_MODULE_V1, 1);
  LazyModule<HillrayTestModule> module(testLocation(), 1);
  EXPECT_FALSE(module.loaded());
  EXPECT_EQ(module.table().answer(), 42);
  EXPECT_TRUE(module.loaded());
  EXPECT_TRUE(isLoaded(HILLRAY_TEST_MODULE_V1));
}

TEST_F(ModuleLoaderTest, WithoutTheVariableTheBuiltModuleIsFoundAfterTheOtherPlaces) {
  const auto candidates = moduleCandidates(testLocation());
  ASSERT_FALSE(candidates.empty());
  EXPECT_EQ(candidates.back(), HILLRAY_TEST_MODULE_V1);
  LazyModule<HillrayTestModule> module(testLocation(), 1);
  EXPECT_EQ(module.table().answer(), 42);
}

}  // namespace
}  // namespace hillray::platform
