// The scene description the renderer consumes: what scene_parse.cpp builds from a JSON file
// (schema in docs/scene.md). Plain data; meshes carry their triangles once load_meshes() ran.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sim/scene/vec.hpp"

namespace brdf::scene {

enum class SpecModel {
  kPhong,  ///< cos psi = R.V, R the mirror direction of L about N
  kBlinn,  ///< cos psi = N.H, H the half vector of L and V
};

struct Material {
  Vec3 diffuse{0.5, 0.5, 0.5};   ///< linear RGB albedo, 0..1
  Vec3 specular{1.0, 1.0, 1.0};  ///< linear RGB specular colour k_s, 0..1
  int n = 32;                    ///< specular exponent, 1..1000 (the unit's legal range)
  SpecModel model = SpecModel::kPhong;
  bool specular_on = true;  ///< off: the fragment never reaches the unit
};

struct Triangle {
  Vec3 p[3];
  Vec3 n[3];  ///< vertex normals (unit length); the face normal on each vertex when flat
};

enum class ObjectType { kSphere, kPlane, kMesh };

struct Object {
  ObjectType type = ObjectType::kSphere;
  Material material;
  // sphere
  Vec3 center;
  double radius = 1.0;
  // plane: the points p with dot(p - point, normal) = 0; normal has unit length
  Vec3 point;
  Vec3 normal{0, 1, 0};
  // mesh: the OBJ file as written in the scene (relative to the scene file), its placement,
  // and (after load_meshes) the transformed triangles
  std::string file;
  Vec3 translate;
  double scale = 1.0;
  bool smooth = true;  ///< use the file's vertex normals (vn); false or none: face normals
  std::vector<Triangle> triangles;
};

enum class LightType { kPoint, kDirectional };

struct Light {
  LightType type = LightType::kPoint;
  Vec3 position;        ///< point light
  Vec3 direction;       ///< directional light: the direction the light travels (unit length)
  Vec3 color{1, 1, 1};  ///< linear RGB, already multiplied by the intensity
};

struct Camera {
  Vec3 position{0, 0, -10};
  Vec3 look_at{0, 0, 0};
  Vec3 up{0, 1, 0};
  double fov_y_deg = 40.0;  ///< vertical field of view
};

struct Scene {
  int width = 640;
  int height = 360;
  Camera camera;
  Vec3 background{0, 0, 0};
  Vec3 ambient{0, 0, 0};  ///< ambient light; the ambient term is ambient * diffuse
  bool shadows = true;
  std::vector<Object> objects;
  std::vector<Light> lights;
};

}  // namespace brdf::scene
