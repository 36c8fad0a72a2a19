// Ray casting against the scene's spheres, planes and triangle meshes (one BVH per mesh).
// Surfaces are two-sided: a hit's normals always face the incoming ray.
#pragma once

#include <cstdint>
#include <vector>

#include "sim/scene/scene.hpp"

namespace brdf::scene {

struct Ray {
  Vec3 o;
  Vec3 d;  ///< unit length
};

struct Hit {
  double t = 0;     ///< distance along the ray
  int object = -1;  ///< index into Scene::objects
  Vec3 p;           ///< hit point
  Vec3 n_geo;       ///< geometric normal, unit, facing the ray
  Vec3 n;           ///< shading normal (interpolated on smooth meshes), unit, same side as n_geo
};

class Tracer {
 public:
  /// Keeps a reference to `scene` (which must outlive the tracer) and builds the mesh BVHs.
  explicit Tracer(const Scene& scene);

  /// The nearest hit with t > tmin, if any.
  bool nearest(const Ray& r, Hit* hit, double tmin = 1e-9) const;
  /// Whether anything lies on the ray at tmin < t < tmax (shadow rays).
  bool occluded(const Ray& r, double tmin, double tmax) const;

  std::size_t triangle_count() const { return tris_.size(); }

 private:
  struct Node {
    Vec3 lo, hi;
    std::uint32_t first;  ///< leaf: first triangle; inner: index of the right child
    std::uint32_t count;  ///< leaf: triangle count; inner: 0 (the left child is the next node)
  };
  struct Tri {
    Vec3 p0, e1, e2;
    Vec3 n0, n1, n2;
    int object;
  };
  struct Mesh {
    std::uint32_t root;
  };
  std::uint32_t build(std::uint32_t first, std::uint32_t count, std::vector<Vec3>& centroids);
  // Returns the nearest triangle hit of mesh `m` closer than *tmax (updating it), or -1.
  template <bool AnyHit>
  long trace_mesh(const Mesh& m, const Ray& r, double tmin, double* tmax, double* bu,
                  double* bv) const;

  const Scene& scene_;
  std::vector<Tri> tris_;
  std::vector<Node> nodes_;
  std::vector<Mesh> meshes_;
};

}  // namespace brdf::scene
