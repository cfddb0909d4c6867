#pragma once
// The fuzz targets: functions from arbitrary bytes to hillray's code, each checking what the
// project promises about bad input (only a located SourceError, or the reader's documented
// error, may come out; a diagnostic is short and printable; readers agree with themselves
// however their input is cut; renders are finite). They live in a library that the normal
// build compiles and the tests call (tests/fuzz/: every seed and every past finding is fed
// through them), and that the libFuzzer entry point (libfuzzer_entry.cpp) calls in the fuzz
// build (docs/fuzzing.md).
//
// A target never reads or writes a file outside its scratch directory (scratch_files.hpp).

#include <cstddef>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>

namespace hillray::fuzz {

using Bytes = std::span<const std::uint8_t>;

// A broken promise found by a target. The libFuzzer entry point prints it and aborts, so that
// libFuzzer saves the input; the tests fail with it.
class Finding : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

[[noreturn]] void fail(const std::string& what);

// The targets, a closed list: fuzz/CMakeLists.txt builds one fuzzer per row, scripts/fuzz
// runs them, tests/fuzz/ feeds them their seeds and regressions.
enum class Target { sceneCheck, sceneRender, hillMesh, objMesh, imageRead };

struct TargetInfo {
  Target target;
  std::string_view name;  // the fuzzer's name (fuzz_NAME) and its corpus folders (seeds/NAME)
  void (*run)(Bytes input);
  // Inputs longer than this are not worth the time (scripts/fuzz passes it as -max_len).
  std::size_t maxInputBytes;
  std::string_view summary;
};

std::span<const TargetInfo> targets();
const TargetInfo* findTarget(std::string_view name);

// The targets themselves (scene_targets.cpp, mesh_targets.cpp, image_target.cpp).
void runSceneCheck(Bytes input);   // parse, evaluate, and what check, check --json, export-pov print
void runSceneRender(Bytes input);  // parse, evaluate, and a tiny render on one thread
void runHillMesh(Bytes input);     // Hill's mesh reader, whole and in chunks; the mesh built and hit
void runObjMesh(Bytes input);      // the OBJ reader, likewise
void runImageRead(Bytes input);    // every image format image/ recognises by content itself

}  // namespace hillray::fuzz
