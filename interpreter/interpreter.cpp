#include "interpreter/interpreter.hpp"

#include "grammar/did_you_mean.hpp"
#include "grammar/parser.hpp"
#include "interpreter/boolean_assembler.hpp"
#include "interpreter/environment.hpp"
#include "interpreter/evaluation_limits.hpp"
#include "interpreter/expression_evaluator.hpp"
#include "interpreter/file_search.hpp"
#include "interpreter/mesh_files/mesh_library.hpp"
#include "interpreter/strip_file_reader.hpp"
#include "interpreter/texture_warnings.hpp"
#include "image/image_io.hpp"
#include "render/ray_tree_budget.hpp"
#include "render/shapes/convex_polyhedron.hpp"
#include "render/shapes/cube.hpp"
#include "render/shapes/plane.hpp"
#include "render/shapes/platonic_solids.hpp"
#include "render/shapes/sphere.hpp"
#include "render/shapes/square.hpp"
#include "render/shapes/tapered_cylinder.hpp"
#include "render/shapes/tapered_tube.hpp"
#include "render/shapes/teapot.hpp"
#include "render/shapes/torus.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cfloat>
#include <map>
#include <memory>
#include <new>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <tuple>

namespace hillray {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void fail(const SourceLocation& location, std::string message,
                       std::vector<std::string> notes = {}) {
  throw SourceError(Diagnostic{Severity::error, location, std::move(message), std::move(notes)});
}

std::string describe(const SourceLocation& location) {
  return (location.file ? location.file->name : std::string("<input>")) + ":" +
         std::to_string(location.line) + ":" + std::to_string(location.column);
}

Provenance provenanceOf(const SourceLocation& location) {
  return Provenance{location.file ? location.file->name : std::string(),
                    static_cast<int>(location.line), static_cast<int>(location.column)};
}

// The directory a file named in a statement is looked for first: that of the file holding it.
fs::path directoryOf(const SourceLocation& location) {
  if (location.file == nullptr) return fs::path(".");
  const fs::path parent = fs::path(location.file->name).parent_path();
  return parent.empty() ? fs::path(".") : parent;
}

// Decimal steps (0 to 1 step .1) must reach their end although (1 - 0) / .1 rounds to
// 9.999999999999998: an iteration count within a few ulps of a whole number is that number.
constexpr double loopCountRoundingUlps = 8.0;

using LocationKey = std::tuple<const SourceFile*, std::uint32_t, std::uint32_t>;
LocationKey keyOf(const SourceLocation& location) {
  return {location.file, location.line, location.column};
}

// The shapes a keyword makes without arguments: the keyword, the kind of shape it makes and
// how. Each is made once per evaluation, when first named, and that one instance serves every
// object that names it. (taperedCylinder takes an argument and is made each time; box places
// the cube; the polyhedron and mesh statements make theirs from their own data.)
struct GenericShape {
  ast::Keyword keyword;
  ShapeKind kind;
  std::shared_ptr<const Shape> (*make)(const EvaluationOptions& options);
};

template <class ShapeType>
std::shared_ptr<const Shape> makeDefault(const EvaluationOptions&) {
  return std::make_shared<const ShapeType>();
}
// (Two functions rather than a template on the radius: clang before 18 takes no double as a
// template argument.)
std::shared_ptr<const Shape> makeCylinder(const EvaluationOptions&) {
  return std::make_shared<const TaperedCylinder>(1.0, ShapeKind::cylinder);
}
std::shared_ptr<const Shape> makeCone(const EvaluationOptions&) {
  return std::make_shared<const TaperedCylinder>(0.0, ShapeKind::cone);
}
template <std::shared_ptr<const ConvexPolyhedron> (*Make)()>
std::shared_ptr<const Shape> makeBuiltIn(const EvaluationOptions&) {
  return Make();
}
std::shared_ptr<const Shape> makeTeapotShape(const EvaluationOptions& options) {
  return makeTeapot(options.teapotTessellation);
}

constexpr auto genericShapeTable = std::to_array<GenericShape>({
    {ast::Keyword::cube, ShapeKind::cube, makeDefault<Cube>},
    {ast::Keyword::sphere, ShapeKind::sphere, makeDefault<Sphere>},
    {ast::Keyword::cylinder, ShapeKind::cylinder, makeCylinder},
    {ast::Keyword::cone, ShapeKind::cone, makeCone},
    {ast::Keyword::square, ShapeKind::square, makeDefault<Square>},
    {ast::Keyword::plane, ShapeKind::plane, makeDefault<Plane>},
    {ast::Keyword::torus, ShapeKind::torus, makeDefault<Torus>},
    {ast::Keyword::teapot, ShapeKind::teapot, makeTeapotShape},
    {ast::Keyword::tetrahedron, ShapeKind::tetrahedron, makeBuiltIn<makeTetrahedron>},
    {ast::Keyword::octahedron, ShapeKind::octahedron, makeBuiltIn<makeOctahedron>},
    {ast::Keyword::dodecahedron, ShapeKind::dodecahedron, makeBuiltIn<makeDodecahedron>},
    {ast::Keyword::icosahedron, ShapeKind::icosahedron, makeBuiltIn<makeIcosahedron>},
    {ast::Keyword::buckyball, ShapeKind::buckyball, makeBuiltIn<makeBuckyball>},
    {ast::Keyword::diamond, ShapeKind::diamond, makeBuiltIn<makeDiamond>},
});

class Interpreter {
 public:
  Interpreter(const EvaluationOptions& options, FileSearch files)
      : options_(options), files_(std::move(files)), meshes_(files_), booleans_(evaluation_.scene.objects) {}

