#include "render/render_statistics.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>

namespace hillray {
namespace {

std::string line() { return std::string(76, '-') + "\n"; }

std::string capitalised(std::string text) {
  if (!text.empty()) text[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(text[0])));
  return text;
}

}  // namespace

std::string_view shapeKindIdName(ShapeKindId id) {
  if (id < shapeKindCount) return shapeKindName(static_cast<ShapeKind>(id));
  return booleanName(static_cast<BooleanOperation>(id - shapeKindCount));
}

void ThreadCounters::merge(const ThreadCounters& other) {
  for (int i = 0; i < rayKindCount; ++i) rays[i] += other.rays[i];
  for (int i = 0; i < shapeKindIdCount; ++i) {
    intersectionTests[i] += other.intersectionTests[i];
    intersectionHits[i] += other.intersectionHits[i];
  }
  shadowRaysBlocked += other.shadowRaysBlocked;
  weightCutoffs += other.weightCutoffs;
  depthCutoffs += other.depthCutoffs;
  budgetCutoffs += other.budgetCutoffs;
  maxLevel = std::max(maxLevel, other.maxLevel);
}

std::uint64_t RenderStatistics::totalRays() const {
  std::uint64_t total = 0;
  for (std::uint64_t n : counters.rays) total += n;
  return total;
}

std::vector<ShapeIntersectionCounts> RenderStatistics::intersectionsByShape() const {
  std::vector<ShapeIntersectionCounts> result;
  for (int id = 0; id < shapeKindIdCount; ++id) {
    if (counters.intersectionTests[id] == 0) continue;
    result.push_back({std::string(shapeKindIdName(static_cast<ShapeKindId>(id))),
                      counters.intersectionTests[id], counters.intersectionHits[id]});
  }
  return result;
}

std::string formatStatistics(const RenderStatistics& s) {
  std::string out;
  char buffer[160];
  auto add = [&](const char* format, auto... values) {
    std::snprintf(buffer, sizeof buffer, format, values...);
    out += buffer;
  };
  using ull = unsigned long long;
  const ull pixels = ull(s.width) * ull(s.height);
  const ull samples = s.rays(RayKind::primary);

  out += line();
  out += "Render Statistics\n";
  add("Image Resolution %d x %d\n", s.width, s.height);
  out += line();
  add("Pixels:  %15llu   Samples: %15llu   Smpls/Pxl: %.2f\n", pixels, samples,
      pixels > 0 ? double(samples) / double(pixels) : 0.0);
  // Max Level as POV-Ray prints it: surfaces met on the deepest path / max_trace_level.
  add("Rays:    %15llu   Saved:   %15llu   Max Level: %d/%d\n", ull(s.totalRays()),
      ull(s.counters.weightCutoffs), s.counters.maxLevel, std::max(1, s.maxRecursionDepth + 1));
  out += line();
  out += "Ray->Shape Intersection          Tests       Succeeded  Percentage\n";
  out += line();
  const std::vector<ShapeIntersectionCounts> shapes = s.intersectionsByShape();
  if (shapes.empty()) out += "(no intersection counts: the scene intersector does not report them)\n";
  for (const ShapeIntersectionCounts& shape : shapes) {
    add("%-22s %15llu %15llu %8.2f\n", capitalised(shape.kind).c_str(), ull(shape.tests),
        ull(shape.hits), shape.tests > 0 ? 100.0 * double(shape.hits) / double(shape.tests) : 0.0);
  }
  out += line();
  add("Shadow Ray Tests:  %15llu   Blocked:        %15llu\n", ull(s.rays(RayKind::shadow)),
      ull(s.counters.shadowRaysBlocked));
  add("Reflected Rays:    %15llu   Total Internal: %15llu\n", ull(s.rays(RayKind::reflected)),
      ull(s.rays(RayKind::internallyReflected)));
  add("Refracted Rays:    %15llu\n", ull(s.rays(RayKind::refracted)));
  add("Transmitted Rays:  %15llu\n", ull(s.rays(RayKind::transmitted)));
  add("Not traced: weight below 1/255 %llu, depth limit %llu, ray budget %llu\n",
      ull(s.counters.weightCutoffs), ull(s.counters.depthCutoffs), ull(s.counters.budgetCutoffs));
  out += line();
  out += "Effects live:      " + effectNames(s.effects) + "\n";
  add("Render Time:       %.3f s\n", s.seconds);
  add("                   using %d thread(s) with %.3f CPU-seconds total\n", s.threads, s.cpuSeconds);
  out += line();
  return out;
}

}  // namespace hillray
