// Scene files: JSON text to a Scene, and OBJ text to triangles. Pure functions of their text
// (no file access) so that a fuzzer can drive them directly; load_meshes() does the file reads.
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
constexpr std::size_t kMaxTriangles = 4'000'000;

/// Parses a scene file. Mesh objects keep their `file` and get their triangles from
/// load_meshes(). Throws std::invalid_argument naming the field (or the JSON line and column).
Scene parse_scene(const std::string& json_text);

/// Parses Wavefront OBJ text: `v`, `vn` and `f` (v, v/vt, v//vn, v/vt/vn; negative indices;
/// polygons fanned into triangles) are read, every other statement is ignored. With `smooth` and
/// vertex normals present, triangles carry the file's normals; otherwise face normals.
/// Throws std::invalid_argument "line N: ...".
std::vector<Triangle> parse_obj(const std::string& text, bool smooth);

/// Reads every mesh object's OBJ file (relative to `scene_dir` unless absolute), applies scale
/// then translate, and stores the triangles. Throws std::invalid_argument
/// "objects[i].file: ..." for a missing or malformed file.
void load_meshes(Scene& scene, const std::string& scene_dir);

}  // namespace brdf::scene
