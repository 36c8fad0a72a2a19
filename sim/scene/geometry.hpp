// Ray casting against the scene's spheres, planes and triangle meshes through Embree 3 (Debian
// libembree-dev): triangles and spheres (RTC_GEOMETRY_TYPE_SPHERE_POINT) are Embree primitives,
// a plane is Embree user geometry. Surfaces are two-sided: a hit's normals face the ray.
//
// Embree finds the hit in float. The hit point and normals are then computed in double on the
// primitive Embree found (the sphere's, plane's or triangle's own equation), so the shading
// inputs keep double precision: only which primitive is hit is decided in float.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "sim/scene/scene.hpp"

namespace brdf::scene {

struct Ray {
  Vec3 o;
  Vec3 d;  ///< unit length
};

struct Hit {
  double t = 0;                ///< distance along the ray
  int object = -1;             ///< index into Scene::objects
  std::uint32_t material = 0;  ///< index into Scene::materials
  Vec3 p;                      ///< hit point
  Vec3 n_geo;                  ///< geometric normal, unit, facing the ray
  Vec3 n;  ///< shading normal (interpolated from vertex normals on meshes), same side as n_geo
};

class Tracer {
 public:
  /// Keeps a reference to `scene` (which must outlive the tracer) and builds Embree's BVH over
  /// every object. Throws std::runtime_error when Embree reports an error.
  explicit Tracer(const Scene& scene);
  ~Tracer();
  Tracer(const Tracer&) = delete;
  Tracer& operator=(const Tracer&) = delete;

  /// The nearest hit with t > tmin, if any.
  bool nearest(const Ray& r, Hit* hit, double tmin = 1e-9) const;
  /// nearest() for `count` (1..8) neighbouring rays at once (one Embree packet, coherent), tmin
  /// 1e-9: the same hits as eight nearest() calls. found[i]: ray i hit something.
  void nearest8(const Ray* r, int count, Hit* hits, bool* found) const;
  /// Shadow rays: for `count` (1..8) rays at once, in one Embree packet (the rays of one hit
  /// point to several lights), blocked[i]: something lies on ray i at 0 < t < tmax[i].
  void occluded8(const Ray* r, const double* tmax, int count, bool* blocked) const;

  std::size_t triangle_count() const { return triangles_; }

 private:
  struct Impl;
  struct EmbreeHit {
    unsigned geom, prim;
    float u, v, tfar;
  };
  // The Hit of ray r on what Embree found, computed in double on that primitive.
  void finish(const Ray& r, double tmin, const EmbreeHit& e, Hit* hit) const;
  const Scene& scene_;
  std::unique_ptr<Impl> impl_;
  std::vector<int> geom_object_;  ///< Embree geometry id -> index into Scene::objects
  std::size_t triangles_ = 0;
};

}  // namespace brdf::scene
