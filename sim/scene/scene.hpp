// The scene description the renderer consumes: what scene_parse.cpp builds from a JSON file and
// obj_load.cpp from a Wavefront OBJ/MTL (schema and MTL rules in docs/scene.md). Plain data;
// meshes carry their triangles once load_meshes() ran.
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
  std::string name;              ///< JSON: the materials key or "objects[i]"; MTL: newmtl
  Vec3 diffuse{0.5, 0.5, 0.5};   ///< linear RGB albedo, 0..1
  Vec3 specular{1.0, 1.0, 1.0};  ///< linear RGB specular colour k_s, 0..1
  int n = 32;                    ///< specular exponent, 1..1000 (the unit's legal range)
  SpecModel model = SpecModel::kPhong;
  bool specular_on = true;  ///< off: the fragment never reaches the unit
  // Where an MTL decided the above (reported per material in metrics.json):
  double ns = 0;           ///< MTL Ns as written (JSON: n)
  int illum = -1;          ///< MTL illum as it counts (a missing line with Ks > 0: 2); -1: JSON
  std::string reason_off;  ///< why specular_on is false ("" when on)
  int ns_clamp = 0;        ///< -1: Ns below 1 gave n = 1; +1: Ns above 1000 gave n = 1000
  /// Emitted radiance (MTL Ke, glTF emissive): added to the surface's colour; > 0 makes its
  /// faces an area light (emitters.hpp) unless `unlit`.
  Vec3 emission;
  bool unlit = false;  ///< glTF KHR_materials_unlit: shows `emission` (its base colour), unlit
  /// The specular lobe this entry is: "base", or "clearcoat" for a second lobe that no face
  /// refers to directly (the base material's `coat` names it; its diffuse is not added).
  std::string lobe = "base";
  int coat = -1;        ///< index into Scene::materials of this material's clearcoat lobe, or -1
  std::string mapping;  ///< how n was derived when not from Ns/n (glTF: "roughness 0.3")
};

struct Triangle {
  Vec3 p[3];
  Vec3 n[3];                   ///< vertex normals (unit length); the face normal when flat
  std::uint32_t material = 0;  ///< index into Scene::materials (after load_meshes)
};

enum class LightType { kPoint, kDirectional };

struct Light {
  LightType type = LightType::kPoint;
  Vec3 position;        ///< point light
  Vec3 direction;       ///< directional light: the direction the light travels (unit length)
  Vec3 color{1, 1, 1};  ///< linear RGB, already multiplied by the intensity
  /// A sample point of an area light (emitters.hpp): the index of its emitter material, or -1.
  /// Its shadow ray stops short of the emitter's own surface.
  int emitter = -1;
};

struct Camera {
  Vec3 position{0, 0, -10};
  Vec3 look_at{0, 0, 0};
  Vec3 up{0, 1, 0};
  double fov_y_deg = 40.0;  ///< vertical field of view
  /// false (JSON scenes): +x is right when looking along +z (left-handed, as the bundled JSON
  /// scenes are written); true (an OBJ file rendered directly): right-handed, the OBJ convention.
  bool right_handed = false;
};

/// kMesh: an OBJ whose triangles all take the object's JSON material; kObj: an OBJ whose faces
/// take their MTL materials (`usemtl`).
enum class ObjectType { kSphere, kPlane, kMesh, kObj };

struct Object {
  ObjectType type = ObjectType::kSphere;
  std::uint32_t material = 0;  ///< index into Scene::materials (kObj: per triangle instead)
  // sphere
  Vec3 center;
  double radius = 1.0;
  // plane: the points p with dot(p - point, normal) = 0; normal has unit length
  Vec3 point;
  Vec3 normal{0, 1, 0};
  // mesh, obj: the OBJ file as written in the scene (relative to the scene file), its placement,
  // and (after load_meshes) the transformed triangles
  std::string file;
  Vec3 translate;
  double scale = 1.0;
  bool smooth = true;  ///< use the file's vertex normals (vn); false or none: face normals
  std::vector<Triangle> triangles;
  /// A glTF file's own cameras and punctual lights, placed like its triangles: used when the
  /// file is rendered on its own (model_scene()), not inside a JSON scene.
  std::vector<Camera> cameras;
  std::vector<Light> lights;
};

struct Scene {
  int width = 640;
  int height = 360;
  Camera camera;
  Vec3 background{0, 0, 0};
  Vec3 ambient{0, 0, 0};  ///< ambient light; the ambient term is ambient * diffuse
  bool shadows = true;
  std::vector<Material> materials;  ///< every material an object or triangle refers to
  std::vector<Object> objects;
  std::vector<Light> lights;
  /// What the loaders noticed once: MTL/OBJ features the unit does not model (ignored), Ns
  /// values clamped to the unit's range. Reported in metrics.json and the table.
  std::vector<std::string> notes;
  /// Where the camera and the lights came from (reported): e.g. "file", "--camera",
  /// "rule: open side +z"; "scene", "emitters", "default", "--light" (joined by " + ").
  std::string camera_source = "the file's";
  std::string light_source = "the file's";
  /// Set by the loaders: the file holds no camera (the camera rule decides, scene_setup.hpp).
  bool camera_from_rule = false;
};

}  // namespace brdf::scene