  Evaluation run(const ast::Program& program) {
    // The main file counts as included, so that a file including it back is a cycle.
    for (const auto& file : program.files) {
      std::error_code error;
      if (fs::is_regular_file(file->name, error)) {
        includeChain_.push_back(fs::weakly_canonical(file->name, error));
        recordFileRead(file->name);
      }
    }
    for (const auto& [name, value] : options_.predefinedNames) environment_.fix(name, value);
    try {
      runBlock(program.statements);
    } catch (const SourceError& error) {
      throw withContext(error, program);
    }
    booleans_.finish();
    if (!stack_.empty()) {
      warn(pushLocations_.back(), "`push` is never popped (" + std::to_string(stack_.size()) +
                                      " left on the stack at the end of the scene)");
    }
    warnAboutThresholds();
    warnAboutRayTrees();
    textureWarnings_.sceneFinished(evaluation_.scene);
    for (const Diagnostic& warning : meshes_.warnings()) evaluation_.warnings.push_back(warning);
    for (const auto& file : meshes_.warnedFiles()) evaluation_.dataFiles.push_back(file);
    for (const auto& [name, definition] : definitions_) {
      if (!definition.used) warn(definition.node->nameLocation, quotedText(name) + " is defined but never used");
    }
    return std::move(evaluation_);
  }

 private:
  // A `use` or `include` whose statements are running: the chain an error notes.
  struct ContextFrame {
    ContextNote::Kind kind;
    std::string name;  // of the definition a `use` runs
    SourceLocation location;
  };

  // The error with the chain of running `use` and `include` statements as its context (as
  // context_ was when it was thrown: frames are popped only on the way out of a statement that
  // succeeded), and with the file it points into kept alive: that of an included program,
  // about to be destroyed with the evaluation, or of the main one, which may be gone by the
  // time the error is caught.
  SourceError withContext(const SourceError& error, const ast::Program& program) const {
    // Innermost first; in a longer chain than maxContextNotes, the innermost ones, a note of how
    // many are left out, and the outermost (the statement of the scene file itself).
    const auto noteOf = [](const ContextFrame& frame) {
      return ContextNote{frame.kind, frame.name,
                         frame.location.file ? frame.location.file->name : "",
                         frame.location.line, frame.location.column};
    };
    std::vector<ContextNote> notes;
    const std::size_t count = context_.size();
    const std::size_t innermost = count > maxContextNotes ? maxContextNotes - 2 : count;
    for (std::size_t k = 0; k < innermost; ++k) notes.push_back(noteOf(context_[count - 1 - k]));
    if (count > maxContextNotes) {
      ContextNote omitted;
      omitted.kind = ContextNote::Kind::omitted;
      omitted.omittedSteps = count - innermost - 1;
      notes.push_back(std::move(omitted));
      notes.push_back(noteOf(context_.front()));
    }
    std::vector<Diagnostic> diagnostics = error.diagnostics();
    for (Diagnostic& diagnostic : diagnostics) {
      diagnostic.context.insert(diagnostic.context.end(), notes.begin(), notes.end());
    }
    std::shared_ptr<const SourceFile> file = error.file();
    const auto findOwner = [&](const ast::Program& owner) {
      for (const auto& owned : owner.files) {
        if (owned.get() == diagnostics.front().location.file) file = owned;
      }
    };
    if (!file) findOwner(program);
    for (const auto& included : evaluation_.includedPrograms) {
      if (!file) findOwner(*included);
    }
    return SourceError(std::move(diagnostics), std::move(file));
  }

  void recordFileRead(const fs::path& path) {
    const fs::path normal = fs::absolute(path).lexically_normal();
    if (filesRecorded_.insert(normal).second) evaluation_.filesRead.push_back(path);
  }

  struct DefinitionEntry {
    const ast::Definition* node;
    bool used = false;
    bool active = false;  // its body is running: a `use` of it now recurses (O(1) to check)
  };

  // ---- statements -------------------------------------------------------------------------

  void runBlock(const ast::Block& statements) {
    for (const ast::Statement& statement : statements) {
      if (++statementsExecuted_ > options_.limits.statementsExecuted) failTooMuchWork(statement);
      try {
        ast::visit([this](const auto& node) { run(node); }, statement);
      } catch (const std::bad_alloc&) {
        failOutOfMemory(statement);  // the innermost statement: the one that was being run
      }
    }
  }

  // Memory ran out below every limit (a machine with little of it): an error at the statement,
  // saying how much the scene holds so far.
  [[noreturn]] void failOutOfMemory(const ast::Statement& statement) {
    const SourceLocation where = ast::visit([](const auto& node) { return node.location; }, statement);
    fail(where, "out of memory evaluating this statement (the scene holds " + std::to_string(objectCount_) +
                    " objects, " + std::to_string(stack_.size()) + " pushed transforms)");
  }

