// The `hillray` command as a user runs it: exit status, messages, and files written or not.
#include "tests/cli/cli_test_support.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <utility>

namespace {

namespace fs = std::filesystem;
using hillray::cli_test::CliTest;
using hillray::cli_test::CommandResult;
using hillray::cli_test::readFile;
using hillray::cli_test::povrayInstalled;
using hillray::cli_test::tinyScene;

TEST_F(CliTest, SyntaxErrorIsLocatedQuotedAndFatal) {
  write("bad.sdl", "light 1 2 3 1 1 1\n  translate 1 2\ncube\n");
  const CommandResult run = hillray("render bad.sdl -o out.png");
  EXPECT_NE(run.status, 0);
  EXPECT_NE(run.err.find("bad.sdl:3:1: error: `translate` expects 3 numbers, found `cube`\n"
                         "cube\n^\n"),
            std::string::npos)
      << run.err;
  EXPECT_FALSE(fs::exists(directory_ / "out.png"));
}

TEST_F(CliTest, UnknownStatementIsLocated) {
  write("bad.sdl", "cube\n   teapot2\n");
  const CommandResult run = hillray("check bad.sdl");
  EXPECT_NE(run.status, 0);
  EXPECT_NE(run.err.find("bad.sdl:2:4: error: unknown statement `teapot2`\n   teapot2\n   ^\n"),
            std::string::npos)
      << run.err;
}

TEST_F(CliTest, BadInputNeverOverwritesAnExistingImage) {
  write("bad.sdl", "push cube pop pop\n");
  write("out.png", "precious");
  const CommandResult run = hillray("render bad.sdl -o out.png");
  EXPECT_NE(run.status, 0);
  EXPECT_NE(run.err.find("bad.sdl:1:15: error: `pop` without a matching `push`"), std::string::npos);
  EXPECT_EQ(readFile(directory_ / "out.png"), "precious");
}

TEST_F(CliTest, UnknownImageFormatFailsBeforeRendering) {
  write("scene.sdl", tinyScene);
  const CommandResult run = hillray("render scene.sdl -o out.xyz");
  EXPECT_EQ(run.status, 2);  // a usage error
  EXPECT_NE(run.err.find("unknown image file extension '.xyz'"), std::string::npos) << run.err;
  EXPECT_FALSE(fs::exists(directory_ / "out.xyz"));
}

TEST_F(CliTest, RenderWritesTheImageOfTheRequestedSize) {
  write("scene.sdl", tinyScene);
  const CommandResult run = hillray("render scene.sdl -o out.png --width 40 --height 30 --aa grid --samples 2");
  ASSERT_EQ(run.status, 0) << run.err;
  const std::string png = readFile(directory_ / "out.png");
  ASSERT_GT(png.size(), 24u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  // IHDR: width and height as big-endian 32-bit numbers at bytes 16 and 20.
  auto be32 = [&](size_t at) {
    return (static_cast<unsigned char>(png[at]) << 24) | (static_cast<unsigned char>(png[at + 1]) << 16) |
           (static_cast<unsigned char>(png[at + 2]) << 8) | static_cast<unsigned char>(png[at + 3]);
  };
  EXPECT_EQ(be32(16), 40);
  EXPECT_EQ(be32(20), 30);
  for (const auto& entry : fs::directory_iterator(directory_)) {
    EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos)
        << "temporary left behind: " << entry.path();
  }
}

// --aa and its options are bound into the render's settings: each one given reaches the image.
TEST_F(CliTest, AntialiasingOptionsReachTheRenderer) {
  write("scene.sdl", tinyScene);
  const std::string size = " --width 24 --height 16";
  const std::string jitter = "render scene.sdl" + size + " --aa jitter";
  for (const auto& [file, options] :
       {std::pair<std::string, std::string>{"tent.png", " --samples 2 --seed 5 --filter tent"},
        {"tent-again.png", " --filter tent --seed 5 --samples 2"},
        {"tent-seed6.png", " --samples 2 --seed 6 --filter tent"},
        {"box.png", " --samples 2 --seed 5"},
        {"box-given.png", " --samples 2 --seed 5 --filter box:0.5"},
        {"box-3.png", " --samples 3 --seed 5"}}) {
    const CommandResult run = hillray(jitter + options + " -o " + file);
    ASSERT_EQ(run.status, 0) << options << ": " << run.err;
  }
  const std::string tent = readFile(directory_ / "tent.png");
  EXPECT_EQ(readFile(directory_ / "tent-again.png"), tent);
  EXPECT_NE(readFile(directory_ / "tent-seed6.png"), tent);
  EXPECT_NE(readFile(directory_ / "box.png"), tent);
  EXPECT_EQ(readFile(directory_ / "box-given.png"), readFile(directory_ / "box.png"));
  EXPECT_NE(readFile(directory_ / "box-3.png"), readFile(directory_ / "box.png"));

  const CommandResult refused = hillray("render scene.sdl" + size + " --aa pov1 --filter tent -o x.png");
  EXPECT_EQ(refused.status, 2);
  EXPECT_NE(refused.err.find("--filter does not apply to --aa pov1 (it applies to grid, jitter, random)"),
            std::string::npos)
      << refused.err;
  const CommandResult unknown = hillray("render scene.sdl --aa bogus -o x.png");
  EXPECT_NE(unknown.status, 0);
  EXPECT_NE(unknown.err.find("{none,grid,jitter,random,pov1,pov2,adaptive}"), std::string::npos)
      << unknown.err;
  const CommandResult badFilter = hillray("render scene.sdl --filter tent:0 -o x.png");
  EXPECT_NE(badFilter.status, 0);
  EXPECT_NE(badFilter.err.find("--filter: filter radius in 'tent:0' must be a number in (0, 16]"),
            std::string::npos)
      << badFilter.err;
  EXPECT_FALSE(fs::exists(directory_ / "x.png"));
}

TEST_F(CliTest, SixteenBitPngWithAlphaAndStatistics) {
  write("scene.sdl", tinyScene);
  const CommandResult run =
      hillray("render scene.sdl -o out.png --width 20 --height 10 --bit-depth 16 --alpha --stats");
  ASSERT_EQ(run.status, 0) << run.err;
  const std::string png = readFile(directory_ / "out.png");
  ASSERT_GT(png.size(), 26u);
  EXPECT_EQ(static_cast<int>(png[24]), 16);  // IHDR bit depth
  EXPECT_EQ(static_cast<int>(png[25]), 6);   // IHDR colour type: RGB + alpha
  EXPECT_NE(run.err.find("shadow"), std::string::npos) << run.err;  // the statistics block
  const CommandResult bad = hillray("render scene.sdl -o out.ppm --alpha");
  EXPECT_NE(bad.status, 0);
}

TEST_F(CliTest, CheckPrintsObjectAndLightCounts) {
  write("scene.sdl", tinyScene);
  const CommandResult run = hillray("check scene.sdl");
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.out.find("\nobjects: 2\n"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("  cube: 1\n"), std::string::npos);
  EXPECT_NE(run.out.find("  sphere: 1\n"), std::string::npos);
  EXPECT_NE(run.out.find("\nlights: 1\n"), std::string::npos);
}

TEST_F(CliTest, WarningsAreLocatedButNotFatal) {
  write("scene.sdl", "exponent 5\nsphere\n");
  const CommandResult run = hillray("check scene.sdl");
  EXPECT_EQ(run.status, 0);
  EXPECT_NE(run.err.find("scene.sdl:1:1: warning: `exponent`"), std::string::npos) << run.err;
}

TEST_F(CliTest, ExportPovWritesAPovRayScene) {
  write("scene.sdl", tinyScene);
  const CommandResult run = hillray("export-pov scene.sdl -o scene.pov");
  ASSERT_EQ(run.status, 0) << run.err;
  const std::string pov = readFile(directory_ / "scene.pov");
  EXPECT_NE(pov.find("#version 3.7;"), std::string::npos);
  EXPECT_NE(pov.find("box"), std::string::npos);
  EXPECT_NE(pov.find("sphere"), std::string::npos);
  EXPECT_NE(pov.find("light_source"), std::string::npos);
}

TEST_F(CliTest, CompareAgreesWithPovRay) {
  if (!povrayInstalled()) GTEST_SKIP() << "povray is not installed (scripts/install-deps installs it)";
  write("scene.sdl", tinyScene);
  const CommandResult run = hillray("compare scene.sdl --width 80 --height 60 --diff d.png");
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.out.find("exact match: "), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("max difference: "), std::string::npos);
  EXPECT_NE(run.out.find("RMSE: "), std::string::npos);
  EXPECT_NE(run.out.find("PSNR: "), std::string::npos);
  EXPECT_TRUE(fs::exists(directory_ / "d.png"));
  const size_t at = run.out.find("exact match: ") + 13;
  EXPECT_GE(std::stod(run.out.substr(at)), 99.9) << run.out;
}

