#include "interpreter/interpreter.hpp"

#include "render/shapes/cube.hpp"
#include "render/shapes/sphere.hpp"

#include <cmath>
#include <map>
#include <memory>
#include <string>

namespace hillray {
namespace {

// How deeply `use` may nest before the script is taken to recurse without end. Hill's files
// nest a handful deep; a cycle is caught at once by name, this catches runaway depth.
constexpr int maxUseDepth = 256;

Vec3 vec3(const std::vector<ast::Number>& arguments, size_t first) {
  return Vec3(arguments[first].value, arguments[first + 1].value, arguments[first + 2].value);
}

[[noreturn]] void fail(const SourceLocation& location, std::string message,
                       std::vector<std::string> notes = {}) {
  throw SourceError(Diagnostic{Severity::error, location, std::move(message), std::move(notes)});
}

Provenance provenanceOf(const SourceLocation& location) {
  return Provenance{location.file ? location.file->name : std::string(),
                    static_cast<int>(location.line), static_cast<int>(location.column)};
}

class Interpreter {
 public:
  Evaluation run(const ast::Program& program) {
    runBlock(program.statements);
    if (!stack_.empty()) {
      warn(pushLocations_.back(), "`push` is never popped (" + std::to_string(stack_.size()) +
                                      " left on the stack at the end of the scene)");
    }
    return std::move(evaluation_);
  }

 private:
  void runBlock(const std::vector<ast::Statement>& statements) {
    for (const ast::Statement& statement : statements) {
      std::visit([this](const auto& node) { run(node); }, statement.node);
    }
  }

  void run(const ast::Definition& definition) {
    const auto [it, inserted] = definitions_.try_emplace(definition.name, &definition);
    if (!inserted) {
      const SourceLocation& first = it->second->nameLocation;
      fail(definition.nameLocation, "`" + definition.name + "` is already defined",
           {"note: first defined at " + describe(first)});
    }
  }

  void run(const ast::Use& use) {
    const auto it = definitions_.find(use.name);
    if (it == definitions_.end()) fail(use.location, "`" + use.name + "` is not defined");
    for (const std::string& active : useChain_) {
      if (active == use.name) {
        std::string chain;
        for (const std::string& name : useChain_) chain += name + " -> ";
        fail(use.location, "`use " + use.name + "` recurses: " + chain + use.name);
      }
    }
    if (static_cast<int>(useChain_.size()) >= maxUseDepth) {
      fail(use.location, "`use` nested more than " + std::to_string(maxUseDepth) + " deep");
    }
    useChain_.push_back(use.name);
    runBlock(it->second->body);
    useChain_.pop_back();
  }

  void run(const ast::Camera& camera) {
    if (evaluation_.scene.camera) fail(camera.location, "the scene has a camera already");
    CameraSpec spec;
    for (const ast::CameraSetting& setting : camera.settings) {
      switch (setting.field) {
        case ast::CameraField::eye: spec.eye = vec3(setting.arguments, 0); break;
        case ast::CameraField::look: spec.look = vec3(setting.arguments, 0); break;
        case ast::CameraField::up: spec.up = vec3(setting.arguments, 0); break;
        case ast::CameraField::viewAngle: {
          const double angle = setting.arguments[0].value;
          if (!(angle > 0.0 && angle < 180.0)) {
            fail(setting.arguments[0].location, "viewAngle must lie strictly between 0 and 180 degrees");
          }
          spec.viewAngleDegrees = angle;
          break;
        }
      }
    }
    const Vec3 view = spec.look - spec.eye;
    if (glm::dot(view, view) == 0.0) fail(camera.location, "camera eye and look are the same point");
    const Vec3 side = glm::cross(spec.up, view);
    if (glm::dot(side, side) == 0.0) {
      fail(camera.location, "camera up is zero or parallel to the direction of view");
    }
    evaluation_.scene.camera = spec;
  }

  void run(const ast::Command& command) {
    const std::vector<ast::Number>& a = command.arguments;
    Material& material = material_;
    SceneSettings& settings = evaluation_.scene.settings;
    switch (command.keyword) {
      case ast::Keyword::light:
        evaluation_.scene.lights.push_back(PointLight{vec3(a, 0), vec3(a, 3)});
        break;
      case ast::Keyword::translate:
        current_ = current_ * Transform::translate(vec3(a, 0));
        break;
      case ast::Keyword::scale:
        for (const ast::Number& factor : a) {
          if (factor.value == 0.0) fail(factor.location, "scale factor 0 flattens everything after it");
        }
        current_ = current_ * Transform::scale(vec3(a, 0));
        break;
      case ast::Keyword::rotate: {
        const Vec3 axis = vec3(a, 1);
        if (glm::dot(axis, axis) == 0.0) fail(a[1].location, "rotation axis is zero");
        current_ = current_ * Transform::rotate(a[0].value, axis);
        break;
      }
      case ast::Keyword::push:
        stack_.push_back(current_);
        pushLocations_.push_back(command.location);
        break;
      case ast::Keyword::pop:
        if (stack_.empty()) fail(command.location, "`pop` without a matching `push`");
        current_ = stack_.back();
        stack_.pop_back();
        pushLocations_.pop_back();
        break;
      case ast::Keyword::identityAffine: current_ = Transform(); break;
      case ast::Keyword::background: settings.background = vec3(a, 0); break;
      case ast::Keyword::globalAmbient: settings.globalAmbient = vec3(a, 0); break;
      case ast::Keyword::ambient: material.ambient = vec3(a, 0); break;
      case ast::Keyword::diffuse: material.diffuse = vec3(a, 0); break;
      case ast::Keyword::specular: material.specular = vec3(a, 0); break;
      case ast::Keyword::emissive: material.emissive = vec3(a, 0); break;
      case ast::Keyword::exponent:
        warn(command.location, "`exponent` is not Hill's keyword (his parser rejects it); "
                               "hillray reads it as `specularExponent`");
        [[fallthrough]];
      case ast::Keyword::specularExponent: material.specularExponent = a[0].value; break;
      case ast::Keyword::cube: addShape(cube_, command.location); break;
      case ast::Keyword::sphere: addShape(sphere_, command.location); break;
    }
  }

  void addShape(const std::shared_ptr<const Shape>& shape, const SourceLocation& location) {
    evaluation_.scene.objects.push_back(
        SceneObject{shape, current_, material_, provenanceOf(location)});
  }

  void warn(const SourceLocation& location, std::string message) {
    evaluation_.warnings.push_back(Diagnostic{Severity::warning, location, std::move(message), {}});
  }

  static std::string describe(const SourceLocation& location) {
    return (location.file ? location.file->name : std::string("<input>")) + ":" +
           std::to_string(location.line) + ":" + std::to_string(location.column);
  }

  Evaluation evaluation_;
  Transform current_;
  std::vector<Transform> stack_;
  std::vector<SourceLocation> pushLocations_;
  Material material_;
  std::map<std::string, const ast::Definition*, std::less<>> definitions_;
  std::vector<std::string> useChain_;
  const std::shared_ptr<const Shape> cube_ = std::make_shared<Cube>();
  const std::shared_ptr<const Shape> sphere_ = std::make_shared<Sphere>();
};

}  // namespace

Evaluation evaluate(const ast::Program& program) { return Interpreter().run(program); }

}  // namespace hillray
