#include "sim/scene/scene_parse.hpp"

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

std::string fmt(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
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

Material material(const json& j, const std::string& path) {
  Fields f(j, path, {"diffuse", "specular", "n", "model", "specular_on"});
  Material m;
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
  return m;
}

Material material_ref(const json& j, const std::string& path,
                      const std::map<std::string, Material>& named) {
  if (!j.is_string()) return material(j, path);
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

Object object(const json& j, const std::string& path,
              const std::map<std::string, Material>& named) {
  if (!j.is_object()) fail(path, "expected an object, " + got(j));
  auto t = j.find("type");
  if (t == j.end())
    fail(path + ".type", "required field missing (\"sphere\", \"plane\" or \"mesh\")");
  const std::string type = string(*t, path + ".type");
  Object o;
  if (type == "sphere") {
    Fields f(j, path, {"type", "center", "radius", "material"});
    o.type = ObjectType::kSphere;
    o.center = vec3(f.need("center"), f.at("center"));
    o.radius = number(f.need("radius"), f.at("radius"), 0.0, 1e9, true);
    o.material = material_ref(f.need("material"), f.at("material"), named);
  } else if (type == "plane") {
    Fields f(j, path, {"type", "point", "normal", "material"});
    o.type = ObjectType::kPlane;
    o.point = vec3(f.need("point"), f.at("point"));
    o.normal = direction(f.need("normal"), f.at("normal"));
    o.material = material_ref(f.need("material"), f.at("material"), named);
  } else if (type == "mesh") {
    Fields f(j, path, {"type", "file", "translate", "scale", "smooth", "material"});
    o.type = ObjectType::kMesh;
    o.file = string(f.need("file"), f.at("file"));
    if (o.file.empty()) fail(f.at("file"), "expected a file name, got \"\"");
    if (auto* v = f.find("translate")) o.translate = vec3(*v, f.at("translate"));
    if (auto* v = f.find("scale")) o.scale = number(*v, f.at("scale"), 0.0, 1e9, true);
    if (auto* v = f.find("smooth")) o.smooth = boolean(*v, f.at("smooth"));
    o.material = material_ref(f.need("material"), f.at("material"), named);
  } else {
    fail(path + ".type", "expected \"sphere\", \"plane\" or \"mesh\", " + got(*t));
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
    Fields f(top.need("camera"), "camera", {"position", "look_at", "up", "fov_y_deg"});
    s.camera.position = vec3(f.need("position"), f.at("position"));
    s.camera.look_at = vec3(f.need("look_at"), f.at("look_at"));
    if (auto* v = f.find("up")) s.camera.up = direction(*v, f.at("up"));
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

  std::map<std::string, Material> named;
  if (auto* v = top.find("materials")) {
    if (!v->is_object()) fail("materials", "expected an object of named materials, " + got(*v));
    for (const auto& [name, m] : v->items()) {
      if (!name.empty() && name[0] == '_') continue;
      named[name] = material(m, "materials." + name);
    }
  }

  const json& objs = top.need("objects");
  if (!objs.is_array() || objs.empty())
    fail("objects", "expected a non-empty array of objects, " + got(objs));
  if (objs.size() > kMaxObjects)
    fail("objects", "more than " + std::to_string(kMaxObjects) + " objects");
  for (std::size_t i = 0; i < objs.size(); ++i) {
    s.objects.push_back(object(objs[i], "objects[" + std::to_string(i) + "]", named));
  }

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

// ---- OBJ ------------------------------------------------------------------------------------

namespace {

// One index of an 'f' corner: 1-based, or negative (relative to the end); 0 is invalid.
int obj_index(const std::string& tok, std::size_t count, int line, const char* what) {
  std::size_t used = 0;
  long v = 0;
  try {
    v = std::stol(tok, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != tok.size() || tok.empty()) {
    throw std::invalid_argument("line " + std::to_string(line) + ": bad " + what + " index '" +
                                tok + "'");
  }
  const long n = static_cast<long>(count);
  const long idx = v > 0 ? v - 1 : n + v;
  if (v == 0 || idx < 0 || idx >= n) {
    throw std::invalid_argument("line " + std::to_string(line) + ": " + what + " index " + tok +
                                " out of range (" + std::to_string(count) + " defined so far)");
  }
  return static_cast<int>(idx);
}

}  // namespace

std::vector<Triangle> parse_obj(const std::string& text, bool smooth) {
  std::vector<Vec3> v, vn;
  struct Corner {
    int v, vn;
  };
  std::vector<std::array<Corner, 3>> faces;
  std::istringstream in(text);
  std::string raw;
  int line = 0;
  while (std::getline(in, raw)) {
    ++line;
    if (auto h = raw.find('#'); h != std::string::npos) raw.resize(h);
    std::istringstream ls(raw);
    std::string kw;
    if (!(ls >> kw)) continue;
    const std::string where = "line " + std::to_string(line) + ": ";
    if (kw == "v" || kw == "vn") {
      double c[3];
      for (double& x : c) {
        std::string tok;
        if (!(ls >> tok)) throw std::invalid_argument(where + "'" + kw + "' needs 3 numbers");
        std::size_t used = 0;
        try {
          x = std::stod(tok, &used);
        } catch (const std::exception&) {
          used = 0;
        }
        if (used != tok.size() || !std::isfinite(x) || std::fabs(x) > 1e9) {
          throw std::invalid_argument(where + "bad number '" + tok + "'");
        }
      }
      (kw == "v" ? v : vn).push_back({c[0], c[1], c[2]});
    } else if (kw == "f") {
      std::vector<Corner> poly;
      std::string tok;
      while (ls >> tok) {
        const auto s1 = tok.find('/');
        Corner c{obj_index(tok.substr(0, s1), v.size(), line, "vertex"), -1};
        if (s1 != std::string::npos) {
          const auto s2 = tok.find('/', s1 + 1);
          if (s2 != std::string::npos && s2 + 1 < tok.size()) {
            c.vn = obj_index(tok.substr(s2 + 1), vn.size(), line, "normal");
          }
        }
        poly.push_back(c);
      }
      if (poly.size() < 3) throw std::invalid_argument(where + "a face needs at least 3 vertices");
      for (std::size_t k = 1; k + 1 < poly.size(); ++k)
        faces.push_back({poly[0], poly[k], poly[k + 1]});
      if (faces.size() > kMaxTriangles) {
        throw std::invalid_argument(where + "more than " + std::to_string(kMaxTriangles) +
                                    " triangles");
      }
    }
    // vt, o, g, s, usemtl, mtllib, l, p: not needed for shading here.
  }
  if (faces.empty()) throw std::invalid_argument("no faces ('f' lines) in the file");
  std::vector<Triangle> tris;
  tris.reserve(faces.size());
  for (const auto& f : faces) {
    Triangle t;
    for (int k = 0; k < 3; ++k) t.p[k] = v[f[k].v];
    const Vec3 fn = cross(t.p[1] - t.p[0], t.p[2] - t.p[0]);
    if (!(length(fn) > 0)) continue;  // degenerate: can never be hit
    const Vec3 face_n = normalize(fn);
    for (int k = 0; k < 3; ++k) {
      const bool has = smooth && f[k].vn >= 0 && length(vn[f[k].vn]) > 0;
      t.n[k] = has ? normalize(vn[f[k].vn]) : face_n;
    }
    tris.push_back(t);
  }
  if (tris.empty()) throw std::invalid_argument("every face is degenerate");
  return tris;
}

void load_meshes(Scene& scene, const std::string& scene_dir) {
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    Object& o = scene.objects[i];
    if (o.type != ObjectType::kMesh) continue;
    const std::string field = "objects[" + std::to_string(i) + "].file";
    const std::string path =
        (o.file[0] == '/' || scene_dir.empty()) ? o.file : scene_dir + "/" + o.file;
    std::ifstream in(path, std::ios::binary);
    if (!in) fail(field, "cannot read '" + path + "'");
    std::ostringstream ss;
    ss << in.rdbuf();
    try {
      o.triangles = parse_obj(ss.str(), o.smooth);
    } catch (const std::invalid_argument& e) {
      fail(field, "'" + path + "': " + e.what());
    }
    for (auto& t : o.triangles) {
      for (auto& p : t.p) p = p * o.scale + o.translate;
    }
  }
}

}  // namespace brdf::scene
