#include "sim/scene/geometry.hpp"

#include <embree3/rtcore.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace brdf::scene {

namespace {

// The box Embree gets for an (infinite) plane: the parser bounds coordinates to 1e9.
constexpr float kPlaneExtent = 1e9f;

// One Embree device for the process: creating one starts its thread pool, and inspect_pixel
// builds a Tracer per call.
RTCDevice device() {
  static const RTCDevice dev = [] {
    RTCDevice d = rtcNewDevice(nullptr);
    if (!d) throw std::runtime_error("Embree: rtcNewDevice failed");
    return d;
  }();
  return dev;
}

void check(const char* what) {
  const RTCError e = rtcGetDeviceError(device());
  if (e != RTC_ERROR_NONE)
    throw std::runtime_error(std::string("Embree: ") + what + " failed (error " +
                             std::to_string(static_cast<int>(e)) + ")");
}

// The sphere's nearest root past tmin, in double.
bool hit_sphere(const Object& s, const Ray& r, double tmin, double* t) {
  const Vec3 oc = r.o - s.center;
  const double b = dot(oc, r.d);
  const double disc = b * b - (dot(oc, oc) - s.radius * s.radius);
  if (disc < 0) return false;
  const double q = std::sqrt(disc);
  double x = -b - q;
  if (x <= tmin) x = -b + q;
  if (x <= tmin) return false;
  *t = x;
  return true;
}

double plane_t(const Object& p, const Vec3& o, const Vec3& d) {
  return dot(p.point - o, p.normal) / dot(p.normal, d);
}

// ---- the plane as Embree user geometry: bounds, intersect and occluded callbacks ----------
void plane_bounds(const RTCBoundsFunctionArguments* a) {
  *a->bounds_o = {-kPlaneExtent, -kPlaneExtent, -kPlaneExtent, 0,
                  kPlaneExtent,  kPlaneExtent,  kPlaneExtent,  0};
}

// The plane's t for ray i of a packet of N, if it lies in the ray's (tnear, tfar).
bool plane_hit(const Object& p, RTCRayN* ray, unsigned n, unsigned i, float* t) {
  const Vec3 o{RTCRayN_org_x(ray, n, i), RTCRayN_org_y(ray, n, i), RTCRayN_org_z(ray, n, i)};
  const Vec3 d{RTCRayN_dir_x(ray, n, i), RTCRayN_dir_y(ray, n, i), RTCRayN_dir_z(ray, n, i)};
  if (std::fabs(dot(p.normal, d)) < 1e-12) return false;
  const double x = plane_t(p, o, d);
  if (!(x > RTCRayN_tnear(ray, n, i)) || !(x < RTCRayN_tfar(ray, n, i))) return false;
  *t = static_cast<float>(x);
  return true;
}

void plane_intersect(const RTCIntersectFunctionNArguments* a) {
  const auto& p = *static_cast<const Object*>(a->geometryUserPtr);
  RTCRayN* ray = RTCRayHitN_RayN(a->rayhit, a->N);
  RTCHitN* hit = RTCRayHitN_HitN(a->rayhit, a->N);
  for (unsigned i = 0; i < a->N; ++i) {
    float t;
    if (a->valid[i] != -1 || !plane_hit(p, ray, a->N, i, &t)) continue;
    RTCRayN_tfar(ray, a->N, i) = t;
    RTCHitN_Ng_x(hit, a->N, i) = static_cast<float>(p.normal.x);
    RTCHitN_Ng_y(hit, a->N, i) = static_cast<float>(p.normal.y);
    RTCHitN_Ng_z(hit, a->N, i) = static_cast<float>(p.normal.z);
    RTCHitN_u(hit, a->N, i) = 0;
    RTCHitN_v(hit, a->N, i) = 0;
    RTCHitN_primID(hit, a->N, i) = a->primID;
    RTCHitN_geomID(hit, a->N, i) = a->geomID;
    RTCHitN_instID(hit, a->N, i, 0) = a->context->instID[0];
  }
}

void plane_occluded(const RTCOccludedFunctionNArguments* a) {
  const auto& p = *static_cast<const Object*>(a->geometryUserPtr);
  for (unsigned i = 0; i < a->N; ++i) {
    float t;
    if (a->valid[i] == -1 && plane_hit(p, a->ray, a->N, i, &t))
      RTCRayN_tfar(a->ray, a->N, i) = -std::numeric_limits<float>::infinity();
  }
}

RTCGeometry plane_geometry(const Object& o) {
  RTCGeometry g = rtcNewGeometry(device(), RTC_GEOMETRY_TYPE_USER);
  rtcSetGeometryUserPrimitiveCount(g, 1);
  rtcSetGeometryUserData(g, const_cast<Object*>(&o));
  rtcSetGeometryBoundsFunction(g, plane_bounds, nullptr);
  rtcSetGeometryIntersectFunction(g, plane_intersect);
  rtcSetGeometryOccludedFunction(g, plane_occluded);
  return g;
}

RTCGeometry sphere_geometry(const Object& o) {
  RTCGeometry g = rtcNewGeometry(device(), RTC_GEOMETRY_TYPE_SPHERE_POINT);
  auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0,
                                                        RTC_FORMAT_FLOAT4, 4 * sizeof(float), 1));
  v[0] = static_cast<float>(o.center.x);
  v[1] = static_cast<float>(o.center.y);
  v[2] = static_cast<float>(o.center.z);
  v[3] = static_cast<float>(o.radius);
  return g;
}

