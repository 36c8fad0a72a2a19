#include "sim/scene/emitters.hpp"

#include <algorithm>
#include <cmath>

namespace brdf::scene {

namespace {

bool emits(const Material& m) {
  return !m.unlit && std::max({m.emission.x, m.emission.y, m.emission.z}) > 0;
}

double area(const Triangle& t) { return 0.5 * length(cross(t.p[1] - t.p[0], t.p[2] - t.p[0])); }

// Van der Corput: the bits of i mirrored about the binary point.
double radical_inverse2(unsigned i) {
  double r = 0, f = 0.5;
  for (; i; i >>= 1, f *= 0.5) r += (i & 1u) * f;
  return r;
}

// Every triangle of material `m`, in scene order.
std::vector<const Triangle*> faces_of(const Scene& s, std::uint32_t m) {
  std::vector<const Triangle*> out;
  for (const Object& o : s.objects) {
    for (const Triangle& t : o.triangles) {
      if (t.material == m && area(t) > 0) out.push_back(&t);
    }
  }
  return out;
}

// Point (u, v) of the unit square on triangle t, uniform in area.
Vec3 on_triangle(const Triangle& t, double u, double v) {
  const double a = std::sqrt(u);
  return t.p[0] * (1 - a) + t.p[1] * (a * (1 - v)) + t.p[2] * (a * v);
}

}  // namespace

int count_emitters(const Scene& s) {
  int n = 0;
  for (std::uint32_t m = 0; m < s.materials.size(); ++m)
    n += emits(s.materials[m]) && !faces_of(s, m).empty();
  return n;
}

std::vector<Light> emitter_lights(const Scene& s, int samples) {
  std::vector<Light> out;
  for (std::uint32_t m = 0; m < s.materials.size(); ++m) {
    if (!emits(s.materials[m])) continue;
    const std::vector<const Triangle*> faces = faces_of(s, m);
    if (faces.empty()) continue;
    std::vector<double> cdf;  // cumulative area, ending at the total
    double total = 0;
    for (const Triangle* t : faces) cdf.push_back(total += area(*t));
    for (int i = 0; i < samples; ++i) {
      const double a = (i + 0.5) / samples * total;
      const std::size_t k = std::min<std::size_t>(
          std::lower_bound(cdf.begin(), cdf.end(), a) - cdf.begin(), faces.size() - 1);
      const double lo = k ? cdf[k - 1] : 0.0;
      const double u = std::clamp((a - lo) / (cdf[k] - lo), 0.0, 1.0);
      Light l;
      l.type = LightType::kPoint;
      l.position = on_triangle(*faces[k], u, radical_inverse2(static_cast<unsigned>(i)));
      l.color = s.materials[m].emission * (1.0 / samples);
      l.emitter = static_cast<int>(m);
      out.push_back(l);
    }
  }
  return out;
}

}  // namespace brdf::scene
