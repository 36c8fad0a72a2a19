// Area lights: the faces of a material with emission > 0 (MTL Ke, glTF emissive) light the
// scene through a deterministic stratified set of sample points, each one a point light.
#pragma once

#include <vector>

#include "sim/scene/scene.hpp"

namespace brdf::scene {

/// The point lights of every emitter of `s` (a material with emission > 0 that is not unlit,
/// over all its triangles): `samples` points each, spread over the emitter's area by a
/// Hammersley set (point i: the area fraction (i + 0.5) / samples picks the triangle and the
/// first coordinate, the base-2 radical inverse of i the second), each of colour
/// emission / samples, so that the emitter's total is its emission. Light::emitter names the
/// material. Emitters are two-sided and, like every point light here, have no fall-off.
std::vector<Light> emitter_lights(const Scene& s, int samples);

/// The number of emitter materials in `s` that have at least one triangle.
int count_emitters(const Scene& s);

}  // namespace brdf::scene
