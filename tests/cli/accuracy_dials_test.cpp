// `hillray accuracy --dial`: each tracer dial's error falls (not necessarily strictly) as the
// dial rises, on a scene built to need it; a dial the scene makes moot is skipped with its
// reason. Tiny images (24x18), one timing run.
#include "image/image_io.hpp"
#include "tests/cli/accuracy_csv.hpp"
#include "tests/support/command_runner.hpp"
#include "tests/support/files.hpp"
#include "tests/support/scratch_directory.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

namespace hillray {
namespace {

namespace fs = std::filesystem;

using testing_support::CommandResult;
using testing_support::readFile;
using testing_support::runHillray;
using testing_support::writeFile;

struct CsvRow {
  std::string dial, method, setting;
  double rmse = 0;
};

std::vector<CsvRow> readCsv(const fs::path& path) {
  std::vector<CsvRow> rows;
  for (const std::vector<std::string>& fields : cli_test::readAccuracyCsv(path).rows) {
    rows.push_back({fields[0], fields[1], fields[2], std::stod(fields[5])});
  }
  return rows;
}

// Runs `hillray accuracy` on `scene` with `arguments` in a fresh directory, removed at the end.
struct DialRun {
  DialRun(const std::string& name, const std::string& scene, const std::string& arguments)
      : scratch("hillray-dials-" + name) {
    writeFile(directory / "scene.sdl", scene);
    result = runHillray("accuracy scene.sdl -o out --width 24 --height 18 --runs 1 --no-povray " + arguments,
                        testing_support::CommandOptions(directory));
  }
  bool succeeded() const { return result.status == 0; }
  std::string file(const std::string& name) const { return readFile(directory / name); }
  // The dial's RMSEs in its sweep's order (coarse to fine).
  std::vector<double> errors(const std::string& dial) const {
    std::vector<double> list;
    for (const CsvRow& row : readCsv(directory / "out/accuracy.csv")) {
      if (row.dial == dial) list.push_back(row.rmse);
    }
    return list;
  }

