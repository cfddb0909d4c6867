#include "fuzz/fuzz_target.hpp"

#include <array>

namespace hillray::fuzz {
namespace {

constexpr std::array<TargetInfo, 5> kTargets{{
    {Target::sceneCheck, "scene_check", runSceneCheck, 16 << 10,
     "scene text: parse, evaluate, the check summary, check --json and export-pov"},
    {Target::sceneRender, "scene_render", runSceneRender, 8 << 10,
     "scene text: parse, evaluate and render 8x6 pixels on one thread"},
    {Target::hillMesh, "hill_mesh", runHillMesh, 64 << 10,
     "Hill's mesh format: read whole and in chunks (same result), build the mesh, trace rays"},
    {Target::objMesh, "obj_mesh", runObjMesh, 64 << 10,
     "Wavefront OBJ: read whole and in chunks (same result), build the mesh, trace rays"},
    {Target::imageRead, "image_read", runImageRead, 64 << 10,
     "image files: every format image/ recognises by content itself (PNG, PNM, ...)"},
}};

constexpr bool tableIsComplete() {
  for (std::size_t i = 0; i < kTargets.size(); ++i) {
    if (static_cast<std::size_t>(kTargets[i].target) != i || kTargets[i].run == nullptr) return false;
  }
  return static_cast<std::size_t>(Target::imageRead) + 1 == kTargets.size();
}
static_assert(tableIsComplete(), "every fuzz Target has its row, in enum order");

}  // namespace

void fail(const std::string& what) { throw Finding(what); }

std::span<const TargetInfo> targets() { return kTargets; }

const TargetInfo* findTarget(std::string_view name) {
  for (const TargetInfo& info : kTargets) {
    if (info.name == name) return &info;
  }
  return nullptr;
}

}  // namespace hillray::fuzz
