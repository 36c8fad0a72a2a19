// Wavefront OBJ and MTL files to triangles and materials. tinyobjloader (Debian
// libtinyobjloader-dev, double precision) parses both and triangulates polygons; the MTL rules of
// docs/scene.md (illum, Ks, Ns) turn its materials into the unit's Materials.
//
// tinyobjloader reads a malformed number as 0, reports an out-of-range face index only for the
// whole file, and a missing MTL as a warning; so a line check (check_obj_text / check_mtl_text)
// runs over the same text first and names the file and line of the first bad statement. It
// checks what tinyobjloader then reads; it builds nothing.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "sim/scene/scene.hpp"

namespace brdf::scene {

/// An OBJ's triangles (Triangle::material indexes `materials`), its materials in MTL order (then
/// the default material when a face names none) and what it ignored or clamped, once each.
struct ObjMesh {
  std::vector<Triangle> triangles;
  std::vector<Material> materials;
  std::vector<std::string> notes;
  std::vector<Camera> cameras;  ///< the file's own cameras (glTF), in world space
  std::vector<Light> lights;    ///< the file's own lights (glTF KHR_lights_punctual)
};

/// Returns the text of a file the OBJ names (`mtllib`), or throws std::invalid_argument
/// "NAME: cannot read ...".
using FileText = std::function<std::string(const std::string& name)>;

/// Parses OBJ `text`; `path` only names the file in messages. With `use_mtl`, the `mtllib`
/// files come from `mtl` and faces take their `usemtl` materials; without, one default material.
/// With `smooth`, corners with a `vn` use it (interpolated); others use the face normal.
/// Throws std::invalid_argument "PATH:LINE: ..." (or "PATH: ..." for the whole file).
ObjMesh parse_obj(const std::string& path, const std::string& text, const FileText& mtl,
                  bool use_mtl, bool smooth);

/// Reads `path` and its MTL files (relative to the OBJ's directory) and parses them.
ObjMesh load_obj(const std::string& path, bool use_mtl, bool smooth);

/// Whether `path` ends in .gltf or .glb (any case): a file for load_gltf().
bool is_gltf(const std::string& path);

/// The one entry for every mesh file: load_gltf() for .gltf/.glb, load_obj() otherwise.
/// `use_materials`: the file's materials (MTL, glTF); without, one default material.
ObjMesh load_model(const std::string& path, bool use_materials, bool smooth);

/// The MTL rules for one material: `ns` as written, `illum` (-1: no illum line), Ks and Kd.
/// Appends a note to `notes` when Ns is clamped.
Material mtl_material(const std::string& name, const Vec3& kd, const Vec3& ks, double ns, int illum,
                      std::vector<std::string>* notes);

/// m->n = `x` rounded to the nearest integer, clamped to the unit's 1..1000 with
/// Material::ns_clamp set and the note "WHAT X below 1, n = 1" (or above 1000).
void set_exponent(Material* m, double x, const std::string& what, std::vector<std::string>* notes);

/// The material of faces without `usemtl` (and of every face without use_mtl): documented in
/// docs/scene.md.
Material default_obj_material();

}  // namespace brdf::scene