  testing_support::ScratchDirectory scratch;
  const fs::path directory = scratch.path();
  CommandResult result;  // its stdout and stderr
};

// Falls down the sweep: starts above `coarsest` steps, never rises by more than `slack` steps,
// ends well below where it began.
void expectFalls(const std::vector<double>& errors, double slack, double coarsest = 1.0) {
  ASSERT_GE(errors.size(), 3u);
  for (size_t i = 1; i < errors.size(); ++i) {
    EXPECT_LE(errors[i], errors[i - 1] + slack) << "setting " << i;
  }
  EXPECT_GT(errors.front(), coarsest);
  EXPECT_LT(errors.back(), 0.25 * errors.front());
}

// The camera between two facing mirrors of reflectivity .9, a sphere between them: each level
// adds another reflection of a reflection, out to about 20 before the rays leave the mirrors'
// edges. Every extra level (and every ray a lower cut-off lets through) only adds light, so
// the error cannot rise. maxRecursionDepth 40 for the cut-off dial (at .9^40 = .015 the weight
// falls below the cut-offs swept; the depth dial sets its own).
constexpr const char* kFacingMirrors =
    "camera { eye 2 1.5 .6  look -3 1 0  up 0 1 0  viewAngle 50 }\n"
    "background .3 .3 .35\n"
    "maxRecursionDepth 40\n"
    "light 0 6 2  .8 .8 .8\n"
    "ambient .2 .2 .2 diffuse .4 .45 .4\n"
    "push translate 0 -.5 0 scale 6 .5 6 cube pop\n"
    "defaultMaterials ambient .02 .02 .02 diffuse .05 .05 .08 reflectivity .9\n"
    "push translate -3 2 0 scale .1 3 4 cube pop\n"
    "push translate 3 2 0 scale .1 3 4 cube pop\n"
    "defaultMaterials ambient .2 .1 .02 diffuse .8 .4 .1\n"
    "push translate -.5 .8 0 scale .5 .5 .5 sphere pop\n";

TEST(AccuracyDials, DepthAndCutoffErrorsFallOnFacingMirrors) {
  const DialRun run("mirrors", kFacingMirrors, "--dial depth,cutoff");
  ASSERT_TRUE(run.succeeded()) << run.result.err;
  const std::vector<double> depth = run.errors("depth");
  SCOPED_TRACE(run.file("out/accuracy.csv"));
  expectFalls(depth, 1e-9);
  // The sweep is 0 1 2 3 4 5 6 8 12 16 24 32; the scene's reflections reach about depth 20.
  ASSERT_EQ(depth.size(), 12u);
  EXPECT_GT(depth[3], 5.0) << "Hill's default depth 3 loses the inner reflections";
  EXPECT_LT(depth[10], 0.1);
  // The cut-off from 1/8 down to 1/4096, at the scene's depth 12.
  expectFalls(run.errors("cutoff"), 1e-9, 0.2);
  const std::string md = run.file("out/accuracy.md");
  EXPECT_NE(md.find("## Dial depth: maxRecursionDepth\n\nReference: depth 64 ("), std::string::npos)
      << md;
  EXPECT_NE(md.find("| depth | 2 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| cutoff | 1/255 |"), std::string::npos) << md;
  const std::string out = run.result.out;
  EXPECT_NE(out.find("depth: target RMSE 1.000: depth "), std::string::npos) << out;

  // Each setting's error map is embedded: depth 2 (the sweep's third) shows the inner
  // reflections it loses, depth 24 (its eleventh) next to nothing.
  EXPECT_NE(md.find("| ![depth 0](maps/depth-01.png)<br>depth 0 |"), std::string::npos) << md;
  EXPECT_NE(md.find("![the scale](maps/legend.png)"), std::string::npos) << md;
  const auto litPixels = [&](const std::string& file) {
    const hillray::Image8 map = hillray::readImage8(run.directory / "out" / file);
    EXPECT_EQ(map.width, 24);
    int lit = 0;
    for (int y = 0; y < map.height; ++y) {
      for (int x = 0; x < map.width; ++x) {
        lit += map.value(x, y, 0) + map.value(x, y, 1) + map.value(x, y, 2) > 0 ? 1 : 0;
      }
    }
    return lit;
  };
  EXPECT_GT(litPixels("maps/depth-03.png"), 20);
  EXPECT_GT(litPixels("maps/depth-03.png"), 4 * litPixels("maps/depth-11.png"));
  EXPECT_TRUE(fs::exists(run.directory / "out/maps/cutoff-06.png"));  // 1/255
}

// A glass sphere of transparency .3 and reflectivity .2 in front of a striped wall: under
// the default thresholds (.5) it is drawn opaque; the error falls as the thresholds fall below
// its transparency, then below its reflectivity.
TEST(AccuracyDials, ThresholdsErrorFallsOnWeaklyTransparentGlass) {
  const DialRun run("glass",
                    "camera { eye 0 0 5 look 0 0 0 }\n"
                    "background .1 .1 .2\n"
                    "light 3 4 5 1 1 1\n"
                    "ambient .3 .3 .3 diffuse .9 .9 .2\n"
                    "push translate 0 0 -2 scale 4 .4 .1 cube pop\n"
                    "ambient .3 .3 .3 diffuse .2 .9 .2\n"
                    "push translate 0 1.2 -2 scale 4 .4 .1 cube pop\n"
                    "defaultMaterials ambient .05 .05 .05 diffuse .1 .1 .3 reflectivity .2 "
                    "transparency .3 speedOfLight .7\n"
                    "push scale 1.3 1.3 1.3 sphere pop\n",
                    "--dial thresholds");
  ASSERT_TRUE(run.succeeded()) << run.result.err;
  SCOPED_TRACE(run.file("out/accuracy.csv"));
  const std::vector<double> errors = run.errors("thresholds");
  ASSERT_EQ(errors.size(), 7u);  // 0.9 0.75 0.5 0.25 0.1 0.05 0.02
  expectFalls(errors, 0.05);
  // Above .3 nothing is traced: one error; below .2 everything is: the reference's.
  EXPECT_DOUBLE_EQ(errors[0], errors[2]);
  EXPECT_LT(errors[3], errors[2]);
  EXPECT_DOUBLE_EQ(errors[4], 0.0);
}

TEST(AccuracyDials, TessellationErrorFallsOnTheTeapot) {
  const DialRun run("teapot",
                    "camera { eye 0 1.2 3.2 look 0 .1 0 up 0 1 0 viewAngle 40 }\n"
                    "background .1 .1 .2\n"
                    "light 5 8 4 1 1 1\n"
                    "ambient .3 .1 .1 diffuse .8 .2 .2 specular .6 .6 .6 specularExponent 40\n"
                    "push rotate 20 0 1 0 teapot pop\n",
                    "--dial tessellation");
  ASSERT_TRUE(run.succeeded()) << run.result.err;
  SCOPED_TRACE(run.file("out/accuracy.csv"));
  const std::vector<double> errors = run.errors("tessellation");
  ASSERT_EQ(errors.size(), 6u);  // 1 2 4 8 16 32
  expectFalls(errors, 0.1);
}

// No mirror, no glass: depth, cut-off and thresholds do nothing, there is no teapot; each is
// skipped with its reason, in stdout and accuracy.md, and no row is written for it.
TEST(AccuracyDials, MootDialsAreSkippedWithTheirReasons) {
  const DialRun run("moot",
                    "camera { eye 0 0 6 look 0 0 0 }\nlight 4 5 6 1 1 1\n"
                    "push translate -1.5 0 0 cube pop\npush translate 1.5 0 0 sphere pop\n",
                    "--dial depth,cutoff,thresholds,tessellation");
  ASSERT_TRUE(run.succeeded()) << run.result.err;
  EXPECT_TRUE(run.errors("depth").empty());
  EXPECT_TRUE(run.errors("tessellation").empty());
  const std::string out = run.result.out;
  const std::string md = run.file("out/accuracy.md");
  for (const std::string& skipped :
       {std::string("dial depth skipped: no material's reflectivity is above minReflectivity 0.5 "
                    "nor its transparency above minTransparency 0.5: no reflected or refracted "
                    "rays at any depth"),
        std::string("dial cutoff skipped: no material's reflectivity"),
        std::string("dial thresholds skipped: every reflectivity and transparency is 0 or above "
                    "0.9"),
        std::string("dial tessellation skipped: the scene has no teapot")}) {
    EXPECT_NE(out.find(skipped), std::string::npos) << skipped << "\n" << out;
  }
  EXPECT_NE(md.find("## Dial tessellation: the teapot's quads per patch side\n\nSkipped: the scene "
                    "has no teapot.\n"),
            std::string::npos)
      << md;
}

// A mirror of reflectivity .9 at depth 2 with no glass: no ray's weight falls below .81, above
// every cut-off swept, so the cut-off is moot while the depth is not.
TEST(AccuracyDials, CutoffIsMootWhenNoWeightCanFallBelowIt) {
  const DialRun run("cutoff",
                    "camera { eye 0 0 6 look 0 0 0 }\nlight 4 5 6 1 1 1\nmaxRecursionDepth 2\n"
                    "reflectivity .9 push translate -1.5 0 0 cube pop\n"
                    "push translate 1.5 0 0 sphere pop\n",
                    "--dial cutoff");
  ASSERT_TRUE(run.succeeded()) << run.result.err;
  const std::string out = run.result.out;
  EXPECT_NE(out.find("dial cutoff skipped: no ray's weight falls below 0.8100 (the smallest traced "
                     "reflectivity 0.9 to the power maxRecursionDepth 2), above every cut-off "
                     "swept"),
            std::string::npos)
      << out;
}

}  // namespace
}  // namespace hillray
