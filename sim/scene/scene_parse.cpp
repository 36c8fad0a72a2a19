#include "sim/scene/scene_parse.hpp"

#include "sim/scene/obj_check.hpp"
#include "sim/scene/obj_load.hpp"

#include <array>
#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

namespace brdf::scene {
namespace {

using nlohmann::json;

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw std::invalid_argument(path + ": " + what);
}

// A short rendering of a bad value for the message ("got 0", "got \"phng\"", "got an array").
std::string got(const json& j) {
  if (j.is_primitive()) {
    std::string s = j.dump();
    if (s.size() > 40) s = s.substr(0, 37) + "...";
    return "got " + s;
  }
  return std::string("got ") + (j.is_array() ? "an array" : "an object");
}

// A JSON object being read: rejects keys outside `allowed` (a typo must not be silently
// ignored); keys that start with '_' are comments and always allowed.
class Fields {
 public:
  Fields(const json& j, std::string path, std::vector<std::string> allowed)
      : j_(j), path_(std::move(path)) {
    if (!j.is_object()) fail(path_, "expected an object, " + got(j));
    for (const auto& [key, value] : j.items()) {
      if (!key.empty() && key[0] == '_') continue;
      bool ok = false;
      for (const auto& a : allowed) ok = ok || a == key;
      if (!ok) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        fail(at(key), "unknown field (expected one of: " + list + ")");
      }
    }
  }
  std::string at(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  const json* find(const std::string& key) const {
    auto it = j_.find(key);
    return it == j_.end() ? nullptr : &*it;
  }
  const json& need(const std::string& key) const {
    const json* v = find(key);
    if (!v) fail(at(key), "required field missing");
    return *v;
  }
  const std::string& path() const { return path_; }

 private:
  const json& j_;
  std::string path_;
};

double number(const json& j, const std::string& path, double lo, double hi, bool lo_open = false) {
  const std::string range =
      lo_open ? "a number > " + fmt(lo) + (std::isinf(hi) ? "" : " and <= " + fmt(hi))
              : "a number in [" + fmt(lo) + ", " + fmt(hi) + "]";
  if (!j.is_number()) fail(path, "expected " + range + ", " + got(j));
  const double x = j.get<double>();
  if (!std::isfinite(x) || (lo_open ? x <= lo : x < lo) || x > hi)
    fail(path, "expected " + range + ", " + got(j));
  return x;
}

int integer(const json& j, const std::string& path, int lo, int hi) {
  const std::string what = "expected an integer " + std::to_string(lo) + ".." + std::to_string(hi);
  if (!j.is_number_integer()) fail(path, what + ", " + got(j));
  const auto x = j.get<std::int64_t>();
  if (x < lo || x > hi) fail(path, what + ", " + got(j));
  return static_cast<int>(x);
}

bool boolean(const json& j, const std::string& path) {
  if (!j.is_boolean()) fail(path, "expected true or false, " + got(j));
  return j.get<bool>();
}

std::string string(const json& j, const std::string& path) {
  if (!j.is_string()) fail(path, "expected a string, " + got(j));
  return j.get<std::string>();
}

Vec3 vec3(const json& j, const std::string& path, double lo = -1e9, double hi = 1e9) {
  if (!j.is_array() || j.size() != 3) fail(path, "expected an array of 3 numbers, " + got(j));
  double c[3];
  for (int i = 0; i < 3; ++i) c[i] = number(j[i], path + "[" + std::to_string(i) + "]", lo, hi);
  return {c[0], c[1], c[2]};
}

Vec3 direction(const json& j, const std::string& path) {
  const Vec3 v = vec3(j, path);
  if (!(length(v) > 1e-12)) fail(path, "expected a non-zero direction, got [0, 0, 0]");
  return normalize(v);
}

Vec3 colour(const json& j, const std::string& path) { return vec3(j, path, 0.0, 1.0); }

Material material(const json& j, const std::string& path, const std::string& name) {
  Fields f(j, path, {"diffuse", "specular", "n", "model", "specular_on"});
  Material m;
  m.name = name;
  m.diffuse = colour(f.need("diffuse"), f.at("diffuse"));
  if (auto* v = f.find("specular")) m.specular = colour(*v, f.at("specular"));
  m.n = integer(f.need("n"), f.at("n"), 1, 1000);
  if (auto* v = f.find("model")) {
    const std::string s = string(*v, f.at("model"));
    if (s == "phong")
      m.model = SpecModel::kPhong;
    else if (s == "blinn")
      m.model = SpecModel::kBlinn;
    else
      fail(f.at("model"), "expected \"phong\" (R.V) or \"blinn\" (N.H), " + got(*v));
  }
  if (auto* v = f.find("specular_on")) m.specular_on = boolean(*v, f.at("specular_on"));
  m.ns = m.n;
  if (!m.specular_on) m.reason_off = "specular_on false";
  return m;
}

// The named materials are the first entries of Scene::materials; an inline material is appended.
std::uint32_t material_ref(const json& j, const std::string& path,
                           const std::map<std::string, std::uint32_t>& named,
                           std::vector<Material>* materials) {
  if (!j.is_string()) {
    materials->push_back(material(j, path, path.substr(0, path.rfind('.'))));
    return static_cast<std::uint32_t>(materials->size() - 1);
  }
  const std::string name = j.get<std::string>();
  auto it = named.find(name);
  if (it == named.end()) {
    std::string list;
    for (const auto& [k, v] : named) list += (list.empty() ? "" : ", ") + k;
    fail(path, "unknown material \"" + name +
                   "\" (defined in materials: " + (list.empty() ? "none" : list) + ")");
  }
  return it->second;
}

// The fields of a mesh or obj object: the OBJ file and its placement.
void mesh_fields(const Fields& f, Object* o) {
  o->file = string(f.need("file"), f.at("file"));
  if (o->file.empty()) fail(f.at("file"), "expected a file name, got \"\"");
  if (auto* v = f.find("translate")) o->translate = vec3(*v, f.at("translate"));
  if (auto* v = f.find("scale")) o->scale = number(*v, f.at("scale"), 0.0, 1e9, true);
  if (auto* v = f.find("smooth")) o->smooth = boolean(*v, f.at("smooth"));
}

Object object(const json& j, const std::string& path,
              const std::map<std::string, std::uint32_t>& named, std::vector<Material>* mats) {
  if (!j.is_object()) fail(path, "expected an object, " + got(j));
  auto t = j.find("type");
  if (t == j.end())
    fail(path + ".type", "required field missing (\"sphere\", \"plane\", \"mesh\" or \"obj\")");
  const std::string type = string(*t, path + ".type");
  Object o;
  if (type == "sphere") {
    Fields f(j, path, {"type", "center", "radius", "material"});
    o.type = ObjectType::kSphere;
    o.center = vec3(f.need("center"), f.at("center"));
    o.radius = number(f.need("radius"), f.at("radius"), 0.0, 1e9, true);
    o.material = material_ref(f.need("material"), f.at("material"), named, mats);
  } else if (type == "plane") {
    Fields f(j, path, {"type", "point", "normal", "material"});
    o.type = ObjectType::kPlane;
    o.point = vec3(f.need("point"), f.at("point"));
    o.normal = direction(f.need("normal"), f.at("normal"));
    o.material = material_ref(f.need("material"), f.at("material"), named, mats);
  } else if (type == "mesh") {
    Fields f(j, path, {"type", "file", "translate", "scale", "smooth", "material"});
    o.type = ObjectType::kMesh;
    mesh_fields(f, &o);
    o.material = material_ref(f.need("material"), f.at("material"), named, mats);
  } else if (type == "obj") {
    Fields f(j, path, {"type", "file", "translate", "scale", "smooth"});
    o.type = ObjectType::kObj;  // its faces take their MTL materials (load_meshes)
    mesh_fields(f, &o);
  } else {
    fail(path + ".type", "expected \"sphere\", \"plane\", \"mesh\" or \"obj\", " + got(*t));
  }
  return o;
}

Light light(const json& j, const std::string& path) {
  if (!j.is_object()) fail(path, "expected an object, " + got(j));
  auto t = j.find("type");
  if (t == j.end()) fail(path + ".type", "required field missing (\"point\" or \"directional\")");
  const std::string type = string(*t, path + ".type");
  Light l;
  std::vector<std::string> keys = {"type", "color", "intensity"};
  if (type == "point") {
    keys.push_back("position");
    Fields f(j, path, keys);
    l.type = LightType::kPoint;
    l.position = vec3(f.need("position"), f.at("position"));
  } else if (type == "directional") {
    keys.push_back("direction");
    Fields f(j, path, keys);
    l.type = LightType::kDirectional;
    l.direction = direction(f.need("direction"), f.at("direction"));
  } else {
    fail(path + ".type", "expected \"point\" or \"directional\", " + got(*t));
  }
  Vec3 c{1, 1, 1};
  if (auto it = j.find("color"); it != j.end()) c = colour(*it, path + ".color");
  double intensity = 1.0;
  if (auto it = j.find("intensity"); it != j.end())
    intensity = number(*it, path + ".intensity", 0.0, 100.0);
  l.color = c * intensity;
  return l;
}

}  // namespace