  void runScopedBlock(const ast::Block& statements) {
    const Environment::ScopeGuard scope(environment_);
    runBlock(statements);
  }

  [[noreturn]] void failTooMuchWork(const ast::Statement& statement) {
    const SourceLocation where =
        ast::visit([](const auto& node) { return node.location; }, statement);
    fail(where, "the scene executes more than " + std::to_string(options_.limits.statementsExecuted) +
                    " statements (a loop that runs away?)");
  }

  void run(const ast::Definition& definition) {
    const auto [it, inserted] = definitions_.try_emplace(definition.name, DefinitionEntry{&definition});
    if (!inserted) {
      fail(definition.nameLocation, quotedText(definition.name) + " is already defined",
           {"note: first defined at " + describe(it->second.node->nameLocation)});
    }
  }

  void run(const ast::Use& use) {
    const auto it = definitions_.find(use.name);
    if (it == definitions_.end()) {
      std::vector<std::string_view> names;
      for (const auto& [name, entry] : definitions_) names.push_back(name);
      std::vector<std::string> notes;
      addDidYouMean(notes, use.name, names, "names");
      fail(use.location, quotedText(use.name) + " is not defined", std::move(notes));
    }
    DefinitionEntry& entry = it->second;
    const ast::Definition& definition = *entry.node;
    entry.used = true;
    if (entry.active) {
      std::string chain;
      for (const std::string& name : useChain_) chain += shownText(name) + " -> ";
      fail(use.location, "`use " + shownText(use.name) + "` recurses: " + chain + shownText(use.name));
    }
    if (useChain_.size() >= limits::maxUseDepth) {
      fail(use.location, "`use` nested more than " + std::to_string(limits::maxUseDepth) + " deep");
    }
    if (use.arguments.size() != definition.parameters.size()) {
      fail(use.location, quotedText(use.name) + " takes " + std::to_string(definition.parameters.size()) +
                             " argument" + (definition.parameters.size() == 1 ? "" : "s") +
                             ", given " + std::to_string(use.arguments.size()),
           {"note: " + quotedText(use.name) + " is defined at " + describe(definition.nameLocation)});
    }
    std::vector<double> values;
    for (const ast::Expression& argument : use.arguments) values.push_back(number(argument));
    const Environment::ScopeGuard scope(environment_);
    for (size_t i = 0; i < values.size(); ++i) environment_.bind(definition.parameters[i].name, values[i]);
    useChain_.push_back(use.name);
    context_.push_back(ContextFrame{ContextNote::Kind::use, use.name, use.location});
    entry.active = true;
    runBlock(definition.body);
    entry.active = false;
    context_.pop_back();
    useChain_.pop_back();
  }

  void run(const ast::Let& let) { environment_.bind(let.name, number(let.value)); }

  void run(const ast::Repeat& repeat) {
    const double from = number(repeat.from);
    const double to = number(repeat.to);
    const double step = repeat.step ? number(*repeat.step) : 1.0;
    if (step == 0.0) fail(repeat.step->location, "`repeat` step must not be 0");
    double span = (to - from) / step;
    if (span < 0.0) return;  // runs no time, as a for loop whose end is behind it
    const double nearest = std::round(span);
    if (std::abs(span - nearest) <= loopCountRoundingUlps * DBL_EPSILON * std::max(1.0, span)) {
      span = nearest;
    }
    const double iterations = std::floor(span) + 1.0;
    for (double k = 0; k < iterations; ++k) {
      if (++statementsExecuted_ > options_.limits.statementsExecuted) {
        fail(repeat.location, "`repeat` runs more than " +
                                  std::to_string(options_.limits.statementsExecuted) + " times");
      }
      const Environment::ScopeGuard scope(environment_);
      environment_.bind(repeat.variable, from + k * step);
      runBlock(repeat.body);
    }
  }

  void run(const ast::If& conditional) {
    if (number(conditional.condition) != 0.0) runScopedBlock(conditional.thenBody);
    else runScopedBlock(conditional.elseBody);
  }

  void run(const ast::Include& include) {
    const fs::path path =
        findFile(include.path, directoryOf(include.location), files_, include.pathLocation, includedFile);
    recordFileRead(path);
    std::error_code ignored;
    const fs::path identity = fs::weakly_canonical(path, ignored);
    for (const fs::path& active : includeChain_) {
      if (active == identity) {
        fail(include.location, quotedText("include \"" + include.path + "\"") + " includes itself (an include cycle)");
      }
    }
    if (includeChain_.size() >= limits::maxIncludeDepth) {
      fail(include.location, "`include` nested more than " + std::to_string(limits::maxIncludeDepth) + " deep");
    }
    if (++includesExecuted_ > limits::maxIncludes) {
      fail(include.location, "the scene executes more than " + std::to_string(limits::maxIncludes) +
                                 " `include` statements");
    }
    context_.push_back(ContextFrame{ContextNote::Kind::include, "", include.location});
    const std::shared_ptr<const ast::Program> program = includedProgram(include, path, identity.empty() ? path : identity);
    includeChain_.push_back(identity);
    runBlock(program->statements);
    includeChain_.pop_back();
    context_.pop_back();
  }

