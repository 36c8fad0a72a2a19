#include "sim/scene/scene_setup.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sim/scene/emitters.hpp"
#include "sim/scene/geometry.hpp"
#include "sim/scene/scene_args.hpp"

namespace brdf::scene {

namespace {

constexpr int kProbeGrid = 12;
constexpr double kWallDepth = 0.05;   // of the box's depth: a hit nearer is the side's wall
constexpr double kClosedShare = 0.9;  // of the probe rays: that many on a wall close the side

struct Side {
  Vec3 out;   // outward normal of the side
  Vec3 u, v;  // the side's axes (v vertical)
  const char* name;
};

const Side kSides[] = {{{0, 0, 1}, {1, 0, 0}, {0, 1, 0}, "+z"},
                       {{0, 0, -1}, {1, 0, 0}, {0, 1, 0}, "-z"},
                       {{1, 0, 0}, {0, 0, 1}, {0, 1, 0}, "+x"},
                       {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}, "-x"}};

double along(const Vec3& a, const Vec3& axis) { return std::fabs(dot(a, axis)); }

// Whether side `sd` of box `b` is a wall: most probe rays cast inwards stop right behind it.
bool closed(const Tracer& tracer, const Bounds& b, const Side& sd) {
  const Vec3 half = (b.hi - b.lo) * 0.5, c = b.centre();
  const double depth = 2 * along(half, sd.out);
  const double hu = along(half, sd.u), hv = along(half, sd.v);
  if (!(depth > 0)) return false;
  const double start = 0.01 * depth;  // probes start just outside the side
  int on_wall = 0;
  for (int i = 0; i < kProbeGrid; ++i) {
    for (int j = 0; j < kProbeGrid; ++j) {
      const double a = (2.0 * (i + 0.5) / kProbeGrid - 1.0) * 0.9;
      const double e = (2.0 * (j + 0.5) / kProbeGrid - 1.0) * 0.9;
      const Vec3 o = c + sd.out * (0.5 * depth + start) + sd.u * (a * hu) + sd.v * (e * hv);
      Hit h;
      on_wall += tracer.nearest({o, -sd.out}, &h) && h.t - start < kWallDepth * depth;
    }
  }
  return on_wall >= kClosedShare * kProbeGrid * kProbeGrid;
}

}  // namespace

Camera rule_camera(const Scene& s, bool right_handed, std::string* how) {
  const Bounds b = scene_bounds(s);
  const double aspect = static_cast<double>(s.width) / s.height;
  const Tracer tracer(s);
  bool wall[4];
  for (int k = 0; k < 4; ++k) wall[k] = !b.empty && closed(tracer, b, kSides[k]);
  for (int k = 0; k < 4; ++k) {
    if (wall[k] || !wall[k ^ 1]) continue;  // open, facing a wall (sides come in pairs)
    const Side& sd = kSides[k];
    Camera c;
    c.right_handed = right_handed;
    c.fov_y_deg = 40.0;
    c.look_at = b.centre();
    const Vec3 half = (b.hi - b.lo) * 0.5;
    const double ty = std::tan(0.5 * c.fov_y_deg * M_PI / 180.0);
    const double fit = std::max({along(half, sd.u) / (ty * aspect), along(half, sd.v) / ty, 1e-6});
    c.position = c.look_at + sd.out * (1.1 * fit + along(half, sd.out));
    *how = std::string("rule: the open side ") + sd.name + ", at the height of the centre";
    return c;
  }
  *how = "rule: no open side, from +z and 19 degrees above";
  return frame_camera(b, aspect, right_handed);
}

void choose_lights(Scene& s, int light_samples) {
  const std::vector<Light> area = emitter_lights(s, light_samples);
  std::string from = s.lights.empty() ? "" : "the file's (" + std::to_string(s.lights.size()) + ")";
  if (!area.empty()) {
    from += (from.empty() ? "" : " + ") + std::string("emitters (") +
            std::to_string(count_emitters(s)) + " x " + std::to_string(light_samples) + " samples)";
  }
  if (s.lights.empty() && area.empty()) {
    s.lights = default_lights(s.camera, scene_bounds(s));
    from = "default (the file has no light and no emitter)";
  }
  s.lights.insert(s.lights.end(), area.begin(), area.end());
  if (s.lights.size() > 255) {
    throw std::invalid_argument(std::to_string(s.lights.size()) + " lights (" + from +
                                "): at most 255; lower --light-samples");
  }
  s.light_source = from;
}

void finish_scene(Scene& s, int light_samples, const std::vector<Light>* cli_lights) {
  if (s.camera_from_rule) s.camera = rule_camera(s, s.camera.right_handed, &s.camera_source);
  if (cli_lights != nullptr) {
    s.lights = *cli_lights;
    s.light_source = "--light (" + std::to_string(s.lights.size()) + ")";
    return;
  }
  choose_lights(s, light_samples);
}

}  // namespace brdf::scene
