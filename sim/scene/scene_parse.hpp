// Scene files: JSON text to a Scene. parse_scene is a pure function of its text (no file access)
// so that a fuzzer can drive it directly; load_meshes() reads the OBJ/MTL files (obj_load.hpp).
//
// Every error is a std::invalid_argument whose message starts with the path of the offending
// field, e.g. "objects[2].material.n: expected an integer 1..1000, got 0". The schema is in
// docs/scene.md.
#pragma once

#include <string>
#include <vector>

#include "sim/scene/scene.hpp"

namespace brdf::scene {

/// Limits the parser enforces (so a hostile file cannot ask for absurd work).
constexpr int kMaxImageSide = 8192;
constexpr std::size_t kMaxObjects = 65535;
constexpr std::size_t kMaxLights = 255;
constexpr std::size_t kMaxTriangles = 4'000'000;  ///< per OBJ file
constexpr std::size_t kMaxMaterials = 65535;

/// Parses a scene file. Mesh objects keep their `file` and get their triangles from
/// load_meshes(). Throws std::invalid_argument naming the field (or the JSON line and column).
Scene parse_scene(const std::string& json_text);

/// Reads every mesh and obj object's OBJ file (relative to `scene_dir` unless absolute) through
/// load_obj(), applies scale then translate, stores the triangles, adds an obj's MTL materials
/// to Scene::materials and the loaders' notes to Scene::notes. Throws std::invalid_argument
/// "objects[i].file: PATH:LINE: ..." for a missing or malformed OBJ or MTL.
void load_meshes(Scene& scene, const std::string& scene_dir);

}  // namespace brdf::scene
