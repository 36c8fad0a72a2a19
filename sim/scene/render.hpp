// The scene renderer: per pixel a primary ray, per light the diffuse term and the dot product the
// material's specular model needs, quantised to the unit's Q1.14 input. Only lit fragments with
// the specular effect on and cos > 0 reach the unit, and each distinct (cos_code, n) input is
// simulated once; everything else (ambient, diffuse, the reference) stays in C++.
//
// Pipeline (render()): ray casting + lighting (cull + quantise; bands of rows on every core) ->
// dedup -> simulate (only what the result cache does not hold) -> shade.
// A fragment is one (hit pixel, light, lobe): a light sample of an area light is a light, and a
// material with a clearcoat has two lobes (scene.hpp). Culling reasons, tested in this order:
//   light_behind   N.L <= 0 (no diffuse, no specular)
//   shadow         a shadow ray to the light is blocked (scene "shadows": true)
//   specular_off   the material's specular effect is off (the diffuse term is still added)
//   cos_nonpositive  the quantised cos code is <= 0: the unit would answer 0 exactly
// Culling is exact: with RenderOptions::cull = false every fragment goes to the unit and the
// hardware image is bit for bit the same (tests/scene checks this).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "model/golden.hpp"
#include "sim/scene/scene.hpp"
#include "sim/scene/unit_lookup.hpp"
#include "sim/vector.hpp"

namespace brdf::scene {

struct RenderOptions {
  Engine engine = Engine::kRtl;
  const arch::Config* arch = &arch::all().front();  ///< the paper's unit unless set
  bool cull = true;   ///< false: every fragment is sent (and masked in shading); for tests
  bool dedup = true;  ///< false: one unit transaction per sent fragment; for tests
  int threads = 0;    ///< ray casting and lighting threads; 0: one per core
};

enum class Fate : std::uint8_t { kSent, kLightBehind, kShadow, kSpecularOff, kCosNonpositive };
const char* fate_name(Fate f);

/// One fragment that went to the unit.
struct SpecTerm {
  std::uint32_t pixel;     ///< y * width + x
  std::uint16_t material;  ///< index into Scene::materials
  std::uint8_t light;
  bool contributes;       ///< lit with specular on; false only for fragments sent with cull off
  std::int32_t cos_code;  ///< Q1.14
  std::uint32_t n;
  std::uint32_t input;  ///< index into Frame::inputs
};

struct Counts {
  std::uint64_t pixels = 0;
  std::uint64_t hit_pixels = 0;
  std::uint64_t fragments = 0;  ///< hit pixels x lights
  std::uint64_t light_behind = 0, shadow = 0, specular_off = 0, cos_nonpositive = 0;
  std::uint64_t sent = 0;        ///< fragments that needed the unit
  std::uint64_t distinct = 0;    ///< distinct (cos_code, n) inputs among them
  std::uint64_t new_inputs = 0;  ///< of those, simulated in this frame (not in the cache before)
  std::uint64_t cache_hits = 0;  ///< of those, answered by the result cache
  std::uint64_t culled() const { return light_behind + shadow + specular_off + cos_nonpositive; }
};

/// Wall time of each stage in seconds. ray_cast_lighting: primary and shadow rays, lighting,
/// culling and quantisation, on every thread (the figure the speed target is about); dedup:
/// gathering the bands' fragments in raster order, the distinct inputs, per-material counts.
struct StageTimes {
  double bvh = 0, ray_cast_lighting = 0, dedup = 0, simulate = 0, shade = 0;
  /// CPU seconds of the process (every thread) during ray_cast_lighting: with the machine
  /// shared, this over the thread count is what the stage would take on idle cores.
  double ray_cast_lighting_cpu = 0;
  double total() const { return bvh + ray_cast_lighting + dedup + simulate + shade; }
};

/// What one material did in a frame (index = Scene::materials).
struct MaterialStats {
  std::uint64_t fragments = 0;  ///< hit pixel x light on a surface of this material
  std::uint64_t sent = 0;       ///< of those, sent to the unit
  std::uint64_t distinct = 0;   ///< distinct (cos_code, n) inputs among them
};

/// Linear RGB images (3 floats a pixel, row-major, top row first) and the bookkeeping.
struct Frame {
  int width = 0, height = 0;
  std::vector<float> ref;    ///< reference: cos^n of the exact double dot product t
  std::vector<float> ref_q;  ///< cos^n of the quantised input: isolates input quantisation
  std::vector<float> hw;     ///< the unit's output
  std::vector<SpecTerm> terms;
  std::vector<sim::Vector> inputs;  ///< distinct inputs in the order simulated (sorted by n, cos)
  std::vector<UnitResult> outputs;  ///< one per input
  Counts counts;
  std::vector<MaterialStats> materials;
  UnitRunStats unit;  ///< the unit's run for this frame's new inputs
  StageTimes times;
};

class Tracer;

/// Renders `scene` (meshes loaded) with a fresh tracer and result cache. Throws
/// std::invalid_argument for an architecture the renderer cannot drive (check_renders).
Frame render(const Scene& scene, const RenderOptions& opts);
/// Renders `scene` through `tracer` (built on a scene with the same objects) and `cache` (its
/// engine and arch are the ones used; opts.engine and opts.arch are not read).
Frame render(const Scene& scene, const Tracer& tracer, const RenderOptions& opts,
             ResultCache& cache);

/// What happened to one pixel's fragments (for --trace-pixel), recomputed with the same code.
struct PixelFragment {
  int light;
  Fate fate;
  double n_dot_l;
  double t;               ///< exact specular dot product
  std::int32_t cos_code;  ///< its Q1.14 code
  int n;
  std::string lobe;  ///< Material::lobe of the lobe it lights ("base", "clearcoat")
};
struct PixelInfo {
  bool hit = false;
  int object = -1;
  std::vector<PixelFragment> fragments;
};
PixelInfo inspect_pixel(const Scene& scene, int x, int y);

}  // namespace brdf::scene
