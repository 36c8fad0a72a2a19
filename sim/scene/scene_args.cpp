#include "sim/scene/scene_args.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include "sim/scene/obj_load.hpp"
#include "sim/scene/scene_parse.hpp"

namespace brdf::scene {

Bounds scene_bounds(const Scene& s) {
  Bounds b;
  auto add = [&b](const Vec3& lo, const Vec3& hi) {
    b.lo = b.empty ? lo : vmin(b.lo, lo);
    b.hi = b.empty ? hi : vmax(b.hi, hi);
    b.empty = false;
  };
  for (const Object& o : s.objects) {
    if (o.type == ObjectType::kSphere) {
      const Vec3 r{o.radius, o.radius, o.radius};
      add(o.center - r, o.center + r);
    }
    for (const Triangle& t : o.triangles) {
      for (const Vec3& p : t.p) add(p, p);
    }
  }
  return b;
}

Camera frame_camera(const Bounds& b, double aspect, bool right_handed) {
  Camera c;
  c.fov_y_deg = 40.0;
  c.right_handed = right_handed;
  c.look_at = b.centre();
  // Far enough that the box's width fits the horizontal and its height the vertical field of
  // view, from the box's front face, with a 10 % margin.
  const Vec3 half = (b.hi - b.lo) * 0.5;
  const double ty = std::tan(0.5 * c.fov_y_deg * M_PI / 180.0);
  const double fit = std::max({half.x / (ty * aspect), half.y / ty, 1e-6});
  c.position = c.look_at + normalize(Vec3{0, 0.35, 1}) * (1.1 * fit + half.z);
  return c;
}

std::vector<Light> default_lights(const Camera& c, const Bounds& b) {
  const Vec3 fwd = normalize(c.look_at - c.position);
  const Vec3 right = normalize(c.right_handed ? cross(fwd, c.up) : cross(c.up, fwd));
  const Vec3 up = normalize(c.right_handed ? cross(right, fwd) : cross(fwd, right));
  const double r = std::max(b.radius(), 1e-6);
  Light key;
  key.type = LightType::kPoint;
  key.position = c.position + (up - right) * (1.5 * r);
  key.color = {0.8, 0.8, 0.8};
  Light fill;
  fill.type = LightType::kDirectional;
  fill.direction = normalize(fwd - up * 0.6 - right * 0.6);
  fill.color = Vec3{1.0, 0.9, 0.75} * 0.4;
  return {key, fill};
}

Scene model_scene(const std::string& path) {
  Scene s;
  s.width = 1280;
  s.height = 720;
  s.ambient = {0.05, 0.05, 0.05};
  s.background = {0.02, 0.02, 0.03};
  Object o;
  o.type = ObjectType::kObj;
  o.file = path;
  s.objects.push_back(o);
  load_meshes(s, "");
  s.camera.right_handed = true;  // the OBJ and glTF convention
  const Object& file = s.objects[0];
  s.lights = file.lights;
  s.camera_from_rule = file.cameras.empty();  // finish_scene() applies the camera rule
  if (!file.cameras.empty()) {
    s.camera = file.cameras[0];
    s.camera_source = "the file's" + std::string(file.cameras.size() > 1
                                                     ? " (the first of " +
                                                           std::to_string(file.cameras.size()) + ")"
                                                     : "");
  }
  return s;
}

namespace {

[[noreturn]] void bad(const std::string& option, const std::string& text, const std::string& want) {
  throw std::invalid_argument(option + " '" + text + "': expected " + want);
}

// "a,b,c" as three finite numbers within [lo, hi].
bool triple(const std::string& t, double lo, double hi, Vec3* v) {
  double c[3];
  const char* p = t.c_str();
  for (int k = 0; k < 3; ++k) {
    char* end = nullptr;
    c[k] = std::strtod(p, &end);
    if (end == p || !std::isfinite(c[k]) || c[k] < lo || c[k] > hi) return false;
    if (*end != (k < 2 ? ',' : '\0')) return false;
    p = end + 1;
  }
  *v = {c[0], c[1], c[2]};
  return true;
}

std::vector<std::string> split(const std::string& t, char sep) {
  std::vector<std::string> parts;
  std::size_t from = 0;
  for (std::size_t at; (at = t.find(sep, from)) != std::string::npos; from = at + 1)
    parts.push_back(t.substr(from, at - from));
  parts.push_back(t.substr(from));
  return parts;
}

}  // namespace

Camera parse_camera_arg(const std::string& text, const Camera& base) {
  const std::string want =
      "px,py,pz:lx,ly,lz:fov (position, look-at point, vertical field of "
      "view in degrees, 0 < fov <= 179)";
  const auto parts = split(text, ':');
  Camera c = base;
  char* end = nullptr;
  if (parts.size() != 3 || !triple(parts[0], -1e9, 1e9, &c.position) ||
      !triple(parts[1], -1e9, 1e9, &c.look_at))
    bad("--camera", text, want);
  c.fov_y_deg = std::strtod(parts[2].c_str(), &end);
  if (parts[2].empty() || *end != '\0' || !(c.fov_y_deg > 0 && c.fov_y_deg <= 179))
    bad("--camera", text, want);
  const Vec3 fwd = c.look_at - c.position;
  if (!(length(fwd) > 1e-9)) bad("--camera", text, "a look-at point away from the position");
  if (length(cross(normalize(fwd), c.up)) < 1e-6)
    bad("--camera", text, "a view direction not parallel to the camera's up");
  return c;
}

Light parse_light_arg(const std::string& text) {
  const std::string want = "point:x,y,z[:r,g,b] or dir:dx,dy,dz[:r,g,b] (colour components 0..100)";
  const auto parts = split(text, ':');
  if (parts.size() < 2 || parts.size() > 3) bad("--light", text, want);
  Light l;
  Vec3 v;
  if (!triple(parts[1], -1e9, 1e9, &v)) bad("--light", text, want);
  if (parts[0] == "point") {
    l.type = LightType::kPoint;
    l.position = v;
  } else if (parts[0] == "dir") {
    if (!(length(v) > 1e-12)) bad("--light", text, "a non-zero direction");
    l.type = LightType::kDirectional;
    l.direction = normalize(v);
  } else {
    bad("--light", text, want);
  }
  if (parts.size() == 3 && !triple(parts[2], 0, 100, &l.color)) bad("--light", text, want);
  return l;
}

void parse_size_arg(const std::string& text, int* width, int* height) {
  const auto x = text.find('x');
  char* e1 = nullptr;
  char* e2 = nullptr;
  const long w = x == std::string::npos ? 0 : std::strtol(text.c_str(), &e1, 10);
  const long h = x == std::string::npos ? 0 : std::strtol(text.c_str() + x + 1, &e2, 10);
  if (x == std::string::npos || e1 != text.c_str() + x || *e2 != '\0' || w < 1 ||
      w > kMaxImageSide || h < 1 || h > kMaxImageSide)
    bad("--size", text, "WxH, each 1.." + std::to_string(kMaxImageSide));
  *width = static_cast<int>(w);
  *height = static_cast<int>(h);
}

Camera orbit(const Camera& c, const Vec3& centre, double deg) {
  // Rodrigues' rotation of a point's offset from the centre about the unit axis c.up. The
  // look-at point turns with the position, so frame 0 is the file's own camera.
  const double a = deg * M_PI / 180.0;
  const Vec3 k = normalize(c.up);
  const auto turn = [&](const Vec3& p) {
    const Vec3 v = p - centre;
    return centre + v * std::cos(a) + cross(k, v) * std::sin(a) +
           k * (dot(k, v) * (1 - std::cos(a)));
  };
  Camera out = c;
  out.position = turn(c.position);
  out.look_at = turn(c.look_at);
  return out;
}

}  // namespace brdf::scene
