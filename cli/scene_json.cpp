#include "cli/scene_json.hpp"

#include "cli/json_writer.hpp"

#include <string_view>

namespace hillray::cli {
namespace {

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