Scene parse_scene(const std::string& json_text) {
  json root;
  try {
    root = json::parse(json_text, nullptr, true, /*ignore_comments=*/true);
  } catch (const json::exception& e) {
    // "[json.exception.parse_error.101] parse error at line 3, column 5: ..." -> drop the tag.
    // (A number too large for a double is an out_of_range error, also raised by parse.)
    std::string m = e.what();
    if (auto p = m.find("] "); p != std::string::npos) m = m.substr(p + 2);
    throw std::invalid_argument("JSON " + m);
  }
  if (!root.is_object()) fail("(scene)", "expected a JSON object at the top level, " + got(root));
  Fields top(
      root, "",
      {"image", "camera", "background", "ambient", "shadows", "materials", "objects", "lights"});
  Scene s;

  {
    Fields f(top.need("image"), "image", {"width", "height"});
    s.width = integer(f.need("width"), f.at("width"), 1, kMaxImageSide);
    s.height = integer(f.need("height"), f.at("height"), 1, kMaxImageSide);
  }
  {
    Fields f(top.need("camera"), "camera",
             {"position", "look_at", "up", "fov_y_deg", "right_handed"});
    s.camera.position = vec3(f.need("position"), f.at("position"));
    s.camera.look_at = vec3(f.need("look_at"), f.at("look_at"));
    if (auto* v = f.find("up")) s.camera.up = direction(*v, f.at("up"));
    if (auto* v = f.find("right_handed")) s.camera.right_handed = boolean(*v, f.at("right_handed"));
    if (auto* v = f.find("fov_y_deg")) {
      const double fov = number(*v, f.at("fov_y_deg"), 0.0, 179.0, true);
      s.camera.fov_y_deg = fov;
    }
    const Vec3 fwd = s.camera.look_at - s.camera.position;
    if (!(length(fwd) > 1e-9)) fail(f.at("look_at"), "must differ from camera.position");
    if (length(cross(normalize(fwd), s.camera.up)) < 1e-6)
      fail(f.at("up"), "is parallel to the view direction");
  }
  if (auto* v = top.find("background")) s.background = colour(*v, "background");
  if (auto* v = top.find("ambient")) s.ambient = colour(*v, "ambient");
  if (auto* v = top.find("shadows")) s.shadows = boolean(*v, "shadows");

  std::map<std::string, std::uint32_t> named;
  if (auto* v = top.find("materials")) {
    if (!v->is_object()) fail("materials", "expected an object of named materials, " + got(*v));
    for (const auto& [name, m] : v->items()) {
      if (!name.empty() && name[0] == '_') continue;
      named[name] = static_cast<std::uint32_t>(s.materials.size());
      s.materials.push_back(material(m, "materials." + name, name));
    }
  }

  const json& objs = top.need("objects");
  if (!objs.is_array() || objs.empty())
    fail("objects", "expected a non-empty array of objects, " + got(objs));
  if (objs.size() > kMaxObjects)
    fail("objects", "more than " + std::to_string(kMaxObjects) + " objects");
  for (std::size_t i = 0; i < objs.size(); ++i) {
    s.objects.push_back(object(objs[i], "objects[" + std::to_string(i) + "]", named, &s.materials));
  }
  if (s.materials.size() > kMaxMaterials)
    fail("materials", "more than " + std::to_string(kMaxMaterials) + " materials");

  const json& lights = top.need("lights");
  if (!lights.is_array() || lights.empty())
    fail("lights", "expected a non-empty array of lights, " + got(lights));
  if (lights.size() > kMaxLights)
    fail("lights", "more than " + std::to_string(kMaxLights) + " lights");
  for (std::size_t i = 0; i < lights.size(); ++i) {
    s.lights.push_back(light(lights[i], "lights[" + std::to_string(i) + "]"));
  }
  return s;
}

