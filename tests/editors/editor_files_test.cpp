// The editor files under editors/: what the build generates from the grammar's tables, with
// every keyword in them, valid JSON for VS Code, and (where Vim is installed) a syntax file Vim
// loads for *.sdl and that colours what it should.
#include "grammar/keyword_table.hpp"
#include "interpreter/expression_evaluator.hpp"
#include "tests/support/command_runner.hpp"
#include "tests/support/files.hpp"
#include "tests/support/json_value.hpp"
#include "tests/support/scratch_directory.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace hillray {
namespace {

namespace fs = std::filesystem;
using testing_support::parseJson;
using testing_support::readFile;

const char* const kEditorFiles[] = {
    "vim/ftdetect/hillray.vim", "vim/syntax/hillray.vim", "vscode/package.json",
    "vscode/language-configuration.json", "vscode/syntaxes/hillray-sdl.tmLanguage.json"};

fs::path committed(const std::string& file) { return fs::path(HILLRAY_SOURCE_DIR) / "editors" / file; }

// Every word the language has: statements, clause and camera words, functions, constants.
std::vector<std::string> allWords() {
  std::vector<std::string> words;
  for (const auto& info : ast::keywordTable) words.emplace_back(info.spelling);
  for (const auto& info : ast::wordTable) words.emplace_back(info.spelling);
  for (const auto& info : ast::cameraFieldTable) words.emplace_back(info.spelling);
  for (const std::string& name : builtinFunctionNames()) words.push_back(name);
  for (const std::string& name : builtinConstantNames()) words.push_back(name);
  return words;
}

TEST(EditorFiles, CommittedFilesAreTheGenerated) {
  for (const char* file : kEditorFiles) {
    const fs::path generated = fs::path(HILLRAY_BUILD_DIR) / "editors" / file;
    ASSERT_TRUE(fs::exists(generated)) << generated;
    EXPECT_EQ(readFile(committed(file)), readFile(generated))
        << file << " differs from the generated one: cmake --build build --target update-editor-files";
  }
}

TEST(EditorFiles, EveryKeywordIsInTheVimSyntax) {
  const std::string syntax = readFile(committed("vim/syntax/hillray.vim"));
  // The words of the `syn keyword` lines.
  std::vector<std::string> listed;
  std::istringstream lines(syntax);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("syn keyword ", 0) != 0) continue;
    std::istringstream words(line.substr(12));
    for (std::string word; words >> word;) listed.push_back(word);
  }
  for (const std::string& word : allWords()) {
    EXPECT_NE(std::find(listed.begin(), listed.end(), word), listed.end()) << word;
  }
}

TEST(EditorFiles, EveryKeywordIsInTheTextMateGrammar) {
  const auto grammar = parseJson(readFile(committed("vscode/syntaxes/hillray-sdl.tmLanguage.json")));
  EXPECT_EQ(grammar["scopeName"].string(), "source.hillray-sdl");
  // The alternatives of each word list, (?<!...)(?:a|b|c)(?!...).
  std::vector<std::string> listed;
  const std::regex list(R"(\(\?:([A-Za-z0-9_.|]+)\))");
  for (const auto& [name, rule] : grammar["repository"].object()) {
    if (!rule.has("match")) continue;
    const std::string match = rule["match"].string();
    for (std::sregex_iterator it(match.begin(), match.end(), list), end; it != end; ++it) {
      std::istringstream words((*it)[1].str());
      for (std::string word; std::getline(words, word, '|');) listed.push_back(word);
    }
  }
  for (const std::string& word : allWords()) {
    EXPECT_NE(std::find(listed.begin(), listed.end(), word), listed.end()) << word;
  }
  // Every include names a rule of the repository.
  const std::string text = readFile(committed("vscode/syntaxes/hillray-sdl.tmLanguage.json"));
  const std::regex include(R"re("include": "#([a-z-]+)")re");
  for (std::sregex_iterator it(text.begin(), text.end(), include), end; it != end; ++it) {
    EXPECT_TRUE(grammar["repository"].has((*it)[1].str())) << (*it)[1].str();
  }
}

TEST(EditorFiles, VsCodeLanguageConfigurationAndManifest) {
  const auto configuration = parseJson(readFile(committed("vscode/language-configuration.json")));
  EXPECT_EQ(configuration["comments"]["lineComment"].string(), "!");
  const auto& brackets = configuration["brackets"].array();
  ASSERT_EQ(brackets.size(), 2u);
  EXPECT_EQ(brackets[0][0].string(), "{");
  EXPECT_EQ(brackets[0][1].string(), "}");
  EXPECT_EQ(brackets[1][0].string(), "(");
  EXPECT_EQ(brackets[1][1].string(), ")");
  const auto manifest = parseJson(readFile(committed("vscode/package.json")));
  const auto& language = manifest["contributes"]["languages"][0];
  EXPECT_EQ(language["extensions"][0].string(), ".sdl");
  EXPECT_TRUE(fs::exists(committed("vscode") / language["configuration"].string()));
  EXPECT_TRUE(fs::exists(committed("vscode") / manifest["contributes"]["grammars"][0]["path"].string()));
  EXPECT_EQ(manifest["version"].string(), HILLRAY_VERSION);
}

TEST(EditorFiles, VimDetectsAndColoursAScene) {
  ASSERT_TRUE(testing_support::programInstalled("vim"))
      << "vim is not installed (scripts/install-deps installs it)";
  testing_support::ScratchDirectory directory("hillray-vim-test");
  std::ofstream(directory.path() / "scene.sdl")
      << "def leg {\n  cube ! a comment\n}\ntranslate (sqrt(2) != 1) 1 -2\nteapot\n";
  const fs::path report = directory.path() / "report.txt";
  // Vim without any user configuration, with editors/vim first on its runtime path.
  const std::string command =
      "cd '" + directory.path().string() + "' && vim -Nu NONE -i NONE -es "
      "-c 'set rtp^=" + (fs::path(HILLRAY_SOURCE_DIR) / "editors" / "vim").string() + "' "
      "-c 'filetype on' -c 'syntax on' -c 'e scene.sdl' -c 'redir! > report.txt' -c 'echo &filetype' "
      "-c 'for [l, c] in [[1, 1], [2, 3], [2, 10], [4, 12], [4, 20], [4, 26], [4, 28], [5, 1]] | "
      "echo synIDattr(synID(l, c, 1), \"name\") | endfor' -c 'redir END' -c 'qa!' </dev/null";
  ASSERT_EQ(std::system(command.c_str()), 0);
  std::istringstream lines(readFile(report));
  std::vector<std::string> words;
  for (std::string word; lines >> word;) words.push_back(word);
  EXPECT_EQ(words, (std::vector<std::string>{"hillray", "hillrayStructure", "hillrayShape",
                                             "hillrayComment", "hillrayFunction", "hillrayOperator",
                                             "hillrayNumber", "hillrayNumber", "hillrayShape"}));
}

}  // namespace
}  // namespace hillray