RTCGeometry mesh_geometry(const Object& o) {
  RTCGeometry g = rtcNewGeometry(device(), RTC_GEOMETRY_TYPE_TRIANGLE);
  const std::size_t n = o.triangles.size();
  auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(
      g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), 3 * n));
  auto* ix = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
      g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), n));
  for (std::size_t k = 0; k < n; ++k) {
    for (int c = 0; c < 3; ++c) {
      const Vec3& p = o.triangles[k].p[c];
      float* dst = v + 3 * (3 * k + c);
      dst[0] = static_cast<float>(p.x);
      dst[1] = static_cast<float>(p.y);
      dst[2] = static_cast<float>(p.z);
      ix[3 * k + c] = static_cast<unsigned>(3 * k + c);
    }
  }
  return g;
}

RTCRay embree_ray(const Ray& r, double tmin, double tmax) {
  RTCRay ray{};
  ray.org_x = static_cast<float>(r.o.x);
  ray.org_y = static_cast<float>(r.o.y);
  ray.org_z = static_cast<float>(r.o.z);
  ray.dir_x = static_cast<float>(r.d.x);
  ray.dir_y = static_cast<float>(r.d.y);
  ray.dir_z = static_cast<float>(r.d.z);
  ray.tnear = static_cast<float>(tmin);
  ray.tfar = static_cast<float>(tmax);
  ray.mask = 0xFFFFFFFFu;
  return ray;
}

// Triangle k's hit in double (Moeller-Trumbore) for the ray Embree found it on: t and the
// barycentric u, v (Embree's convention: p = (1-u-v) p0 + u p1 + v p2). False if the double
// test misses (a ray through an edge Embree counted, in float, as inside).
bool hit_triangle(const Triangle& tri, const Ray& r, double* t, double* u, double* v) {
  const Vec3 e1 = tri.p[1] - tri.p[0], e2 = tri.p[2] - tri.p[0];
  const Vec3 pv = cross(r.d, e2);
  const double det = dot(e1, pv);
  if (std::fabs(det) < 1e-300) return false;
  const double id = 1.0 / det;
  const Vec3 tv = r.o - tri.p[0];
  const Vec3 qv = cross(tv, e1);
  *u = dot(tv, pv) * id;
  *v = dot(r.d, qv) * id;
  *t = dot(e2, qv) * id;
  return true;
}

}  // namespace

struct Tracer::Impl {
  RTCScene scene = nullptr;
};

Tracer::Tracer(const Scene& scene) : scene_(scene), impl_(std::make_unique<Impl>()) {
  impl_->scene = rtcNewScene(device());
  check("rtcNewScene");
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const Object& o = scene.objects[i];
    const bool mesh = o.type == ObjectType::kMesh || o.type == ObjectType::kObj;
    RTCGeometry g = o.type == ObjectType::kSphere  ? sphere_geometry(o)
                    : o.type == ObjectType::kPlane ? plane_geometry(o)
                                                   : mesh_geometry(o);
    if (mesh) triangles_ += o.triangles.size();
    rtcCommitGeometry(g);
    const unsigned id = rtcAttachGeometry(impl_->scene, g);
    rtcReleaseGeometry(g);
    if (geom_object_.size() <= id) geom_object_.resize(id + 1, -1);
    geom_object_[id] = static_cast<int>(i);
  }
  rtcSetSceneBuildQuality(impl_->scene, RTC_BUILD_QUALITY_HIGH);
  rtcCommitScene(impl_->scene);
  check("building the scene");
}

Tracer::~Tracer() {
  if (impl_->scene) rtcReleaseScene(impl_->scene);
}

