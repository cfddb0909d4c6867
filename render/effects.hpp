#pragma once
// Which parts of the shading model a scene calls for. The renderer decides this once, before
// tracing (liveEffects), and traces with a WhittedTracer instantiated for exactly that set
// (render/whitted.hpp): the per-ray code carries no test of a scene-wide setting, and a scene
// without mirrors, say, runs code with no reflection in it at all.
//
// The set is an optimisation only: tracing a scene through the all-effects instantiation gives
// the same image bit for bit (tests/render/effects_test.cpp), except that with `shadows` off
// lights are never occluded, which is what --no-shadows asks for.

#include "render/scene.hpp"

#include <string>

namespace hillray {

struct Effects {
  enum Bit : unsigned {
    shadows = 1u << 0,     // shadow feelers (lights exist, and shadows not turned off)
    reflection = 1u << 1,  // mirror rays (some reflectivity > minReflectivity, depth > 0)
    refraction = 1u << 2,  // transmitted rays, TIR, the interior stack (transparency > minTransparency, depth > 0)
    specular = 1u << 3,    // Blinn highlights (some specular non-zero, lights exist)
    texture = 1u << 4,     // solid textures (some texture non-zero)
  };
  static constexpr unsigned bitCount = 5;
  static constexpr unsigned combinations = 1u << bitCount;

  unsigned bits = 0;  // public: Effects is a structural type, usable as a template argument

  constexpr bool has(Bit bit) const { return (bits & bit) != 0; }
  constexpr bool operator==(const Effects&) const = default;
};

inline constexpr Effects allEffects{Effects::combinations - 1};

// What the scene calls for, given whether shadows are wanted and the recursion depth in force
// (the scene's maxRecursionDepth, or the --max-depth override).
Effects liveEffects(const Scene& scene, bool shadowsWanted, int maxRecursionDepth);

// The names of the effects in the set, space-separated ("none" for the empty set).
std::string effectNames(Effects effects);

}  // namespace hillray
