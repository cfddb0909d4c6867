#pragma once
// The scene as each trial renders it: the scene's settings with the trial's tracer dials
// (trials.hpp) in their place, and the scene loaded again for another teapot tessellation
// (which is fixed when the script is evaluated). Each tessellation is loaded once.

#include "cli/accuracy/trials.hpp"
#include "cli/scene_loading.hpp"

#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <vector>

namespace hillray::cli::accuracy {

class SceneVariants {
 public:
  // Loads the scene at input.teapotTessellation (throws SourceError).
  explicit SceneVariants(const SceneInput& input);
  // The scene `load` makes at a tessellation (a rank of an MPI job loads the copy rank 0 sent:
  // distributed_accuracy.hpp), loaded at `tessellation` now.
  using Loader = std::function<LoadedScene(int tessellation)>;
  SceneVariants(int tessellation, Loader load);

  // The scene as the command's options give it.
  const Scene& base() const;
  // The files the scene read at the command's tessellation (Evaluation::filesRead).
  const std::vector<std::filesystem::path>& filesRead() const;
  // The scene with `dials` applied: a copy (its shapes are shared, not copied).
  Scene with(const TracerDials& dials);

 private:
  const Scene& loadedAt(int tessellation);

  int tessellation_;
  Loader load_;
  std::map<int, std::unique_ptr<LoadedScene>> loaded_;  // by teapot tessellation
};

}  // namespace hillray::cli::accuracy
