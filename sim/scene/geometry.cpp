#include "sim/scene/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace brdf::scene {

namespace {

constexpr std::uint32_t kLeafSize = 4;

bool hit_sphere(const Object& s, const Ray& r, double tmin, double* t) {
  const Vec3 oc = r.o - s.center;
  const double b = dot(oc, r.d);
  const double c = dot(oc, oc) - s.radius * s.radius;
  const double disc = b * b - c;
  if (disc < 0) return false;
  const double q = std::sqrt(disc);
  double x = -b - q;
  if (x <= tmin) x = -b + q;
  if (x <= tmin) return false;
  *t = x;
  return true;
}

bool hit_plane(const Object& p, const Ray& r, double tmin, double* t) {
  const double denom = dot(p.normal, r.d);
  if (std::fabs(denom) < 1e-12) return false;
  const double x = dot(p.point - r.o, p.normal) / denom;
  if (!(x > tmin)) return false;
  *t = x;
  return true;
}

// Slab test; true if the box overlaps (tmin, tmax) along the ray.
bool hit_box(const Vec3& lo, const Vec3& hi, const Vec3& o, const Vec3& inv, double tmin,
             double tmax) {
  for (int a = 0; a < 3; ++a) {
    double t0 = (lo[a] - o[a]) * inv[a];
    double t1 = (hi[a] - o[a]) * inv[a];
    if (t0 > t1) std::swap(t0, t1);
    // NaN (0 * inf on a slab plane) leaves the interval unchanged: fmax/fmin drop NaN.
    tmin = std::fmax(tmin, t0);
    tmax = std::fmin(tmax, t1);
    if (tmin > tmax) return false;
  }
  return true;
}

}  // namespace

Tracer::Tracer(const Scene& scene) : scene_(scene) {
  std::vector<Tri> all;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> ranges;  // per mesh object
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const Object& o = scene.objects[i];
    if (o.type != ObjectType::kMesh) continue;
    const auto first = static_cast<std::uint32_t>(all.size());
    for (const Triangle& t : o.triangles) {
      all.push_back(
          {t.p[0], t.p[1] - t.p[0], t.p[2] - t.p[0], t.n[0], t.n[1], t.n[2], static_cast<int>(i)});
    }
    ranges.emplace_back(first, static_cast<std::uint32_t>(all.size()) - first);
  }
  tris_ = std::move(all);
  std::vector<Vec3> centroids(tris_.size());
  for (std::size_t k = 0; k < tris_.size(); ++k) {
    const Tri& t = tris_[k];
    centroids[k] = t.p0 + (t.e1 + t.e2) * (1.0 / 3.0);
  }
  for (const auto& [first, count] : ranges) meshes_.push_back({build(first, count, centroids)});
}

// Median split on the widest centroid axis; triangles are reordered in place.
std::uint32_t Tracer::build(std::uint32_t first, std::uint32_t count,
                            std::vector<Vec3>& centroids) {
  const auto me = static_cast<std::uint32_t>(nodes_.size());
  nodes_.push_back({});
  const double inf = std::numeric_limits<double>::infinity();
  Vec3 lo{inf, inf, inf}, hi{-inf, -inf, -inf}, clo = lo, chi = hi;
  for (std::uint32_t k = first; k < first + count; ++k) {
    const Tri& t = tris_[k];
    for (const Vec3& p : {t.p0, t.p0 + t.e1, t.p0 + t.e2}) lo = vmin(lo, p), hi = vmax(hi, p);
    clo = vmin(clo, centroids[k]), chi = vmax(chi, centroids[k]);
  }
  if (count <= kLeafSize) {
    nodes_[me] = {lo, hi, first, count};
    return me;
  }
  const Vec3 ext = chi - clo;
  const int axis = ext.x >= ext.y && ext.x >= ext.z ? 0 : (ext.y >= ext.z ? 1 : 2);
  std::vector<std::uint32_t> idx(count);
  std::iota(idx.begin(), idx.end(), first);
  const std::uint32_t half = count / 2;
  std::nth_element(
      idx.begin(), idx.begin() + half, idx.end(),
      [&](std::uint32_t a, std::uint32_t b) { return centroids[a][axis] < centroids[b][axis]; });
  std::vector<Tri> t(count);
  std::vector<Vec3> c(count);
  for (std::uint32_t k = 0; k < count; ++k) t[k] = tris_[idx[k]], c[k] = centroids[idx[k]];
  std::copy(t.begin(), t.end(), tris_.begin() + first);
  std::copy(c.begin(), c.end(), centroids.begin() + first);
  build(first, half, centroids);  // the left child is node me + 1
  const std::uint32_t right = build(first + half, count - half, centroids);
  nodes_[me] = {lo, hi, right, 0};
  return me;
}

