// The fuzz targets (fuzz/) in the normal suite: every seed and every past finding
// (fuzz/regressions/) goes through the same code the fuzzers run, and must break no promise;
// the dictionaries hold the whole language; a fuzzed scene reads no file outside its scratch
// directory.

#include "fuzz/diagnostic_checks.hpp"
#include "fuzz/dictionaries.hpp"
#include "fuzz/fuzz_target.hpp"
#include "fuzz/scene_loading.hpp"
#include "fuzz/scratch_files.hpp"
#include "fuzz/seed_sources.hpp"
#include "grammar/curly_quotes.hpp"
#include "grammar/keyword_table.hpp"
#include "interpreter/expression_evaluator.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>

namespace hillray::fuzz {
namespace {

Bytes bytesOf(const std::string& text) {
  return Bytes(reinterpret_cast<const std::uint8_t*>(text.data()), text.size());
}

// The entries of a dictionary in libFuzzer's format, decoded.
std::set<std::string> entriesOf(const std::string& dictionary) {
  std::set<std::string> entries;
  std::istringstream lines(dictionary);
  std::string line;
  while (std::getline(lines, line)) {
    if (line.empty() || line[0] == '#') continue;
    EXPECT_TRUE(line.size() >= 2 && line.front() == '"' && line.back() == '"') << line;
    std::string word;
    for (std::size_t i = 1; i + 1 < line.size(); ++i) {
      if (line[i] != '\\') {
        word += line[i];
      } else if (line[i + 1] == 'x') {
        word += static_cast<char>(std::stoi(line.substr(i + 2, 2), nullptr, 16));
        i += 3;
      } else {
        word += line[++i];
      }
    }
    entries.insert(word);
  }
  return entries;
}

TEST(FuzzDictionary, TheSceneDictionaryHoldsEveryWordOfTheLanguage) {
  for (const Target target : {Target::sceneCheck, Target::sceneRender}) {
    const std::set<std::string> entries = entriesOf(dictionaryText(target));
    for (const ast::KeywordInfo& info : ast::allKeywords()) {
      EXPECT_TRUE(entries.count(std::string(info.spelling))) << info.spelling;
    }
    for (const ast::WordInfo& info : ast::wordTable) EXPECT_TRUE(entries.count(std::string(info.spelling))) << info.spelling;
    for (const ast::CameraFieldInfo& info : ast::cameraFieldTable) {
      EXPECT_TRUE(entries.count(std::string(info.spelling))) << info.spelling;
    }
    for (const std::string& function : builtinFunctionNames()) EXPECT_TRUE(entries.count(function + "(")) << function;
    for (const ScratchFile& file : scratchFiles()) {
      EXPECT_TRUE(entries.count("\"" + std::string(file.name) + "\"")) << file.name;
    }
    for (const char* word : {"pi", "{", "}", "&&", "!="}) EXPECT_TRUE(entries.count(word)) << word;
  }
}

TEST(FuzzDictionary, EveryEntryReadsBackAsItsWord) {
  for (const TargetInfo& target : targets()) {
    const std::vector<std::string> words = dictionaryWords(target.target);
    EXPECT_FALSE(words.empty()) << target.name;
    const std::set<std::string> entries = entriesOf(dictionaryText(target.target));
    EXPECT_EQ(entries, std::set<std::string>(words.begin(), words.end())) << target.name;
  }
  EXPECT_EQ(dictionaryEntry("a\"b\\c\n\x89"), "\"a\\\"b\\\\c\\x0A\\x89\"");
}

TEST(FuzzDictionary, TheBuildWritesEachTargetsDictionary) {
  for (const TargetInfo& target : targets()) {
    std::ifstream in(std::string(HILLRAY_FUZZ_DICTIONARIES) + "/" + std::string(target.name) + ".dict",
                     std::ios::binary);
    ASSERT_TRUE(in) << target.name;
    std::ostringstream text;
    text << in.rdbuf();
    EXPECT_EQ(text.str(), dictionaryText(target.target)) << target.name;
  }
}

TEST(FuzzTargets, EveryTargetHasOneNameAndOneRow) {
  std::set<std::string_view> names;
  for (const TargetInfo& target : targets()) {
    EXPECT_TRUE(names.insert(target.name).second) << target.name;
    EXPECT_EQ(findTarget(target.name), &target);
    EXPECT_GT(target.maxInputBytes, 0u);
  }
  EXPECT_EQ(findTarget("no_such_target"), nullptr);
}

// ---- seeds and past findings ------------------------------------------------------------------

class FuzzSeeds : public ::testing::TestWithParam<Target> {};

TEST_P(FuzzSeeds, GoThroughTheirTargetBreakingNoPromise) {
  const TargetInfo& target = targets()[static_cast<std::size_t>(GetParam())];
  const std::vector<SeedInput> seeds = seedInputs(GetParam(), HILLRAY_SOURCE_DIR, HILLRAY_SHARED_DIR);
  // Seeds from the repository alone (../shared may be absent): enough to start from.
  const std::map<Target, std::size_t> atLeast = {{Target::sceneCheck, 200}, {Target::sceneRender, 200},
                                                 {Target::hillMesh, 20},    {Target::objMesh, 20},
                                                 {Target::imageRead, 30}};
  EXPECT_GE(seeds.size(), atLeast.at(GetParam())) << target.name;
  std::set<std::string> names;
  for (const SeedInput& seed : seeds) {
    EXPECT_TRUE(names.insert(seed.name).second) << "two seeds are called " << seed.name;
    try {
      target.run(bytesOf(seed.bytes));
    } catch (const Finding& finding) {
      ADD_FAILURE() << target.name << " on seed " << seed.name << ": " << finding.what();
    }
  }
}

INSTANTIATE_TEST_SUITE_P(EveryTarget, FuzzSeeds,
                         ::testing::Values(Target::sceneCheck, Target::sceneRender, Target::hillMesh, Target::objMesh,
                                           Target::imageRead),
                         [](const ::testing::TestParamInfo<Target>& info) {
                           return std::string(targets()[static_cast<std::size_t>(info.param)].name);
                         });

TEST(FuzzSeeds, TestSourcesGiveTheTextsTheirHelpersAreCalledWith) {
  const std::string source =
      "  errorOf(\"sphere\\n\" \"cube \\\"x\\\"\\x41\", 1);\n"
      "  rerun(\"not this\");\n"
      "  run(variable);\n"
      "  const std::string t = \"v 0 0 0\\nf 1 2 3\";  // \"in a comment\"\n";
  EXPECT_EQ(testSourceInputs(source, {"errorOf", "run"}), (std::vector<std::string>{"sphere\ncube \"x\"A"}));
  EXPECT_EQ(testSourceInputs(source, {}),
            (std::vector<std::string>{"sphere\ncube \"x\"A", "not this", "v 0 0 0\nf 1 2 3"}));
}

// ---- the scratch directory --------------------------------------------------------------------

TEST(FuzzScratch, NamesThatCouldLeaveTheDirectoryAreRefused) {
  for (const char* name : {"inc.sdl", "tetra.3vn", "no such file", "a\\b", "..x", ""}) {
    EXPECT_TRUE(staysInScratchDirectory(name)) << name;
  }
  for (const char* name : {"/etc/passwd", "../inc.sdl", "sub/inc.sdl", ".", "..", "/"}) {
    EXPECT_FALSE(staysInScratchDirectory(name)) << name;
  }
}

TEST(FuzzScratch, AScenesFilesResolveInTheScratchDirectoryOnly) {
  const auto objects = [](const std::string& text) -> long {
    const std::optional<FuzzScene> scene = loadFuzzScene(bytesOf(text));
    return scene ? static_cast<long>(scene->evaluation.scene.objects.size()) : -1;
  };
  EXPECT_EQ(objects("include \"inc.sdl\""), 2);
  EXPECT_EQ(objects("include \"nested.sdl\" mesh tetra.3vn mesh tetra.obj makePixmap 1 pixmap.ppm"), 4);
  EXPECT_EQ(objects("include \"cycle.sdl\""), -1);  // an error, checked
  EXPECT_EQ(objects("include \"error.sdl\""), -1);
  EXPECT_EQ(objects("mesh bad.obj"), -1);
  EXPECT_EQ(objects("mesh trailing.3vn"), 1);  // and a warning located in the mesh file, checked
  // Not evaluated, wherever the statement is: the file is never looked for.
  for (const char* outside :
       {"include \"/etc/passwd\"", "mesh ../tetra.3vn", "makePixmap 1 /dev/zero",
        "def d { include \"/proc/self/mem\" } sphere", "repeat i from 1 to 0 { mesh /etc/hosts }",
        "if (0) { } else { include \"../../x\" }", "union { cube mesh /tmp/x.obj }"}) {
    EXPECT_EQ(objects(outside), -1) << outside;
  }
}

TEST(FuzzScratch, EveryScratchFileIsThere) {
  for (const ScratchFile& file : scratchFiles()) {
    std::ifstream in(scratchDirectory() / std::string(file.name), std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    EXPECT_EQ(text.str(), file.content) << file.name;
  }
}

// ---- the checks themselves --------------------------------------------------------------------

TEST(FuzzChecks, ADiagnosticMustBeLocatedShortAndPrintable) {
  SourceFile file{"f.sdl", "sphere\ncube x\n"};
  const auto findingFor = [&](std::uint32_t line, std::uint32_t column, std::string message) -> std::string {
    try {
      checkDiagnostic(Diagnostic{Severity::error, SourceLocation{&file, line, column}, std::move(message), {}}, "test");
    } catch (const Finding& finding) {
      return finding.what();
    }
    return "";
  };
  EXPECT_EQ(findingFor(2, 6, "unknown statement `x`"), "");
  EXPECT_EQ(findingFor(2, 7, "at the end of the line"), "");
  EXPECT_EQ(findingFor(3, 1, "at the end of the file"), "");
  EXPECT_NE(findingFor(2, 8, "past the end of the line"), "");
  EXPECT_NE(findingFor(4, 1, "past the end of the file"), "");
  EXPECT_NE(findingFor(0, 0, "unlocated"), "");
  EXPECT_NE(findingFor(1, 1, "a raw \x1b[2J escape"), "");
  EXPECT_NE(findingFor(1, 1, std::string(1000, 'x')), "");
}

// A note may name a curly quote as itself, as the parser's note on one does (found by
// scene_check with libFuzzer's seed 1: the check refused that note); no other byte past ASCII.
TEST(FuzzChecks, ANoteMayNameACurlyQuoteAndNothingElsePastAscii) {
  SourceFile file{"f.sdl", "repe\xE2\x80\x9D\n"};
  const auto findingFor = [&](std::string note) -> std::string {
    try {
      checkDiagnostic(Diagnostic{Severity::error, SourceLocation{&file, 1, 1}, "unknown statement `repe`", {std::move(note)}},
                      "test");
    } catch (const Finding& finding) {
      return finding.what();
    }
    return "";
  };
  EXPECT_EQ(findingFor(*curlyQuoteNote("\xE2\x80\x9D")), "");
  EXPECT_EQ(findingFor(*curlyQuoteNote("\xE2\x80\x98")), "");
  EXPECT_NE(findingFor("note: `\xE2\x80` is cut"), "");
  EXPECT_NE(findingFor("note: \xC3\xA9"), "");
  EXPECT_NE(findingFor("note: \x1b[2J"), "");
}

}  // namespace
}  // namespace hillray::fuzz