  // The file's program, read and parsed the first time it is included and kept (with its
  // definitions) as long as the evaluation; the same program again for each later include.
  std::shared_ptr<const ast::Program> includedProgram(const ast::Include& include, const fs::path& path,
                                                      const fs::path& identity) {
    if (const auto known = includedByIdentity_.find(identity); known != includedByIdentity_.end()) {
      return known->second;
    }
    // Refused before the file is read when its size says so; counted again once read (files
    // of /proc claim 0 bytes).
    std::error_code sizeError;
    const std::uintmax_t claimed = fs::file_size(path, sizeError);
    if (!sizeError && includedBytes_ + claimed > options_.limits.includedBytes) failTooMuchIncluded(include);
    std::shared_ptr<const ast::Program> program;
    try {
      program = std::make_shared<const ast::Program>(parseFile(path));
    } catch (const SourceError& error) {
      if (error.diagnostic().location.file != nullptr) throw;
      // The file could not be read (a directory, a file of /proc, ...): say which statement.
      Diagnostic located = error.diagnostic();
      located.location = include.pathLocation;
      throw SourceError(std::move(located));
    }
    for (const auto& file : program->files) includedBytes_ += file->text.size();
    if (includedBytes_ > options_.limits.includedBytes) failTooMuchIncluded(include);
    evaluation_.includedPrograms.push_back(program);
    includedByIdentity_.emplace(identity, program);
    return program;
  }

  [[noreturn]] void failTooMuchIncluded(const ast::Include& include) {
    fail(include.location, "the files included add up to more than " + std::to_string(options_.limits.includedBytes) +
                               " bytes (each file counted once)");
  }

  void run(const ast::Mesh& mesh) {
    std::shared_ptr<const TriangleMesh> shape;
    try {
      shape = meshes_.load(mesh.path, directoryOf(mesh.location), mesh.pathLocation);
    } catch (const SourceError& error) {
      if (error.diagnostic().location.file == mesh.location.file) throw;
      // An error inside the mesh file: say which statement read it.
      Diagnostic located = error.diagnostic();
      located.notes.push_back("note: the mesh was named at " + describe(mesh.pathLocation));
      throw SourceError(std::move(located), error.file());
    }
    recordFileRead(meshes_.filesFound().back());
    addShape(std::move(shape), mesh.location);
  }

  // The strip's points from its file (read once per file, by canonical path), extruded.
  void run(const ast::Extrude& extrude) {
    const fs::path path =
        findFile(extrude.path, directoryOf(extrude.location), files_, extrude.pathLocation, extrudeFile);
    recordFileRead(path);
    std::error_code error;
    const fs::path canonical = fs::weakly_canonical(path, error);
    const std::string key = error ? path.lexically_normal().string() : canonical.string();
    std::shared_ptr<const TriangleMesh>& shape = extrusions_[key];
    if (!shape) {
      try {
        ExtrusionFile file = readExtrusionFile(path, extrude.pathLocation);
        shape = std::move(file.shape);
        if (!file.warnings.empty()) evaluation_.dataFiles.push_back(std::move(file.file));
        for (Diagnostic& warning : file.warnings) evaluation_.warnings.push_back(std::move(warning));
      } catch (const SourceError& failure) {
        extrusions_.erase(key);
        if (failure.diagnostic().location.file == extrude.location.file) throw;
        // An error inside the point file: say which statement read it.
        Diagnostic located = failure.diagnostic();
        located.notes.push_back("note: the points were named at " + describe(extrude.pathLocation));
        throw SourceError(std::move(located), failure.file());
      }
    }
    addShape(shape, extrude.location);
  }

  void run(const ast::MakePixmap& pixmap) {
    const double index = number(pixmap.index);
    if (index < 1 || index != std::floor(index) || index > 1e6) {
      fail(pixmap.index.location, "a pixmap index is a whole number from 1 (texture n uses pixmap n)");
    }
    const fs::path path =
        findFile(pixmap.path, directoryOf(pixmap.location), files_, pixmap.pathLocation, pixmapFile);
    std::shared_ptr<const Image> picture;
    try {
      Image image = readImage(path);
      image.alpha.clear();  // pictures are opaque (docs/language.md)
      picture = std::make_shared<const Image>(std::move(image));
    } catch (const std::exception& error) {
      fail(pixmap.pathLocation, "pixmap file `" + pixmap.path + "` (" + path.string() +
                                    ") cannot be read as a picture: " + error.what());
    }
    recordFileRead(path);
    std::vector<Pixmap>& pixmaps = evaluation_.scene.pixmaps;
    const int whole = static_cast<int>(index);
    std::erase_if(pixmaps, [whole](const Pixmap& p) { return p.index == whole; });
    pixmaps.push_back(Pixmap{whole, path.string(), std::move(picture)});
  }

  void run(const ast::BackgroundImage& statement) {
    const fs::path path = findFile(statement.path, directoryOf(statement.location), files_,
                                   statement.pathLocation, backgroundImageFile);
    try {
      Image image = readImage(path);
      image.alpha.clear();  // pictures are opaque (docs/language.md)
      evaluation_.scene.settings.backgroundImage = std::make_shared<const Image>(std::move(image));
    } catch (const std::exception& error) {
      fail(statement.pathLocation, "backgroundImage file `" + statement.path + "` (" +
                                       path.string() + ") cannot be read as a picture: " +
                                       error.what());
    }
    evaluation_.scene.settings.backgroundImagePath = path.string();
    recordFileRead(path);
  }

