#include "interpreter/boolean_assembler.hpp"

#include "grammar/diagnostic.hpp"
#include "interpreter/evaluation_limits.hpp"

#include <string>

namespace hillray {
namespace {

const char* spelling(BooleanOperation operation) {
  switch (operation) {
    case BooleanOperation::unionOf: return "union";
    case BooleanOperation::intersectionOf: return "intersection";
    case BooleanOperation::differenceOf: return "difference";
  }
  return "?";
}

}  // namespace

void BooleanAssembler::add(SceneObject object) {
  while (!open_.empty()) {
    OpenBoolean& innermost = open_.back();
    innermost.operands.push_back(std::move(object));
    if (!innermost.prefix || innermost.operands.size() < 2) return;
    // A prefix Boolean with both operands is complete: it is the object for the next level.
    object = assemble(std::move(innermost));
    open_.pop_back();
  }
  sceneObjects_.push_back(std::move(object));
}

void BooleanAssembler::openPrefix(BooleanOperation operation, const SourceLocation& location,
                                  Provenance provenance) {
  open(OpenBoolean{operation, true, location, std::move(provenance), {}});
}

void BooleanAssembler::openBlock(BooleanOperation operation, const SourceLocation& location,
                                 Provenance provenance) {
  open(OpenBoolean{operation, false, location, std::move(provenance), {}});
}

void BooleanAssembler::open(OpenBoolean boolean) {
  if (open_.size() >= limits::maxBooleanDepth) {
    throw SourceError(Diagnostic{Severity::error, boolean.location,
                                 "Booleans nested more than " +
                                     std::to_string(limits::maxBooleanDepth) + " deep",
                                 {}});
  }
  open_.push_back(std::move(boolean));
}

void BooleanAssembler::closeBlock(const SourceLocation& closingLocation) {
  if (!open_.empty() && open_.back().prefix) failShort(open_.back());
  if (open_.empty()) return;  // the grammar pairs braces; nothing to close
  OpenBoolean block = std::move(open_.back());
  open_.pop_back();
  if (block.operands.empty()) {
    throw SourceError(Diagnostic{Severity::error, block.location,
                                 std::string("`") + spelling(block.operation) + " { ... }` makes no object",
                                 {"note: the block ends at line " + std::to_string(closingLocation.line)}});
  }
  if (block.operands.size() == 1) {
    add(std::move(block.operands.front()));  // a Boolean of one object is that object
    return;
  }
  add(assemble(std::move(block)));
}

void BooleanAssembler::finish() const {
  if (!open_.empty() && open_.back().prefix) failShort(open_.back());
}

SceneObject BooleanAssembler::assemble(OpenBoolean&& boolean) {
  SceneObject object;
  object.operation = boolean.operation;
  object.operands = std::move(boolean.operands);
  object.provenance = std::move(boolean.provenance);
  object.material = object.operands.front().material;
  return object;
}

void BooleanAssembler::failShort(const OpenBoolean& boolean) {
  const size_t found = boolean.operands.size();
  throw SourceError(Diagnostic{
      Severity::error, boolean.location,
      std::string("`") + spelling(boolean.operation) + "` needs two objects after it, found " +
          std::to_string(found),
      {"note: Hill's prefix Booleans take the next two objects made (shapes, meshes, Booleans)"}});
}

}  // namespace hillray