bool Tracer::nearest(const Ray& r, Hit* hit, double tmin) const {
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  RTCRayHit rh{};
  rh.ray = embree_ray(r, tmin, std::numeric_limits<double>::infinity());
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(impl_->scene, &ctx, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return false;
  finish(r, tmin, {rh.hit.geomID, rh.hit.primID, rh.hit.u, rh.hit.v, rh.ray.tfar}, hit);
  return true;
}

void Tracer::nearest8(const Ray* r, int count, Hit* hits, bool* found) const {
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  RTCRayHit8 rh{};
  alignas(32) int valid[8];  // Embree wants the mask aligned as the packet
  for (int i = 0; i < 8; ++i) {
    valid[i] = i < count ? -1 : 0;
    const RTCRay one =
        embree_ray(r[i < count ? i : 0], 1e-9, std::numeric_limits<double>::infinity());
    rh.ray.org_x[i] = one.org_x;
    rh.ray.org_y[i] = one.org_y;
    rh.ray.org_z[i] = one.org_z;
    rh.ray.dir_x[i] = one.dir_x;
    rh.ray.dir_y[i] = one.dir_y;
    rh.ray.dir_z[i] = one.dir_z;
    rh.ray.tnear[i] = one.tnear;
    rh.ray.tfar[i] = one.tfar;
    rh.ray.mask[i] = one.mask;
    rh.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0][i] = RTC_INVALID_GEOMETRY_ID;
  }
  rtcIntersect8(valid, impl_->scene, &ctx, &rh);
  for (int i = 0; i < count; ++i) {
    found[i] = rh.hit.geomID[i] != RTC_INVALID_GEOMETRY_ID;
    if (found[i])
      finish(r[i], 1e-9,
             {rh.hit.geomID[i], rh.hit.primID[i], rh.hit.u[i], rh.hit.v[i], rh.ray.tfar[i]},
             &hits[i]);
  }
}

void Tracer::finish(const Ray& r, double tmin, const EmbreeHit& e, Hit* hit) const {
  const int obj = geom_object_[e.geom];
  const Object& o = scene_.objects[obj];
  double t = e.tfar;  // refined in double below where the primitive allows
  hit->object = obj;
  hit->material = o.material;
  if (o.type == ObjectType::kSphere) {
    hit_sphere(o, r, tmin, &t);
    hit->p = r.o + r.d * t;
    hit->n_geo = hit->n = normalize(hit->p - o.center);
  } else if (o.type == ObjectType::kPlane) {
    t = plane_t(o, r.o, r.d);
    hit->p = r.o + r.d * t;
    hit->n_geo = hit->n = o.normal;
  } else {
    const Triangle& tri = o.triangles[e.prim];
    double u = e.u, v = e.v, td;
    if (hit_triangle(tri, r, &td, &u, &v)) t = td;
    hit->p = r.o + r.d * t;
    hit->material = tri.material;
    hit->n_geo = normalize(cross(tri.p[1] - tri.p[0], tri.p[2] - tri.p[0]));
    hit->n = normalize(tri.n[0] * (1 - u - v) + tri.n[1] * u + tri.n[2] * v);
    // Keep the shading normal on the side the vertex normals describe relative to the face.
    if (dot(hit->n, hit->n_geo) < 0) hit->n = -hit->n;
  }
  hit->t = t;
  if (dot(hit->n_geo, r.d) > 0) {  // two-sided: face the viewer
    hit->n_geo = -hit->n_geo;
    hit->n = -hit->n;
  }
}

void Tracer::occluded8(const Ray* r, const double* tmax, int count, bool* blocked) const {
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;  // one origin, nearby directions
  RTCRay8 rays{};
  alignas(32) int valid[8];
  for (int i = 0; i < 8; ++i) {
    valid[i] = i < count ? -1 : 0;
    const int k = i < count ? i : 0;
    const RTCRay one = embree_ray(r[k], 0.0, tmax[k]);
    rays.org_x[i] = one.org_x;
    rays.org_y[i] = one.org_y;
    rays.org_z[i] = one.org_z;
    rays.dir_x[i] = one.dir_x;
    rays.dir_y[i] = one.dir_y;
    rays.dir_z[i] = one.dir_z;
    rays.tnear[i] = one.tnear;
    rays.tfar[i] = one.tfar;
    rays.mask[i] = one.mask;
  }
  rtcOccluded8(valid, impl_->scene, &ctx, &rays);
  for (int i = 0; i < count; ++i) blocked[i] = rays.tfar[i] < 0;
}

}  // namespace brdf::scene
