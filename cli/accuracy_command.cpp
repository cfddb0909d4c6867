#include "cli/accuracy_command.hpp"

#include "cli/scene_loading.hpp"

#include "grammar/parser.hpp"
#include "interpreter/file_search.hpp"
#include "interpreter/interpreter.hpp"
#include "platform/atomic_file.hpp"
#include "platform/process.hpp"
#include "platform/temporary_directory.hpp"
#include "povray/pov_export.hpp"
#include "povray/povray_runner.hpp"
#include "render/default_camera.hpp"
#include "image/image_error.hpp"
#include "render/renderer.hpp"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iostream>
#include <iterator>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace hillray::cli {
namespace {

namespace fs = std::filesystem;

struct Trial {
  std::string method;
  std::string setting;
  AntialiasingSettings antialiasing;
};

struct Row {
  std::string method;
  std::string setting;
  // The reconstruction filter, and so the reference the row is measured against.
  std::string filter = "box";
  double samplesPerPixel = 0;
  double seconds = 0;
  ImageError error;
};

// POV-Ray's methods at its default threshold (+A0.3) and below, with its default depth (+R3),
// and one deeper setting: the same for hillray's pov1/pov2 and for POV-Ray's own renders.
struct PovSetting {
  double threshold;
  int depth;
};
constexpr PovSetting kPovSettings[] = {{0.3, 3}, {0.1, 3}, {0.03, 3}, {0.1, 4}};
// hillray's own adaptive method, whose threshold is in linear colour (adaptive.hpp).
constexpr double kAdaptiveThresholds[] = {0.2, 0.1, 0.05, 0.02, 0.01};
constexpr int kGridSizes[] = {2, 3, 4};
// random takes n samples in all (not n x n): the same sample counts as grid's.
constexpr int kRandomSamples[] = {4, 9, 16};
// The reconstruction filters swept with jitter, at their default radii (filtered.hpp).
constexpr const char* kFilters[] = {"tent", "gaussian", "mitchell"};
// The reference's seed differs from every trial's, so no trial shares its sample positions.
constexpr std::uint64_t kReferenceSeedOffset = 0x5eed;

AntialiasingSettings supersampling(AntialiasingMethod method, int n,
                                   const std::string& filter = "box") {
  AntialiasingSettings settings;
  settings.method = method;
  settings.samplesPerAxis = n;
  settings.filter = filter;
  return settings;
}

// grid and jitter at n x n, random at n in all; box-filtered.
std::vector<Trial> supersamplingTrials() {
  std::vector<Trial> list;
  for (const AntialiasingMethod method : {AntialiasingMethod::grid, AntialiasingMethod::jitter}) {
    const std::string name = method == AntialiasingMethod::grid ? "grid" : "jitter";
    for (int n : kGridSizes) {
      list.push_back({name, "n=" + std::to_string(n), supersampling(method, n)});
    }
  }
  for (int n : kRandomSamples) {
    list.push_back({"random", "n=" + std::to_string(n),
                    supersampling(AntialiasingMethod::random, n)});
  }
  return list;
}

// jitter at n x n with each wider reconstruction filter: setting "n=3 tent".
std::vector<Trial> filteredTrials() {
  std::vector<Trial> list;
  for (const char* filter : kFilters) {
    for (int n : kGridSizes) {
      list.push_back({"jitter", "n=" + std::to_string(n) + " " + filter,
                      supersampling(AntialiasingMethod::jitter, n, filter)});
    }
  }
  return list;
}

std::string povSettingName(const PovSetting& pov) {
  std::ostringstream setting;
  setting << "a=" << pov.threshold << " r=" << pov.depth;
  return setting.str();
}

// POV-Ray's methods 1 and 2 at kPovSettings.
std::vector<Trial> povTrials() {
  std::vector<Trial> list;
  for (const AntialiasingMethod method : {AntialiasingMethod::pov1, AntialiasingMethod::pov2}) {
    for (const PovSetting& pov : kPovSettings) {
      AntialiasingSettings settings;
      settings.method = method;
      settings.threshold = pov.threshold;
      settings.depth = pov.depth;
      const std::string setting = povSettingName(pov);
      list.push_back({method == AntialiasingMethod::pov1 ? "pov1" : "pov2", setting, settings});
    }
  }
  return list;
}

// hillray's own adaptive method at kAdaptiveThresholds.
std::vector<Trial> adaptiveTrials() {
  std::vector<Trial> list;
  for (double threshold : kAdaptiveThresholds) {
    AntialiasingSettings settings;
    settings.method = AntialiasingMethod::adaptive;
    settings.threshold = threshold;
    std::ostringstream setting;
    setting << "a=" << threshold;
    list.push_back({"adaptive", setting.str(), settings});
  }
  return list;
}

std::vector<Trial> trials() {
  std::vector<Trial> list;
  list.push_back({"none", "-", AntialiasingSettings{}});
  for (const std::vector<Trial>& family :
       {supersamplingTrials(), filteredTrials(), povTrials(), adaptiveTrials()}) {
    list.insert(list.end(), family.begin(), family.end());
  }
  return list;
}

// The converged reference for rows with `filter`: jittered samples (so no trial's regular grid
// lines up with it), n x n per pixel, with a seed of its own, reconstructed with that filter.
Trial referenceTrial(int samplesPerAxis, const std::string& filter) {
  AntialiasingSettings settings =
      supersampling(AntialiasingMethod::jitter, samplesPerAxis, filter);
  settings.seed = AntialiasingSettings{}.seed + kReferenceSeedOffset;
  return {"jitter", "n=" + std::to_string(samplesPerAxis) + (filter == "box" ? "" : " " + filter),
          settings};
}

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

struct Measured {
  Image image;
  double seconds = 0;
  double samplesPerPixel = 0;
};

Measured renderTimed(const Scene& scene, RenderSettings settings, int runs) {
  Measured result;
  std::vector<double> times;
  for (int run = 0; run < runs; ++run) {
    RenderStatistics statistics;
    settings.statistics = &statistics;
    const auto start = std::chrono::steady_clock::now();
    Image image = renderScene(scene, settings);
    times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    if (run == 0) {
      result.image = std::move(image);
      const double pixels = static_cast<double>(settings.width) * settings.height;
      result.samplesPerPixel = static_cast<double>(statistics.rays(RayKind::primary)) / pixels;
    }
  }
  result.seconds = median(times);
  return result;
}


std::string number(double value, int precision) {
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", precision, value);
  return buffer;
}

std::string describeRow(const Row& row) {
  return row.method + (row.setting == "-" ? "" : " " + row.setting);
}

std::string csvText(const std::vector<Row>& rows) {
  std::string text =
      "method,setting,samples_per_pixel,seconds,rmse,psnr,max_error,share_off,"
      "edge_rmse,edge_max_error,edge_share_off\n";
  for (const Row& row : rows) {
    const ErrorMeasures& a = row.error.all;
    const ErrorMeasures& e = row.error.edges;
    const std::string samples = row.samplesPerPixel > 0 ? number(row.samplesPerPixel, 3) : "";
    text += row.method + "," + row.setting + "," + samples + "," +
            number(row.seconds, 6) + "," + number(a.rmse, 4) + "," + number(a.psnr, 2) + "," +
            number(a.maxError, 2) + "," + number(a.shareOff, 5) + "," + number(e.rmse, 4) + "," +
            number(e.maxError, 2) + "," + number(e.shareOff, 5) + "\n";
  }
  return text;
}

// Whether the row is measured against the box-filtered reference, which every method but the
// filtered jitter rows shares: only those rows' errors can be compared with each other.
bool againstBoxReference(const Row& row) { return row.filter == "box"; }

// Of the rows against the box reference: the fastest within the target error, and the most
// accurate within the budget.
const Row* fastestWithin(const std::vector<Row>& rows, double targetRmse) {
  const Row* best = nullptr;
  for (const Row& row : rows) {
    if (!againstBoxReference(row)) continue;
    if (row.error.all.rmse <= targetRmse && (!best || row.seconds < best->seconds)) best = &row;
  }
  return best;
}
const Row* mostAccurateWithin(const std::vector<Row>& rows, double budget) {
  const Row* best = nullptr;
  for (const Row& row : rows) {
    if (!againstBoxReference(row)) continue;
    if (row.seconds <= budget && (!best || row.error.all.rmse < best->error.all.rmse)) best = &row;
  }
  return best;
}

constexpr const char* kBestSettingsScope =
    "Best settings consider only the rows measured against the box-filtered reference: every "
    "row but the filtered jitter rows (`n=3 tent` etc.), whose references differ.";

std::vector<std::string> recommendations(const std::vector<Row>& rows,
                                         const AccuracyOptions& options) {
  std::vector<std::string> lines;
  if (const Row* row = fastestWithin(rows, options.targetRmse)) {
    lines.push_back("target RMSE " + number(options.targetRmse, 3) + ": " + describeRow(*row) +
                    " (RMSE " + number(row->error.all.rmse, 3) + ", " +
                    number(row->seconds, 4) + " s)");
  } else {
    lines.push_back("target RMSE " + number(options.targetRmse, 3) +
                    ": no setting reaches it");
  }
  if (options.timeBudget) {
    if (const Row* row = mostAccurateWithin(rows, *options.timeBudget)) {
      lines.push_back("time budget " + number(*options.timeBudget, 4) + " s: " +
                      describeRow(*row) + " (RMSE " + number(row->error.all.rmse, 3) + ", " +
                      number(row->seconds, 4) + " s)");
    } else {
      lines.push_back("time budget " + number(*options.timeBudget, 4) +
                      " s: no setting is that fast");
    }
  }
  return lines;
}

// The plot's curve for the row: its method, with its filter when not box ("jitter+tent").
std::string curveName(const Row& row) {
  return row.filter == "box" ? row.method : row.method + "+" + row.filter;
}

// gnuplot input: one data block per curve (seconds, RMSE, setting), and the script.
std::string plotData(const std::vector<Row>& rows, std::vector<std::string>& curves) {
  std::string text;
  for (const Row& row : rows) {
    if (std::find(curves.begin(), curves.end(), curveName(row)) == curves.end()) {
      curves.push_back(curveName(row));
    }
  }
  for (const std::string& curve : curves) {
    text += "# " + curve + "\n";
    // In order of time, so each curve's line runs left to right.
    std::vector<const Row*> points;
    for (const Row& row : rows) {
      if (curveName(row) == curve) points.push_back(&row);
    }
    std::stable_sort(points.begin(), points.end(),
                     [](const Row* a, const Row* b) { return a->seconds < b->seconds; });
    for (const Row* row : points) {
      // A perfect row has no place on a log axis; gnuplot skips non-positive values. The label
      // is the setting without the filter (the curve names it): "a=0.1,r=4", "n=3".
      std::string label = row->filter == "box" ? row->setting : row->setting.substr(0, row->setting.find(' '));
      std::replace(label.begin(), label.end(), ' ', ',');
      text += number(row->seconds, 6) + " " + number(row->error.all.rmse, 4) + " \"" +
              (label == "-" ? "" : label) + "\"\n";
    }
    text += "\n\n";
  }
  return text;
}

std::string plotScript(const std::vector<std::string>& curves, const std::string& title) {
  std::string script =
      "# Written by hillray accuracy: run `gnuplot accuracy.gp` in this directory.\n"
      "set terminal pngcairo size 1100,750 font \"sans,10\"\n"
      "set output \"accuracy.png.tmp\"\n"
      "set title \"" + title + "\"\n"
      "set logscale xy\n"
      "set xlabel \"seconds (median)\"\n"
      "set ylabel \"RMSE against the reference (8-bit steps; dotted: their filter's)\"\n"
      "set grid\n"
      "set key outside right top\n"
      "set offsets graph 0.05, graph 0.15, graph 0.05, graph 0.05\n"
      "plot ";
  // Distinct colours and point shapes for up to twelve curves; POV-Ray's own rows dashed,
  // the filtered rows (measured against references of their own) dotted.
  static const char* const colours[] = {"#000000", "#0072b2", "#e69f00", "#009e73",
                                        "#cc79a7", "#d55e00", "#56b4e9", "#f0e442",
                                        "#8c564b", "#7f7f7f", "#17becf", "#bcbd22"};
  constexpr size_t kStyles = std::size(colours);
  for (size_t i = 0; i < curves.size(); ++i) {
    if (i > 0) script += ", \\\n     ";
    const bool povray = curves[i].rfind("povray", 0) == 0;
    const bool filtered = curves[i].find('+') != std::string::npos;
    script += "\"accuracy-plot.dat\" index " + std::to_string(i) +
              " using 1:2 with linespoints lw 2 pt " +
              std::to_string(4 + static_cast<int>(i % kStyles)) + " ps 1.2 lc rgb \"" +
              colours[i % kStyles] + "\"" + (povray ? " dt 2" : filtered ? " dt 3" : "") +
              " title \"" + curves[i] + "\"";
    script += ", \"\" index " + std::to_string(i) +
              " using 1:2:3 with labels offset char 0.6,0.6 left font \",8\" notitle";
  }
  return script + "\n";
}

// Runs gnuplot on DIR/accuracy.gp; returns "" when DIR/accuracy.png was made, else why not.
std::string runGnuplot(const fs::path& directory) {
  const std::optional<fs::path> gnuplot = platform::findExecutable("gnuplot");
  if (!gnuplot) return "gnuplot is not installed (scripts/install-deps adds gnuplot-nox)";
  const platform::TemporaryDirectory scratch(directory, ".hillray-gnuplot-");
  platform::ProcessSpec run;
  run.executable = *gnuplot;
  run.arguments = {"gnuplot", "accuracy.gp"};
  run.workingDirectory = directory;
  run.outputFile = scratch.path() / "gnuplot.log";
  platform::ProcessExit ended;
  try {
    ended = platform::runProcess(run);
  } catch (const std::runtime_error& error) {
    return std::string("gnuplot could not be run: ") + error.what();
  }
  std::ifstream in(run.outputFile);
  std::string output((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const fs::path made = directory / "accuracy.png.tmp";
  std::error_code error;
  if (!ended.succeeded() || !fs::exists(made)) {
    fs::remove(made, error);
    while (!output.empty() && output.back() == '\n') output.pop_back();
    return "gnuplot failed" + (output.empty() ? std::string() : ": " + output);
  }
  fs::rename(made, directory / "accuracy.png", error);
  if (error) {
    fs::remove(made, error);
    return "cannot rename gnuplot's accuracy.png.tmp onto accuracy.png: " + error.message();
  }
  return "";
}

std::string markdownText(const AccuracyOptions& options, const Trial& reference,
                         double referenceSeconds, const std::vector<Row>& rows,
                         const std::vector<std::string>& notes,
                         const std::vector<std::string>& advice, const std::string& plotProblem) {
  std::ostringstream md;
  md << "# What accuracy costs: " << options.input.scene.filename().string() << "\n\n";
  md << "Scene `" << options.input.scene.string() << "` at " << options.size.width << "x"
     << options.size.height << ". Reference: " << reference.method << " "
     << options.referenceSamples << "x" << options.referenceSamples
     << " samples per pixel with a seed of its own, box filter (" << number(referenceSeconds, 3)
     << " s). Seconds: the median of " << options.runs
     << " in-process render" << (options.runs == 1 ? "" : "s") << " (threads: "
     << (options.threads == 0 ? std::string("one per core") : std::to_string(options.threads))
     << "). Samples per pixel: primary rays over pixels.\n\n";
  md << "Errors are in 8-bit steps (1/255) on colours clamped to [0, 1], over R, G and B. "
        "*Off*: the share of pixels with a channel more than one 8-bit step from the "
        "reference. *Edge* columns: the same on the reference's edge pixels only (a channel "
        "differs from a 4-neighbour's by more than "
     << kEdgeThreshold8 << " steps";
  if (!rows.empty()) md << "; " << rows.front().error.edges.pixels << " pixels here";
  md << ").\n\n";
  md << "| method | setting | samples/pixel | seconds | RMSE | PSNR dB | max | off | edge RMSE | "
        "edge max | edge off |\n";
  md << "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const Row& row : rows) {
    const ErrorMeasures& a = row.error.all;
    const ErrorMeasures& e = row.error.edges;
    md << "| " << row.method << " | " << row.setting << " | "
       << (row.samplesPerPixel > 0 ? number(row.samplesPerPixel, 2) : std::string("?"))
       << " | " << number(row.seconds, 4) << " | " << number(a.rmse, 3) << " | "
       << number(a.psnr, 2) << " | " << number(a.maxError, 1) << " | "
       << number(100.0 * a.shareOff, 2) << " % | " << number(e.rmse, 3) << " | "
       << number(e.maxError, 1) << " | " << number(100.0 * e.shareOff, 2) << " % |\n";
  }
  md << "\n";
  for (const std::string& note : notes) md << note << "\n\n";
  md << "## Best settings\n\n" << kBestSettingsScope << "\n\n";
  for (const std::string& line : advice) md << "- " << line << "\n";
  md << "\n## Plot\n\n";
  if (plotProblem.empty()) {
    md << "![RMSE against time, log-log](accuracy.png)\n";
  } else {
    md << "The plot (accuracy.png) was not made: " << plotProblem
       << ". Its data and script are accuracy-plot.dat and accuracy.gp.\n";
  }
  return md.str();
}


int run(const AccuracyOptions& options) {
  const fs::path& directory = options.outputDirectory;
  fs::create_directories(directory);
  const LoadedScene loaded = loadScene(options.input);
  const Scene& scene = loaded.evaluation.scene;

  RenderSettings base;
  base.width = options.size.width;
  base.height = options.size.height;
  base.threads = options.threads;

  // The converged references, one per reconstruction filter, each rendered once when a row
  // first needs it: a filtered row is measured against the reference with its own filter.
  std::map<std::string, Measured> references;
  std::map<std::string, std::string> failedReferences;  // filter -> why it could not render
  const auto referenceFor = [&](const std::string& filter) -> const Measured& {
    auto found = references.find(filter);
    if (found == references.end()) {
      if (const auto failed = failedReferences.find(filter); failed != failedReferences.end()) {
        throw std::runtime_error(failed->second);  // tried once: not again for every row
      }
      const Trial reference = referenceTrial(options.referenceSamples, filter);
      std::cerr << "hillray: accuracy: reference " << reference.method << " " << reference.setting
                << "\n";
      RenderSettings settings = base;
      settings.antialiasing = reference.antialiasing;
      try {
        found = references.emplace(filter, renderTimed(scene, settings, 1)).first;
      } catch (const std::exception& error) {
        failedReferences[filter] = "its reference (" + reference.method + " " +
                                   reference.setting + ") did not render: " + error.what();
        throw std::runtime_error(failedReferences[filter]);
      }
    }
    return found->second;
  };
  const Trial reference = referenceTrial(options.referenceSamples, "box");
  const Image& boxReference = referenceFor("box").image;

  std::vector<Row> rows;
  std::vector<std::string> notes;
  for (const Trial& trial : trials()) {
    std::cerr << "hillray: accuracy: " << trial.method << " " << trial.setting << "\n";
    RenderSettings settings = base;
    settings.antialiasing = trial.antialiasing;
    try {
      const Measured measured = renderTimed(scene, settings, options.runs);
      const Image& against = referenceFor(trial.antialiasing.filter).image;
      rows.push_back({trial.method, trial.setting, trial.antialiasing.filter,
                      measured.samplesPerPixel, measured.seconds,
                      measureError(measured.image, against)});
    } catch (const std::exception& error) {
      notes.push_back("Skipped " + trial.method + " " + trial.setting + ": " + error.what() + ".");
    }
  }
  if (references.size() > 1) {
    std::ostringstream note;
    note << "Filtered rows (setting `n=3 tent`: jitter with `--filter tent` at its default "
            "radius) are measured against a reference rendered with that same filter (jitter "
         << options.referenceSamples << "x" << options.referenceSamples
         << ", the reference's seed;";
    const char* separator = " ";
    for (const char* filter : kFilters) {
      const auto found = references.find(filter);
      if (found == references.end()) continue;
      note << separator << filter << " " << number(found->second.seconds, 3) << " s";
      separator = ", ";
    }
    note << "), edge pixels included, so they measure sampling error rather than the filter's "
            "blur. Their errors are not comparable with the other rows', which share the box "
            "reference.";
    notes.push_back(note.str());
  }
  if (options.noPovray) {
    notes.push_back("POV-Ray's rows (povray-am1, povray-am2) were not asked for (--no-povray).");
  } else if (povrayAvailable()) {
    // The exported scene and POV-Ray's image, removed when the rows are measured.
    const platform::TemporaryDirectory scratch(directory, ".hillray-accuracy-");
    const fs::path pov = scratch.path() / "scene.pov";
    platform::writeTextFileAtomically(pov, exportPov(scene, cameraFor(scene), base.width, base.height));
    for (const char* method : {"1", "2"}) {
      for (const PovSetting& povSetting : kPovSettings) {
        const std::string setting = povSettingName(povSetting);
        const std::string name = std::string("povray-am") + method;
        std::cerr << "hillray: accuracy: " << name << " " << setting << "\n";
        std::ostringstream a;
        a << "+A" << povSetting.threshold;
        const std::vector<std::string> povOptions = {a.str(), std::string("+AM") + method,
                                                     "+R" + std::to_string(povSetting.depth), "-J"};
        try {
          std::vector<double> times;
          Image8 image8;
          for (int run = 0; run < options.runs; ++run) {
            const auto start = std::chrono::steady_clock::now();
            image8 = renderWithPovray(pov, base.width, base.height, scratch.path() / "povray.png",
                                      povOptions);
            times.push_back(
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
          }
          rows.push_back({name, setting, "box", 0, median(times),
                          measureError(linearImage(image8), boxReference)});
        } catch (const std::exception& error) {
          notes.push_back("Skipped " + name + " " + setting + ": " + error.what());
        }
      }
    }
    notes.push_back(
        "POV-Ray rows: the whole `povray` process is timed (parsing and start-up included), "
        "with `+A<a> +AM<m> +R<r> -J`; its samples per pixel are not known here (?). Its image is "
        "8-bit, so its error includes rounding to 8 bits (about 0.29 steps RMSE on its own).");
  } else {
    notes.push_back("POV-Ray's rows (povray-am1, povray-am2) are not measured: `povray` is not "
                    "installed (scripts/install-deps).");
  }

  platform::writeTextFileAtomically(directory / "accuracy.csv", csvText(rows));
  std::vector<std::string> methods;
  platform::writeTextFileAtomically(directory / "accuracy-plot.dat", plotData(rows, methods));
  const std::string title = "hillray accuracy: " + options.input.scene.filename().string() + " " +
                            std::to_string(options.size.width) + "x" +
                            std::to_string(options.size.height);
  platform::writeTextFileAtomically(directory / "accuracy.gp", plotScript(methods, title));
  const std::string plotProblem = runGnuplot(directory);
  const std::vector<std::string> advice = recommendations(rows, options);
  platform::writeTextFileAtomically(directory / "accuracy.md",
                          markdownText(options, reference, referenceFor("box").seconds, rows, notes,
                                       advice, plotProblem));

  std::printf("%-10s %-13s %8s %10s %9s %8s\n", "method", "setting", "spp", "seconds", "RMSE",
              "PSNR");
  for (const Row& row : rows) {
    const std::string samples = row.samplesPerPixel > 0 ? number(row.samplesPerPixel, 2) : "?";
    std::printf("%-10s %-13s %8s %10.4f %9.3f %8.2f\n", row.method.c_str(), row.setting.c_str(),
                samples.c_str(), row.seconds, row.error.all.rmse, row.error.all.psnr);
  }
  std::printf("%s\n", kBestSettingsScope);
  for (const std::string& line : advice) std::printf("%s\n", line.c_str());
  if (!plotProblem.empty()) std::printf("plot not made: %s\n", plotProblem.c_str());
  std::printf("wrote %s\n", (directory / "accuracy.md").string().c_str());
  return 0;
}

}  // namespace

int accuracyCommand(const AccuracyOptions& options) {
  try {
    return run(options);
  } catch (const SourceError& error) {
    std::cerr << error.what();
  } catch (const std::exception& error) {
    std::cerr << "hillray: error: " << error.what() << "\n";
  }
  return 1;
}

}  // namespace hillray::cli