void load_meshes(Scene& scene, const std::string& scene_dir) {
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    Object& o = scene.objects[i];
    if (o.type != ObjectType::kMesh && o.type != ObjectType::kObj) continue;
    const std::string path =
        (o.file[0] == '/' || scene_dir.empty()) ? o.file : scene_dir + "/" + o.file;
    ObjMesh mesh;
    try {
      mesh = load_model(path, o.type == ObjectType::kObj, o.smooth);
    } catch (const std::invalid_argument& e) {
      fail("objects[" + std::to_string(i) + "].file", e.what());
    }
    // kObj: its MTL materials join the scene's; kMesh: every triangle takes the JSON material.
    const auto first = static_cast<std::uint32_t>(scene.materials.size());
    if (o.type == ObjectType::kObj) {
      for (Material& m : mesh.materials) m.coat += m.coat >= 0 ? static_cast<int>(first) : 0;
      scene.materials.insert(scene.materials.end(), mesh.materials.begin(), mesh.materials.end());
    }
    for (Camera& c : mesh.cameras) {
      c.position = c.position * o.scale + o.translate;
      c.look_at = c.look_at * o.scale + o.translate;
    }
    for (Light& l : mesh.lights) l.position = l.position * o.scale + o.translate;
    o.cameras = std::move(mesh.cameras);
    o.lights = std::move(mesh.lights);
    for (const auto& note : mesh.notes) add_note(&scene.notes, note);
    for (auto& t : mesh.triangles) {
      for (auto& p : t.p) p = p * o.scale + o.translate;
      t.material = o.type == ObjectType::kObj ? first + t.material : o.material;
    }
    o.triangles = std::move(mesh.triangles);
  }
  if (scene.materials.size() > kMaxMaterials)
    fail("materials", "more than " + std::to_string(kMaxMaterials) + " materials");
}

}  // namespace brdf::scene
