// What scripts/fuzz asks of the fuzz targets, from the same tables the tests use:
//   hillray_fuzz_tool list                            each target's name and -max_len, one a line
//   hillray_fuzz_tool dictionaries DIRECTORY          writes DIRECTORY/NAME.dict for each target
//   hillray_fuzz_tool seeds NAME SOURCE SHARED DIRECTORY
//                                                     writes target NAME's seeds (seed_sources.hpp),
//                                                     from the source tree SOURCE and, if it
//                                                     exists, the shared corpus SHARED
//   hillray_fuzz_tool run NAME FILE...                runs target NAME on each file, as the fuzzer
//                                                     would (no sanitizers in a normal build):
//                                                     "ok" or the broken promise, exit 1 if any
// The build runs `dictionaries` (fuzz/CMakeLists.txt).

#include "fuzz/dictionaries.hpp"
#include "fuzz/seed_sources.hpp"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <string_view>

namespace {

namespace fs = std::filesystem;
using namespace hillray::fuzz;

bool writeFile(const fs::path& path, std::string_view bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.close();
  if (!out) std::cerr << "hillray_fuzz_tool: cannot write " << path.string() << "\n";
  return static_cast<bool>(out);
}

int usage() {
  std::cerr << "usage: hillray_fuzz_tool list | dictionaries DIRECTORY | seeds NAME SOURCE SHARED DIRECTORY | "
               "run NAME FILE...\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string_view command = argc > 1 ? argv[1] : "";
  if (command == "list" && argc == 2) {
    for (const TargetInfo& target : targets()) std::cout << target.name << " " << target.maxInputBytes << "\n";
    return 0;
  }
  if (command == "dictionaries" && argc == 3) {
    const fs::path directory = argv[2];
    std::error_code error;
    fs::create_directories(directory, error);
    for (const TargetInfo& target : targets()) {
      if (!writeFile(directory / (std::string(target.name) + ".dict"), dictionaryText(target.target))) return 1;
    }
    return 0;
  }
  if (command == "seeds" && argc == 6) {
    const TargetInfo* target = findTarget(argv[2]);
    if (target == nullptr) {
      std::cerr << "hillray_fuzz_tool: no target is called " << argv[2] << "\n";
      return 2;
    }
    const fs::path directory = argv[5];
    std::error_code error;
    fs::create_directories(directory, error);
    for (const SeedInput& seed : seedInputs(target->target, argv[3], argv[4])) {
      if (!writeFile(directory / seed.name, seed.bytes)) return 1;
    }
    return 0;
  }
  if (command == "run" && argc >= 4) {
    const TargetInfo* target = findTarget(argv[2]);
    if (target == nullptr) {
      std::cerr << "hillray_fuzz_tool: no target is called " << argv[2] << "\n";
      return 2;
    }
    int status = 0;
    for (int i = 3; i < argc; ++i) {
      std::ifstream in(argv[i], std::ios::binary);
      const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      try {
        target->run(Bytes(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()));
        std::cout << argv[i] << ": ok\n";
      } catch (const Finding& finding) {
        std::cout << argv[i] << ": " << finding.what() << "\n";
        status = 1;
      }
    }
    return status;
  }
  return usage();
}
