#pragma once
// Where each fuzz target's seeds come from: inputs of the right kind that the project already
// has, so that fuzzing starts from real scenes, meshes and images rather than from nothing.
//
//   scene targets  examples/*.sdl, tests/golden/**/*.sdl, the scene texts the grammar and
//                  interpreter tests pass to their helpers (testSourceInputs), fuzz/seeds/scene/
//   hill_mesh      the texts of the mesh-file tests, fuzz/seeds/hill_mesh/
//   obj_mesh       tests/golden/**/*.obj, the texts of the mesh-file tests, fuzz/seeds/obj_mesh/
//   image_read     tests/golden/**/*.png, docs/*.png, fuzz/seeds/image_read/
//
// and for every target its past findings, fuzz/regressions/NAME/. When the corpus of Hill's
// real-world files is beside the project (../shared/corpus/hill: scenes/, data/ and meshes/)
// its files are seeds too; it is never required.

#include "fuzz/fuzz_target.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace hillray::fuzz {

struct SeedInput {
  std::string name;  // unique within the target's seeds, usable as a file name
  std::string bytes;
};

// Every seed of `target`, files and extracted texts, in a fixed order. `sharedDirectory` may
// not exist.
std::vector<SeedInput> seedInputs(Target target, const std::filesystem::path& sourceDirectory,
                                  const std::filesystem::path& sharedDirectory);

// The string-literal arguments of calls to `helpers` in a C++ source (adjacent literals joined,
// escapes decoded): `errorOf("sphere\ncube")` gives "sphere\ncube".
std::vector<std::string> testSourceInputs(const std::string& cppSource, const std::vector<std::string>& helpers);

}  // namespace hillray::fuzz