template <bool AnyHit>
long Tracer::trace_mesh(const Mesh& m, const Ray& r, double tmin, double* tmax, double* bu,
                        double* bv) const {
  const Vec3 inv{1.0 / r.d.x, 1.0 / r.d.y, 1.0 / r.d.z};
  std::uint32_t stack[64];
  int sp = 0;
  stack[sp++] = m.root;
  long best = -1;
  while (sp > 0) {
    const std::uint32_t ni = stack[--sp];
    const Node& n = nodes_[ni];
    if (!hit_box(n.lo, n.hi, r.o, inv, tmin, *tmax)) continue;
    if (n.count == 0) {
      stack[sp++] = n.first;
      stack[sp++] = ni + 1;
      continue;
    }
    for (std::uint32_t k = n.first; k < n.first + n.count; ++k) {
      // Moeller-Trumbore.
      const Tri& t = tris_[k];
      const Vec3 pv = cross(r.d, t.e2);
      const double det = dot(t.e1, pv);
      if (std::fabs(det) < 1e-14) continue;
      const double id = 1.0 / det;
      const Vec3 tv = r.o - t.p0;
      const double u = dot(tv, pv) * id;
      if (u < 0 || u > 1) continue;
      const Vec3 qv = cross(tv, t.e1);
      const double v = dot(r.d, qv) * id;
      if (v < 0 || u + v > 1) continue;
      const double x = dot(t.e2, qv) * id;
      if (x <= tmin || x >= *tmax) continue;
      *tmax = x;
      *bu = u;
      *bv = v;
      best = static_cast<long>(k);
      if (AnyHit) return best;
    }
  }
  return best;
}

bool Tracer::nearest(const Ray& r, Hit* hit, double tmin) const {
  double best = std::numeric_limits<double>::infinity();
  int obj = -1;
  for (std::size_t i = 0; i < scene_.objects.size(); ++i) {
    const Object& o = scene_.objects[i];
    double t;
    if (o.type == ObjectType::kSphere && hit_sphere(o, r, tmin, &t) && t < best)
      best = t, obj = static_cast<int>(i);
    if (o.type == ObjectType::kPlane && hit_plane(o, r, tmin, &t) && t < best)
      best = t, obj = static_cast<int>(i);
  }
  long tri = -1;
  double bu = 0, bv = 0;
  for (const Mesh& m : meshes_) {
    const long k = trace_mesh<false>(m, r, tmin, &best, &bu, &bv);
    if (k >= 0) tri = k, obj = tris_[k].object;
  }
  if (obj < 0) return false;
  hit->t = best;
  hit->object = obj;
  hit->p = r.o + r.d * best;
  const Object& o = scene_.objects[obj];
  if (tri >= 0 && o.type == ObjectType::kMesh) {
    const Tri& t = tris_[tri];
    hit->n_geo = normalize(cross(t.e1, t.e2));
    hit->n = normalize(t.n0 * (1 - bu - bv) + t.n1 * bu + t.n2 * bv);
    // Keep the shading normal on the side the vertex normals describe relative to the face.
    if (dot(hit->n, hit->n_geo) < 0) hit->n = -hit->n;
  } else if (o.type == ObjectType::kSphere) {
    hit->n_geo = hit->n = normalize(hit->p - o.center);
  } else {
    hit->n_geo = hit->n = o.normal;
  }
  if (dot(hit->n_geo, r.d) > 0) {  // two-sided: face the viewer
    hit->n_geo = -hit->n_geo;
    hit->n = -hit->n;
  }
  return true;
}

bool Tracer::occluded(const Ray& r, double tmin, double tmax) const {
  for (const Object& o : scene_.objects) {
    double t;
    if (o.type == ObjectType::kSphere && hit_sphere(o, r, tmin, &t) && t < tmax) return true;
    if (o.type == ObjectType::kPlane && hit_plane(o, r, tmin, &t) && t < tmax) return true;
  }
  for (const Mesh& m : meshes_) {
    double tm = tmax, bu, bv;
    if (trace_mesh<true>(m, r, tmin, &tm, &bu, &bv) >= 0) return true;
  }
  return false;
}

}  // namespace brdf::scene