  void run(const ast::Polyhedron& polyhedron) {
    if (polyhedron.faces.size() > limits::maxPolyhedronFaces) {
      fail(polyhedron.faces[limits::maxPolyhedronFaces].location,
           "a polyhedron may have at most " + std::to_string(limits::maxPolyhedronFaces) +
               " faces; this one has " + std::to_string(polyhedron.faces.size()));
    }
    std::vector<HalfSpace> halfSpaces;
    for (const ast::PolyhedronFace& face : polyhedron.faces) {
      const Vec3 normal = vec3(face.arguments, 0);
      const Point3 point = vec3(face.arguments, 3);
      if (glm::dot(normal, normal) == 0.0) fail(face.location, "a face's normal must not be zero");
      halfSpaces.push_back(HalfSpace{normal, glm::dot(normal, point)});
    }
    try {
      addShape(std::make_shared<ConvexPolyhedron>(ShapeKind::polyhedron, std::move(halfSpaces)),
               polyhedron.location);
    } catch (const std::invalid_argument& error) {
      fail(polyhedron.location, std::string("this polyhedron is not a bounded convex solid: ") + error.what());
    }
  }

  void run(const ast::BooleanBlock& block) {
    booleans_.openBlock(booleanOf(block.operation), block.location, provenanceOf(block.location));
    runScopedBlock(block.body);
    booleans_.closeBlock(block.location);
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
          const double angle = number(setting.arguments[0]);
          if (!(angle > 0.0 && angle < 180.0)) {
            fail(setting.arguments[0].location, "viewAngle must lie strictly between 0 and 180 degrees");
          }
          spec.viewAngleDegrees = angle;
          break;
        }
      }
    }
    // The camera normalises look - eye through its squared length, so that square must be a
    // finite nonzero double: eye and look at most about 1.3e154 apart (the square root of the
    // largest double) and at least about 1.6e-162 (of the smallest subnormal).
    const Vec3 view = spec.look - spec.eye;
    if (!std::isfinite(view.x) || !std::isfinite(view.y) || !std::isfinite(view.z)) {
      fail(camera.location, "camera eye and look are too far apart: look - eye overflows a double "
                            "(every camera ray would be NaN)");
    }
    if (!std::isfinite(glm::dot(view, view))) {
      fail(camera.location, "camera eye and look are too far apart: the square of their distance "
                            "overflows a double (they may be at most about 1e154 apart)");
    }
    if (view == Vec3(0.0)) fail(camera.location, "camera eye and look are the same point");
    if (glm::dot(view, view) == 0.0) {
      fail(camera.location, "camera eye and look are too close together: the square of their "
                            "distance underflows a double (they must be at least about 1e-162 apart)");
    }
    const Vec3 side = glm::cross(spec.up, view);
    if (!std::isfinite(side.x) || !std::isfinite(side.y) || !std::isfinite(side.z) ||
        !std::isfinite(glm::dot(side, side))) {
      fail(camera.location, "camera up and the direction of view are too large: their cross "
                            "product overflows a double");
    }
    if (glm::dot(side, side) == 0.0) {
      fail(camera.location, "camera up is zero or parallel to the direction of view");
    }
    evaluation_.scene.camera = spec;
  }

  void run(const ast::Command& command) {
    const std::vector<ast::Expression>& a = command.arguments;
    Material& material = material_;
    SceneSettings& settings = evaluation_.scene.settings;
    switch (command.keyword) {
      case ast::Keyword::light:
        evaluation_.scene.lights.push_back(PointLight{vec3(a, 0), vec3(a, 3)});
        break;
      case ast::Keyword::translate:
        current_ = current_ * Transform::translate(vec3(a, 0));
        checkPlacement(current_, command.location, "translate");
        break;
      case ast::Keyword::scale: {
        const Vec3 factors = vec3(a, 0);
        for (int axis = 0; axis < 3; ++axis) {
          if (factors[axis] == 0.0) fail(a[axis].location, "scale factor 0 flattens everything after it");
        }
        current_ = current_ * Transform::scale(factors);
        checkPlacement(current_, command.location, "scale");
        break;
      }
      case ast::Keyword::rotate: {
        const double angle = number(a[0]);
        const Vec3 axis = vec3(a, 1);
        if (glm::dot(axis, axis) == 0.0) fail(a[1].location, "rotation axis is zero");
        current_ = current_ * Transform::rotate(angle, axis);
        checkPlacement(current_, command.location, "rotate");
        break;
      }
      case ast::Keyword::push:
        if (stack_.size() >= limits::maxPushDepth) {
          fail(command.location, "more than " + std::to_string(limits::maxPushDepth) +
                                     " transforms pushed and not popped (a `push` without its `pop`?)");
        }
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
      case ast::Keyword::minReflectivity: settings.minReflectivity = number(a[0]); break;
      case ast::Keyword::minTransparency: settings.minTransparency = number(a[0]); break;
      case ast::Keyword::maxRecursionDepth:
        settings.maxRecursionDepth = wholeNumber(a[0], 0, maxRecursionDepthLimit, "maxRecursionDepth");
        break;
      case ast::Keyword::ambient: material.ambient = vec3(a, 0); break;
      case ast::Keyword::diffuse: material.diffuse = vec3(a, 0); break;
      case ast::Keyword::specular: material.specular = vec3(a, 0); break;
      case ast::Keyword::emissive: material.emissive = vec3(a, 0); break;
      case ast::Keyword::exponent:
        warn(command.location, "`exponent` is not Hill's keyword (his parser rejects it); "
                               "hillray reads it as `specularExponent`");
        [[fallthrough]];
      case ast::Keyword::specularExponent: {
        const double exponent = number(a[0]);
        if (exponent < 0.0) {
          fail(a[0].location, "specularExponent must not be negative: the highlight max(0, n.h)^e "
                              "would be infinite where n.h is 0");
        }
        material.specularExponent = exponent;
        break;
      }
      case ast::Keyword::reflectivity:
        material.reflectivity = unitFraction(a[0], "reflectivity");
        reflectivityLocation_ = command.location;
        break;
      case ast::Keyword::transparency:
        material.transparency = unitFraction(a[0], "transparency");
        transparencyLocation_ = command.location;
        break;
      case ast::Keyword::speedOfLight: {
        const double speed = number(a[0]);
        if (!(speed > 0.0)) fail(a[0].location, "speedOfLight must be positive (index of refraction = 1/speedOfLight)");
        material.speedOfLight = speed;
        break;
      }
      case ast::Keyword::specularFraction:
        material.specularFraction = number(a[0]);
        warnCookTorrance(command.location, "specularFraction");
        break;
      case ast::Keyword::surfaceRoughness:
        material.surfaceRoughness = number(a[0]);
        warnCookTorrance(command.location, "surfaceRoughness");
        break;
      case ast::Keyword::texture:
        material.texture = wholeNumber(a[0], -1'000'000, 1'000'000, "texture");
        textureWarnings_.textureStatement(material.texture, a[0].location);
        break;
      case ast::Keyword::parameters: runParameters(command); break;
      case ast::Keyword::defaultMaterials:
        material = Material();
        reflectivityLocation_ = transparencyLocation_ = SourceLocation{};
        textureWarnings_.materialReset();
        break;
      case ast::Keyword::cube:
      case ast::Keyword::sphere:
      case ast::Keyword::cylinder:
      case ast::Keyword::cone:
      case ast::Keyword::square:
      case ast::Keyword::plane:
      case ast::Keyword::torus:
      case ast::Keyword::teapot:
      case ast::Keyword::tetrahedron:
      case ast::Keyword::octahedron:
      case ast::Keyword::dodecahedron:
      case ast::Keyword::icosahedron:
      case ast::Keyword::buckyball:
      case ast::Keyword::diamond:
        addShape(genericShape(command.keyword), command.location);
        break;
      case ast::Keyword::taperedCylinder: {
        const double s = number(a[0]);
        if (!(s >= 0.0)) fail(a[0].location, "the small radius of a taperedCylinder must not be negative");
        addShape(std::make_shared<TaperedCylinder>(s), command.location);
        break;
      }
      case ast::Keyword::taperedTube: {
        const double s = number(a[0]);
        const double w = number(a[1]);
        if (!(s > 0.0)) fail(a[0].location, "the small radius of a taperedTube must be positive");
        if (!(w > 0.0 && w < std::min(1.0, s))) {
          fail(a[1].location, "a taperedTube's thickness must lie strictly between 0 and the smaller "
                              "of its radii (1 and " + formatNumber(s) + ")");
        }
        addShape(std::make_shared<TaperedTube>(s, w), command.location);
        break;
      }
      case ast::Keyword::box: runBox(command); break;
      case ast::Keyword::unionOf:
        booleans_.openPrefix(BooleanOperation::unionOf, command.location, provenanceOf(command.location));
        break;
      case ast::Keyword::intersectionOf:
        booleans_.openPrefix(BooleanOperation::intersectionOf, command.location, provenanceOf(command.location));
        break;
      case ast::Keyword::differenceOf:
        booleans_.openPrefix(BooleanOperation::differenceOf, command.location, provenanceOf(command.location));
        break;
    }
  }

  void runParameters(const ast::Command& command) {
    const std::vector<ast::Expression>& a = command.arguments;
    if (a.empty()) fail(command.location, "`parameters` expects a count and that many numbers");
    const int count = wholeNumber(a[0], 0, static_cast<int>(a.size()), "the parameter count");
    if (static_cast<size_t>(count) + 1 != a.size()) {
      fail(a[0].location, "`parameters " + std::to_string(count) + "` is followed by " +
                              std::to_string(a.size() - 1) + " numbers");
    }
    material_.textureParameters.clear();
    for (size_t i = 1; i < a.size(); ++i) material_.textureParameters.push_back(number(a[i]));
    textureWarnings_.parametersStatement(command.location);
  }

  void runBox(const ast::Command& command) {
    const Point3 corner0 = vec3(command.arguments, 0);
    const Point3 corner1 = vec3(command.arguments, 3);
    const Vec3 halfSize = 0.5 * glm::abs(corner1 - corner0);
    for (int axis = 0; axis < 3; ++axis) {
      if (halfSize[axis] == 0.0) fail(command.arguments[axis].location, "this box is flat: two corners share a coordinate");
    }
    // The generic cube spans [-1, 1]: scale it to the half size and move it to the centre.
    const Transform placement =
        Transform::translate(0.5 * (corner0 + corner1)) * Transform::scale(halfSize);
    checkPlacement(current_ * placement, command.location, "box");
    addShape(genericShape(ast::Keyword::cube), command.location, current_ * placement);
  }

  // A transform the tracer cannot honour is refused where it is made (docs/language.md):
  // entries overflowed to infinity (or the inverse's, when scales multiplied below the
  // smallest double), or a squash beyond maxPlacementCondition (render/transform.hpp).
  void checkPlacement(const Transform& transform, const SourceLocation& location, const char* what) {
    if (!transform.isFinite()) {
      fail(location, std::string("after this `") + what +
                         "` the transform is not finite: its scales multiply past the largest "
                         "double (about 1.8e308) or below the smallest (about 2.2e-308)");
    }
    const double condition = transform.conditionBound();
    if (!(condition <= maxPlacementCondition)) {
      std::ostringstream message;
      message.precision(3);
      message << "after this `" << what << "` the transform stretches one direction about "
              << condition << " times more than another; hillray places objects only up to "
              << maxPlacementCondition << " (2^40), beyond which rounding in the object's own "
              << "space is as large as the flattened object (a thin sheet would shadow itself "
              << "or vanish)";
      fail(location, message.str());
    }
  }

  // ---- objects ------------------------------------------------------------------------------

  void addShape(std::shared_ptr<const Shape> shape, const SourceLocation& location) {
    addShape(std::move(shape), location, current_);
  }

  void addShape(std::shared_ptr<const Shape> shape, const SourceLocation& location,
                const Transform& worldFromObject) {
    if (++objectCount_ > options_.limits.objects) {
      fail(location, "the scene makes more than " + std::to_string(options_.limits.objects) + " objects");
    }
    noteThresholdUse();
    textureWarnings_.objectMade(material_, shape->kind(), location);
    booleans_.add(SceneObject{std::move(shape), worldFromObject, material_, provenanceOf(location), {}, {}});
  }

  // The one instance of the keyword's shape (genericShapeTable), made when first named.
  std::shared_ptr<const Shape> genericShape(ast::Keyword keyword) {
    for (const GenericShape& entry : genericShapeTable) {
      if (entry.keyword != keyword) continue;
      std::shared_ptr<const Shape>& slot = genericShapes_[static_cast<std::size_t>(entry.kind)];
      if (!slot) {
        slot = entry.make(options_);
        if (slot->kind() != entry.kind) throw std::logic_error("genericShapeTable: wrong kind");
      }
      return slot;
    }
    throw std::logic_error("genericShapeTable: no shape for this keyword");
  }

  static BooleanOperation booleanOf(ast::BooleanOperation operation) {
    switch (operation) {
      case ast::BooleanOperation::unionOf: return BooleanOperation::unionOf;
      case ast::BooleanOperation::intersectionOf: return BooleanOperation::intersectionOf;
      case ast::BooleanOperation::differenceOf: return BooleanOperation::differenceOf;
    }
    return BooleanOperation::unionOf;
  }

  // ---- numbers ------------------------------------------------------------------------------

  double number(const ast::Expression& expression) const {
    return evaluateExpression(expression, environment_);
  }

  Vec3 vec3(const std::vector<ast::Expression>& arguments, size_t first) const {
    return Vec3(number(arguments[first]), number(arguments[first + 1]), number(arguments[first + 2]));
  }

  int wholeNumber(const ast::Expression& expression, int lowest, int highest, const std::string& what) const {
    const double value = number(expression);
    if (value != std::floor(value) || value < lowest || value > highest) {
      fail(expression.location, what + " must be a whole number from " + std::to_string(lowest) +
                                    " to " + std::to_string(highest));
    }
    return static_cast<int>(value);
  }

  double unitFraction(const ast::Expression& expression, const std::string& what) const {
    const double value = number(expression);
    if (!(value >= 0.0 && value <= 1.0)) fail(expression.location, what + " must lie between 0 and 1");
    return value;
  }

  // ---- warnings -----------------------------------------------------------------------------

  void warn(const SourceLocation& location, std::string message) {
    evaluation_.warnings.push_back(Diagnostic{Severity::warning, location, std::move(message), {}});
  }

  // Hill's Cook-Torrance parameters are read and kept, but neither hillray nor POV-Ray shades
  // with them: one warning per statement (a loop runs it many times).
  void warnCookTorrance(const SourceLocation& location, const char* keyword) {
    if (!cookTorranceWarned_.insert(keyOf(location)).second) return;
    warn(location, std::string("`") + keyword +
                       "` (Cook-Torrance, Hill ch. 8) is read but not rendered: hillray shades "
                       "with Phong-Blinn highlights (specular, specularExponent), as POV-Ray does");
  }

  // Remembers which reflectivity/transparency statements objects were made under, to warn at
  // the end (when the thresholds are final) about those no secondary ray will be traced for.
  void noteThresholdUse() {
    if (material_.reflectivity > 0.0 && reflectivityLocation_.file != nullptr) {
      reflectivityUses_.emplace(keyOf(reflectivityLocation_), std::pair(reflectivityLocation_, material_.reflectivity));
    }
    if (material_.transparency > 0.0 && transparencyLocation_.file != nullptr) {
      transparencyUses_.emplace(keyOf(transparencyLocation_), std::pair(transparencyLocation_, material_.transparency));
    }
    if (material_.reflectivity > 0.0 && material_.transparency > 0.0 &&
        reflectivityLocation_.file != nullptr && transparencyLocation_.file != nullptr) {
      const SourceLocation& later =
          keyOf(reflectivityLocation_) < keyOf(transparencyLocation_) ? transparencyLocation_ : reflectivityLocation_;
      branchingUses_.emplace(std::pair(keyOf(reflectivityLocation_), keyOf(transparencyLocation_)),
                             BranchingUse{later, material_.reflectivity, material_.transparency});
    }
  }

  void warnAboutThresholds() {
    const SceneSettings& settings = evaluation_.scene.settings;
    for (const auto& [key, use] : reflectivityUses_) {
      if (use.second <= settings.minReflectivity) {
        warn(use.first, "reflectivity " + formatNumber(use.second) + " is at or below minReflectivity " +
                            formatNumber(settings.minReflectivity) + ": no mirror rays will be traced for it");
      }
    }
    for (const auto& [key, use] : transparencyUses_) {
      if (use.second <= settings.minTransparency) {
        warn(use.first, "transparency " + formatNumber(use.second) + " is at or below minTransparency " +
                            formatNumber(settings.minTransparency) +
                            ": no refracted rays will be traced for it (its shadows are still lightened)");
      }
    }
  }

  // A material that both reflects and refracts with weights that stay above the cut-off makes
  // a ray tree that doubles at each level: warn when it can outgrow the tracer's budget.
  void warnAboutRayTrees() {
    const SceneSettings& settings = evaluation_.scene.settings;
    for (const auto& [key, use] : branchingUses_) {
      const double r = use.reflectivity > settings.minReflectivity ? use.reflectivity : 0.0;
      const double t = use.transparency > settings.minTransparency ? use.transparency : 0.0;
      const std::int64_t size = rayTreeSize(r, t, settings.maxRecursionDepth);
      if (size <= maxRaysPerCameraRay) continue;
      warn(use.location, "reflectivity " + formatNumber(use.reflectivity) + " with transparency " +
                             formatNumber(use.transparency) + " at maxRecursionDepth " +
                             std::to_string(settings.maxRecursionDepth) + " makes a ray tree of up to " +
                             formatNumber(double(size)) + " rays per camera ray; hillray traces at most " +
                             std::to_string(maxRaysPerCameraRay) +
                             ", sharing them by weight, and counts the rays it cuts (render --stats: ray budget)");
    }
  }

  static std::string formatNumber(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", value);
    return text;
  }

  // Hill's recursion depth is a small number; this bound keeps a typo from meaning "forever".
  static constexpr int maxRecursionDepthLimit = 64;

  const EvaluationOptions& options_;
  const FileSearch files_;
  Evaluation evaluation_;
  MeshLibrary meshes_;
  BooleanAssembler booleans_;
  Environment environment_;
  Transform current_;
  std::vector<Transform> stack_;
  std::vector<SourceLocation> pushLocations_;
  Material material_;
  SourceLocation reflectivityLocation_;
  SourceLocation transparencyLocation_;
  std::map<LocationKey, std::pair<SourceLocation, double>> reflectivityUses_;
  std::set<LocationKey> cookTorranceWarned_;
  std::map<LocationKey, std::pair<SourceLocation, double>> transparencyUses_;
  struct BranchingUse {
    SourceLocation location;  // the later of the two statements
    double reflectivity, transparency;
  };
  std::map<std::pair<LocationKey, LocationKey>, BranchingUse> branchingUses_;
  TextureWarnings textureWarnings_{evaluation_.warnings};
  std::map<std::string, DefinitionEntry, std::less<>> definitions_;
  std::vector<std::string> useChain_;
  std::vector<ContextFrame> context_;
  std::vector<fs::path> includeChain_;
  std::map<fs::path, std::shared_ptr<const ast::Program>> includedByIdentity_;
  std::size_t includesExecuted_ = 0;
  std::size_t includedBytes_ = 0;
  std::set<fs::path> filesRecorded_;  // Evaluation::filesRead, to keep each once
  std::size_t statementsExecuted_ = 0;
  std::size_t objectCount_ = 0;
  std::array<std::shared_ptr<const Shape>, shapeKindCount> genericShapes_;  // by ShapeKind
  std::map<std::string, std::shared_ptr<const TriangleMesh>> extrusions_;  // by canonical path
};

}  // namespace

Evaluation evaluate(const ast::Program& program, const EvaluationOptions& options) {
  const fs::path sceneDirectory =
      program.files.empty() ? fs::path(".") : directoryOf(SourceLocation{program.files.front().get(), 0, 0});
  FileSearch files{options.searchDirectories,
                   ReadPolicy::forScene(sceneDirectory, options.searchDirectories, options.readAccess)};
  return Interpreter(options, std::move(files)).run(program);
}

}  // namespace hillray
