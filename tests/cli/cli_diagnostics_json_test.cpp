// `hillray check --diagnostics json`: the output parsed as JSON and checked against the schema
// of docs/diagnostics-json.md.
#include "tests/cli/cli_test_support.hpp"
#include "tests/support/json_value.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace hillray::cli_test {
namespace {

using testing_support::JsonValue;
using testing_support::parseJson;

class CliDiagnosticsJson : public CliTest {};

// Every diagnostic has exactly the schema's members, of the schema's types.
void expectSchema(const JsonValue& document) {
  ASSERT_TRUE(document.isObject());
  EXPECT_EQ(document["schema"].string(), "hillray-diagnostics/1");
  const JsonValue& list = document["diagnostics"];
  ASSERT_TRUE(list.isArray());
  int errors = 0, warnings = 0;
  for (const JsonValue& d : list.array()) {
    ASSERT_TRUE(d.isObject());
    std::set<std::string> keys;
    for (const auto& [key, value] : d.object()) keys.insert(key);
    EXPECT_EQ(keys, (std::set<std::string>{"severity", "file", "line", "column", "end", "message",
                                           "notes", "suggestion"}));
    const std::string severity = d["severity"].string();
    EXPECT_TRUE(severity == "error" || severity == "warning") << severity;
    (severity == "error" ? errors : warnings) += 1;
    EXPECT_TRUE(d["file"].isString() || d["file"].isNull());
    EXPECT_EQ(d["line"].isNull(), d["column"].isNull());
    EXPECT_EQ(d["line"].isNull(), d["end"].isNull());
    if (d["line"].isNumber()) {
      EXPECT_GE(d["line"].number(), 1);
      EXPECT_GE(d["column"].number(), 1);
      EXPECT_EQ(d["end"]["line"].number(), d["line"].number());
      EXPECT_GE(d["end"]["column"].number(), d["column"].number());
    }
    EXPECT_FALSE(d["message"].string().empty());
    for (const JsonValue& note : d["notes"].array()) {
      EXPECT_FALSE(note["message"].string().empty());
      EXPECT_EQ(note["message"].string().rfind("note:", 0), std::string::npos);
      if (note.has("file")) {
        EXPECT_TRUE(note["line"].isNumber());
        EXPECT_TRUE(note["column"].isNumber());
      }
    }
    EXPECT_TRUE(d["suggestion"].isString() || d["suggestion"].isNull());
  }
  EXPECT_EQ(document["errors"].number(), errors);
  EXPECT_EQ(document["warnings"].number(), warnings);
}

TEST_F(CliDiagnosticsJson, EveryErrorWithPositionsNotesAndSuggestion) {
  write("three.sdl", "light 1 2 3 1 1 1\ntranslate 1 2\ncube\n  teapto\nsphere 3\n");
  const CommandResult run = hillray("check three.sdl --diagnostics json");
  EXPECT_EQ(run.status, 1);
  EXPECT_EQ(run.err, "");  // the diagnostics are on stdout only
  const JsonValue document = parseJson(run.out);
  expectSchema(document);
  const JsonValue& list = document["diagnostics"];
  ASSERT_EQ(list.array().size(), 3u);
  EXPECT_EQ(list[0]["file"].string(), "three.sdl");
  EXPECT_EQ(list[0]["line"].number(), 3);
  EXPECT_EQ(list[0]["column"].number(), 1);
  EXPECT_EQ(list[0]["end"]["column"].number(), 5);  // past `cube`
  EXPECT_EQ(list[0]["message"].string(), "`translate` expects 3 numbers, found `cube`");
  EXPECT_EQ(list[0]["notes"][0]["message"].string(), "usage: translate dx dy dz");
  EXPECT_TRUE(list[0]["suggestion"].isNull());
  EXPECT_EQ(list[1]["line"].number(), 4);
  EXPECT_EQ(list[1]["column"].number(), 3);
  EXPECT_EQ(list[1]["end"]["column"].number(), 9);
  EXPECT_EQ(list[1]["suggestion"].string(), "teapot");
  EXPECT_EQ(list[2]["message"].string(), "unexpected number `3`, expected a statement");
}

TEST_F(CliDiagnosticsJson, TheUseChainIsLocatedNotes) {
  write("scene.sdl", "light 1 2 3 1 1 1\ndef leg {\n  pop\n}\nuse leg\n");
  const CommandResult run = hillray("check scene.sdl --diagnostics json");
  EXPECT_EQ(run.status, 1);
  const JsonValue document = parseJson(run.out);
  expectSchema(document);
  const JsonValue& error = document["diagnostics"][0];
  EXPECT_EQ(error["line"].number(), 3);
  const JsonValue& note = error["notes"].array().back();
  EXPECT_EQ(note["message"].string(), "in `use leg`");
  EXPECT_EQ(note["file"].string(), "scene.sdl");
  EXPECT_EQ(note["line"].number(), 5);
  EXPECT_EQ(note["column"].number(), 1);
}

TEST_F(CliDiagnosticsJson, WarningsAloneSucceedUnlessTheyAreErrors) {
  write("scene.sdl", "exponent 5\nsphere\n");  // a located warning, and no light
  const CommandResult run = hillray("check scene.sdl --diagnostics json");
  EXPECT_EQ(run.status, 0);
  const JsonValue document = parseJson(run.out);
  expectSchema(document);
  ASSERT_EQ(document["diagnostics"].array().size(), 2u);
  EXPECT_EQ(document["diagnostics"][0]["severity"].string(), "warning");
  EXPECT_EQ(document["diagnostics"][0]["line"].number(), 1);
  // The scene-wide warning names the file but no position.
  EXPECT_EQ(document["diagnostics"][1]["file"].string(), "scene.sdl");
  EXPECT_TRUE(document["diagnostics"][1]["line"].isNull());
  const CommandResult strict = hillray("check scene.sdl --diagnostics json --warnings-as-errors");
  EXPECT_EQ(strict.status, 1);
  const JsonValue strictDocument = parseJson(strict.out);
  expectSchema(strictDocument);
  EXPECT_EQ(strictDocument["errors"].number(), 2);
  // A clean scene: an empty list.
  write("clean.sdl", "light 1 2 3 1 1 1\nsphere\n");
  const CommandResult clean = hillray("check clean.sdl --diagnostics json");
  EXPECT_EQ(clean.status, 0);
  EXPECT_TRUE(parseJson(clean.out)["diagnostics"].array().empty());
  // Not with --json (both would be on stdout).
  EXPECT_EQ(hillray("check clean.sdl --diagnostics json --json").status, 2);
}

}  // namespace
}  // namespace hillray::cli_test
