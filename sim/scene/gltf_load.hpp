// glTF 2.0 files (.gltf, .glb) to triangles, materials, cameras and lights through Assimp
// (Debian libassimp-dev 5.2.5). The material mapping (docs/scene.md):
//   n = 2 / alpha^2 - 2 with alpha = roughness^2 (the Blinn-Phong equivalent of the GGX lobe),
//   rounded and clamped to 1..1000 (noted); Blinn's N.H, like an MTL highlight;
//   diffuse = base colour (1 - metallic); specular colour = mix(0.04, base colour, metallic);
//   KHR_materials_clearcoat: a second lobe (Material::coat) of colour 0.04 clearcoat, its n from
//   the clearcoat roughness; KHR_materials_specular specular 0: no lobe reaches the unit;
//   KHR_materials_unlit: no lobe, the base colour shown as is; emissive > 0: an area light.
// Assimp 5.2.5 does not read KHR_materials_specular or KHR_materials_emissive_strength, so
// those two come from the file's JSON (the .glb's JSON chunk), matched by material index.
// Textures are ignored and listed. Bad files (Assimp's error, faces or vertices Assimp drops
// with a warning, a non-finite vertex, no triangle) throw std::invalid_argument "PATH: ...".
#pragma once

#include <string>

#include "sim/scene/obj_load.hpp"

namespace brdf::scene {

/// Reads the glTF file `path`. `use_materials` false: one default material for every face.
/// `smooth` false: face normals even where the file has vertex normals.
ObjMesh load_gltf(const std::string& path, bool use_materials, bool smooth);

/// The glTF material mapping's exponent for `roughness` (before clamping): 2/alpha^2 - 2,
/// alpha = roughness^2; infinite for roughness 0.
double gltf_exponent(double roughness);

}  // namespace brdf::scene
