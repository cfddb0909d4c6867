#include "cli/scene_json.hpp"

#include <charconv>
#include <cmath>
#include <string_view>

namespace hillray::cli {
namespace {

// A small JSON writer: values appended in order, commas placed by the writer.
class JsonWriter {
 public:
  std::string take() { return std::move(out_); }

  void beginObject() { open('{'); }
  void endObject() { close('}'); }
  void beginArray() { open('['); }
  void endArray() { close(']'); }

  void key(std::string_view name) {
    separate();
    string(name);
    out_ += ": ";
    afterKey_ = true;
  }

  template <typename Value>
  void field(std::string_view name, const Value& v) {
    key(name);
    value(v);
  }

  void value(double number) {
    separate();
    if (!std::isfinite(number)) {  // JSON has no infinities; the scene graph should hold none
      out_ += "null";
      return;
    }
    char text[32];
    const auto result = std::to_chars(text, text + sizeof text, number);
    out_.append(text, result.ptr);
  }
  void value(int number) { value(static_cast<double>(number)); }
  void value(const char* text) { value(std::string_view(text)); }
  void value(const std::string& text) { value(std::string_view(text)); }
  void value(std::string_view text) {
    separate();
    string(text);
  }
  void value(const Vec3& v) {
    beginArray();
    for (int i = 0; i < 3; ++i) value(v[i]);
    endArray();
  }

 private:
  void open(char bracket) {
    separate();
    out_ += bracket;
    first_.push_back(true);
  }
  void close(char bracket) {
    first_.pop_back();
    out_ += bracket;
  }
  void separate() {
    if (afterKey_) {
      afterKey_ = false;
      return;
    }
    if (!first_.empty()) {
      if (!first_.back()) out_ += ", ";
      first_.back() = false;
    }
  }
  void string(std::string_view text) {
    out_ += '"';
    for (const char c : text) {
      const auto byte = static_cast<unsigned char>(c);
      if (c == '"' || c == '\\') {
        out_ += '\\';
        out_ += c;
      } else if (byte < 0x20) {
        char escaped[8];
        std::snprintf(escaped, sizeof escaped, "\\u%04x", byte);
        out_ += escaped;
      } else {
        out_ += c;  // bytes >= 0x80 pass through: names come from UTF-8 or Latin-1 files
      }
    }
    out_ += '"';
  }

  std::string out_;
  std::vector<bool> first_;
  bool afterKey_ = false;
};

void writeMaterial(JsonWriter& json, const Material& m) {
  json.beginObject();
  json.field("ambient", m.ambient);
  json.field("diffuse", m.diffuse);
  json.field("specular", m.specular);
  json.field("emissive", m.emissive);
  json.field("specularExponent", m.specularExponent);
  json.field("reflectivity", m.reflectivity);
  json.field("transparency", m.transparency);
  json.field("speedOfLight", m.speedOfLight);
  json.field("specularFraction", m.specularFraction);
  json.field("surfaceRoughness", m.surfaceRoughness);
  json.field("texture", m.texture);
  json.key("textureParameters");
  json.beginArray();
  for (const double p : m.textureParameters) json.value(p);
  json.endArray();
  json.endObject();
}

void writeObject(JsonWriter& json, const SceneObject& object) {
  json.beginObject();
  json.key("kind");
  json.value(object.isBoolean() ? booleanName(*object.operation)
                                : shapeKindName(object.shape->kind()));
  json.key("source");
  json.beginObject();
  json.field("file", object.provenance.file);
  json.field("line", object.provenance.line);
  json.field("column", object.provenance.column);
  json.endObject();
  if (object.isBoolean()) {
    json.key("operands");
    json.beginArray();
    for (const SceneObject& operand : object.operands) writeObject(json, operand);
    json.endArray();
  } else {
    json.key("worldFromObject");  // rows of the 4x4 matrix acting on column vectors
    json.beginArray();
    const Mat4& m = object.worldFromObject.matrix();
    for (int row = 0; row < 4; ++row) {
      json.beginArray();
      for (int column = 0; column < 4; ++column) json.value(m[column][row]);
      json.endArray();
    }
    json.endArray();
    json.key("material");
    writeMaterial(json, object.material);
  }
  json.endObject();
}

}  // namespace

std::string sceneToJson(const Scene& scene, const CameraSpec& camera) {
  JsonWriter json;
  json.beginObject();
  json.field("schema", "hillray-scene/1");

  json.key("camera");
  json.beginObject();
  json.field("eye", camera.eye);
  json.field("look", camera.look);
  json.field("up", camera.up);
  json.field("viewAngle", camera.viewAngleDegrees);
  json.field("framing", scene.camera ? "scene" : "default");
  json.endObject();

  const SceneSettings& s = scene.settings;
  json.key("settings");
  json.beginObject();
  json.field("background", s.background);
  json.field("globalAmbient", s.globalAmbient);
  json.field("minReflectivity", s.minReflectivity);
  json.field("minTransparency", s.minTransparency);
  json.field("maxRecursionDepth", s.maxRecursionDepth);
  json.endObject();

  json.key("lights");
  json.beginArray();
  for (const PointLight& light : scene.lights) {
    json.beginObject();
    json.field("position", light.position);
    json.field("color", light.color);
    json.endObject();
  }
  json.endArray();

  json.key("pixmaps");
  json.beginArray();
  for (const Pixmap& pixmap : scene.pixmaps) {
    json.beginObject();
    json.field("index", pixmap.index);
    json.field("path", pixmap.path);
    json.endObject();
  }
  json.endArray();

  json.key("counts");  // by kind, Boolean operands included
  json.beginObject();
  for (const auto& [kind, count] : scene.objectCountsByKind()) json.field(kind, count);
  json.endObject();

  json.key("objects");
  json.beginArray();
  for (const SceneObject& object : scene.objects) writeObject(json, object);
  json.endArray();

  json.endObject();
  return json.take() + "\n";
}

}  // namespace hillray::cli
