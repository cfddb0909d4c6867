// The libFuzzer entry point of one fuzz target, compiled once per target with
// HILLRAY_FUZZ_TARGET naming it (fuzz/CMakeLists.txt); only the fuzz build (-DHILLRAY_FUZZ=ON,
// clang) links it. A Finding aborts, so that libFuzzer reports it and saves the input.

#include "fuzz/fuzz_target.hpp"
#include "fuzz/scratch_files.hpp"

#include <cstdio>
#include <cstdlib>

#ifndef HILLRAY_FUZZ_TARGET
#error "HILLRAY_FUZZ_TARGET names the target this fuzzer runs"
#endif

namespace {

const hillray::fuzz::TargetInfo& target() {
  static const hillray::fuzz::TargetInfo* const found = hillray::fuzz::findTarget(HILLRAY_FUZZ_TARGET);
  if (found == nullptr) {
    std::fprintf(stderr, "hillray fuzz: no target is called %s (fuzz/fuzz_targets.cpp)\n", HILLRAY_FUZZ_TARGET);
    std::abort();
  }
  return *found;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  target();
  hillray::fuzz::scratchDirectory();  // made once, before the first input
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    target().run(hillray::fuzz::Bytes(data, size));
  } catch (const hillray::fuzz::Finding& finding) {
    std::fprintf(stderr, "\nhillray fuzz finding in %s: %s\n", HILLRAY_FUZZ_TARGET, finding.what());
    std::abort();
  }
  return 0;
}
