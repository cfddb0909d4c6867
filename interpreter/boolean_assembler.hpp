#pragma once
// Gathers the operands of Booleans as the script makes objects. Hill's prefix form
// `union A B` takes the next two objects made, whatever statements come between; the braced
// form `union { ... }` takes every object made inside. Both nest: a finished Boolean is an
// object itself, and goes to the Boolean around it, or to the scene.

#include "grammar/source.hpp"
#include "render/scene.hpp"

#include <vector>

namespace hillray {

class BooleanAssembler {
 public:
  explicit BooleanAssembler(std::vector<SceneObject>& sceneObjects) : sceneObjects_(sceneObjects) {}

  void add(SceneObject object);

  // Throws SourceError past limits::maxBooleanDepth.
  void openPrefix(BooleanOperation operation, const SourceLocation& location, Provenance provenance);
  void openBlock(BooleanOperation operation, const SourceLocation& location, Provenance provenance);
  // Ends the innermost braced Boolean (throws if a prefix Boolean opened inside it is still
  // short of operands, or the block made no object).
  void closeBlock(const SourceLocation& closingLocation);
  // At the end of the scene: throws if a prefix Boolean is short of operands.
  void finish() const;

 private:
  struct OpenBoolean {
    BooleanOperation operation;
    bool prefix;  // `union A B` (exactly two operands) rather than `union { ... }`
    SourceLocation location;
    Provenance provenance;
    std::vector<SceneObject> operands;
  };

  void open(OpenBoolean boolean);
  static SceneObject assemble(OpenBoolean&& boolean);
  [[noreturn]] static void failShort(const OpenBoolean& boolean);

  std::vector<SceneObject>& sceneObjects_;
  std::vector<OpenBoolean> open_;
};

}  // namespace hillray