TEST_F(CliTest, CheckJsonPrintsTheSceneGraph) {
  write("scene.sdl", std::string(tinyScene) + "union { cube translate 0 1 0 sphere }\n");
  const CommandResult run = hillray("check scene.sdl --json");
  ASSERT_EQ(run.status, 0) << run.err;
  for (const char* piece :
       {"\"schema\": \"hillray-scene/1\"", "\"framing\": \"scene\"", "\"kind\": \"union\"",
        "\"operands\": [", "\"worldFromObject\": [[1, 0, 0, -1.5], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]",
        "\"source\": {\"file\": \"scene.sdl\", \"line\": 3, \"column\": 25}",
        "\"lights\": [{\"position\": [4, 5, 6], \"color\": [1, 1, 1]}]", "\"union\": 1"}) {
    EXPECT_NE(run.out.find(piece), std::string::npos) << piece << "\n" << run.out;
  }
  int depth = 0;
  for (const char c : run.out) {
    depth += (c == '{' || c == '[') - (c == '}' || c == ']');
    ASSERT_GE(depth, 0);
  }
  EXPECT_EQ(depth, 0);
}

TEST_F(CliTest, MeshesAreFoundThroughIncludeDirectories) {
  write("meshes/tri.3vn", "3 1 1\n0 0 0  1 0 0  0 1 0\n0 0 1\n3 0 1 2 0 0 0\n");
  write("scene.sdl", "mesh tri.3vn\n");
  const CommandResult missing = hillray("check scene.sdl");
  EXPECT_NE(missing.status, 0);
  EXPECT_NE(missing.err.find("scene.sdl:1:6: error: mesh file `tri.3vn` not found"), std::string::npos)
      << missing.err;
  const CommandResult found = hillray("check scene.sdl -I meshes");
  EXPECT_EQ(found.status, 0) << found.err;
  EXPECT_NE(found.out.find("  mesh: 1\n"), std::string::npos) << found.out;
}

TEST_F(CliTest, VersionAndHelp) {
  EXPECT_EQ(hillray("--version").status, 0);
  const CommandResult help = hillray("--help");
  EXPECT_EQ(help.status, 0);
  for (const char* command : {"render", "check", "export-pov", "compare"}) {
    EXPECT_NE(help.out.find(command), std::string::npos) << command;
  }
}

}  // namespace
