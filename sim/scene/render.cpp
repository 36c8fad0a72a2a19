#include "sim/scene/render.hpp"

#include <algorithm>
#include <cmath>
#include <ctime>
#include <limits>
#include <stdexcept>

#include "model/fixed.hpp"
#include "model/formats.hpp"
#include "model/reference.hpp"
#include "sim/scene/geometry.hpp"
#include "sim/util/parallel.hpp"
#include "sim/util/timer.hpp"

namespace brdf::scene {

const char* fate_name(Fate f) {
  switch (f) {
    case Fate::kSent:
      return "sent";
    case Fate::kLightBehind:
      return "light_behind";
    case Fate::kShadow:
      return "shadow";
    case Fate::kSpecularOff:
      return "specular_off";
    case Fate::kCosNonpositive:
      return "cos_nonpositive";
  }
  return "?";
}

namespace {

constexpr int kBandRows = 16;  // rows a thread takes at a time: neighbouring rays, little waiting

// Primary rays of a pinhole camera through pixel centres.
class CameraRays {
 public:
  CameraRays(const Camera& c, int w, int h) : o_(c.position), w_(w), h_(h) {
    fwd_ = normalize(c.look_at - c.position);
    right_ = normalize(c.right_handed ? cross(fwd_, c.up) : cross(c.up, fwd_));
    up_ = c.right_handed ? cross(right_, fwd_) : cross(fwd_, right_);
    ty_ = std::tan(c.fov_y_deg * 0.5 * M_PI / 180.0);
    tx_ = ty_ * static_cast<double>(w) / static_cast<double>(h);
  }
  Ray at(int x, int y) const {
    const double u = (2.0 * (x + 0.5) / w_ - 1.0) * tx_;
    const double v = (1.0 - 2.0 * (y + 0.5) / h_) * ty_;
    return {o_, normalize(fwd_ + right_ * u + up_ * v)};
  }

 private:
  Vec3 o_, fwd_, right_, up_;
  int w_, h_;
  double tx_, ty_;
};

struct Sample {
  Hit hit;
  Vec3 v;  // unit vector from the surface to the eye
};

// One fragment: the hit lit by light l. N.L and the specular dot product are always computed, so
// that fragments sent with culling off carry the code a renderer would have produced.
struct Lit {
  Fate fate;
  double nl;
  double t;
  std::int32_t code;
};

// Shadow rays leave the surface by this much (relative to the hit's distance from the origin):
// Embree intersects in float, so the offset must clear float rounding of the hit point.
constexpr double kShadowOffset = 1e-5;

// Where light l reaches the hit from, and whether it is blocked: the part of a fragment that
// every lobe of the material shares (one shadow ray however many lobes).
struct LightPath {
  Vec3 L;
  double nl;
  bool shadowed;
};

// The paths of every light to the hit: N.L, then the shadow rays of the lights in front, eight
// to an Embree packet (they share the origin).
void light_paths(const Scene& s, const Tracer& tracer, const Sample& f,
                 std::vector<LightPath>* out) {
  const Vec3& n = f.hit.n;
  const std::size_t nl = s.lights.size();
  out->resize(nl);
  Ray rays[8];
  double tmax[8];
  int which[8];
  int queued = 0;
  bool blocked[8];
  const Vec3 origin = f.hit.p + f.hit.n_geo * (kShadowOffset * (1.0 + length(f.hit.p)));
  auto flush = [&] {
    tracer.occluded8(rays, tmax, queued, blocked);
    for (int i = 0; i < queued; ++i) (*out)[which[i]].shadowed = blocked[i];
    queued = 0;
  };
  for (std::size_t l = 0; l < nl; ++l) {
    const Light& light = s.lights[l];
    LightPath& r = (*out)[l];
    double dist = std::numeric_limits<double>::infinity();
    if (light.type == LightType::kPoint) {
      const Vec3 d = light.position - f.hit.p;
      dist = length(d);
      r.L = dist > 0 ? d * (1.0 / dist) : n;
      // A sample on an emitter: stop before the emitter's own surface, which the ray ends on.
      if (light.emitter >= 0) dist -= kShadowOffset * (1.0 + length(light.position));
    } else {
      r.L = -light.direction;
    }
    r.nl = dot(n, r.L);
    r.shadowed = false;
    if (!(r.nl > 0 && s.shadows)) continue;
    rays[queued] = {origin, r.L};
    tmax[queued] = dist;
    which[queued++] = static_cast<int>(l);
    if (queued == 8) flush();
  }
  if (queued > 0) flush();
}

// The fragment of lobe `m` (the hit's material or its clearcoat) lit along `lp`.
Lit classify_lobe(const Material& m, const Sample& f, const LightPath& lp) {
  const Vec3& n = f.hit.n;
  Lit r{};
  r.nl = lp.nl;
  if (m.model == SpecModel::kPhong) {
    const Vec3 R = n * (2.0 * r.nl) - lp.L;  // mirror direction of L about N
    r.t = dot(R, f.v);
  } else {
    const Vec3 h = lp.L + f.v;
    const double hl = length(h);
    r.t = hl > 1e-12 ? dot(n, h * (1.0 / hl)) : 0.0;
  }
  r.code = static_cast<std::int32_t>(encode(r.t, kCos));
  if (r.nl <= 0) {
    r.fate = Fate::kLightBehind;
  } else if (lp.shadowed) {
    r.fate = Fate::kShadow;
  } else if (!m.specular_on) {
    r.fate = Fate::kSpecularOff;
  } else if (r.code <= 0) {
    r.fate = Fate::kCosNonpositive;
  } else {
    r.fate = Fate::kSent;
  }
  return r;
}

// The lobes of the hit's material: itself, then its clearcoat when it has one.
int lobes(const Scene& s, std::uint32_t material, std::uint32_t out[2]) {
  out[0] = material;
  const int coat = s.materials[material].coat;
  if (coat < 0) return 1;
  out[1] = static_cast<std::uint32_t>(coat);
  return 2;
}

bool lit_specular(Fate f) { return f == Fate::kSent || f == Fate::kCosNonpositive; }

void put(std::vector<float>& img, std::size_t p, const Vec3& c) {
  img[3 * p] = static_cast<float>(c.x);
  img[3 * p + 1] = static_cast<float>(c.y);
  img[3 * p + 2] = static_cast<float>(c.z);
}
Vec3 get(const std::vector<float>& img, std::size_t p) {
  return {img[3 * p], img[3 * p + 1], img[3 * p + 2]};
}

void count_culled(Fate f, Counts& c) {
  switch (f) {
    case Fate::kSent:
      break;
    case Fate::kLightBehind:
      ++c.light_behind;
      break;
    case Fate::kShadow:
      ++c.shadow;
      break;
    case Fate::kSpecularOff:
      ++c.specular_off;
      break;
    case Fate::kCosNonpositive:
      ++c.cos_nonpositive;
      break;
  }
}

// What one band of rows produced; bands are merged in order, so the result does not depend on
// which thread rendered which band.
struct Band {
  std::vector<SpecTerm> terms;
  Counts counts;
  std::vector<std::uint64_t> fragments;  // per material
};

struct Images {
  std::vector<float>& base;  // ambient + diffuse: what the hardware image adds its specular to
  std::vector<float>& ref;
};

// One hit pixel: its diffuse colour, the reference, and the fragments (one per light and lobe)
// for the unit.
void light_pixel(const Scene& s, const Tracer& tracer, const Sample& f, std::uint32_t p, bool cull,
                 Images im, Band* out) {
  const Material& m = s.materials[f.hit.material];
  Vec3 col = s.ambient * m.diffuse + m.emission;
  Vec3 spec_ref;
  std::uint32_t lobe[2];
  const int nlobes = lobes(s, f.hit.material, lobe);
  thread_local std::vector<LightPath> paths;
  if (!m.unlit) light_paths(s, tracer, f, &paths);
  for (int l = 0; l < static_cast<int>(s.lights.size()); ++l) {
    if (m.unlit) break;
    const LightPath& lp = paths[l];
    const Vec3& lc = s.lights[l].color;
    if (lp.nl > 0 && !lp.shadowed) col += m.diffuse * lc * lp.nl;
    for (int k = 0; k < nlobes; ++k) {
      const Material& lm = s.materials[lobe[k]];
      const Lit r = classify_lobe(lm, f, lp);
      ++out->counts.fragments;
      ++out->fragments[lobe[k]];
      if (lit_specular(r.fate))
        spec_ref += lm.specular * lc * ref_pow(std::clamp(r.t, 0.0, 1.0), lm.n);
      if (cull && r.fate != Fate::kSent) {
        count_culled(r.fate, out->counts);
        continue;
      }
      out->terms.push_back({p, static_cast<std::uint16_t>(lobe[k]), static_cast<std::uint8_t>(l),
                            lit_specular(r.fate), r.code, static_cast<std::uint32_t>(lm.n), 0});
    }
  }
  ++out->counts.hit_pixels;
  put(im.base, p, col);
  // The references add their specular term to the same float base the hardware image uses,
  // so that a pixel whose specular terms agree is identical in both. (The quantised-input
  // reference depends only on the unit's input: shade() adds it once per distinct input.)
  put(im.ref, p, get(im.base, p) + spec_ref);
}

void render_band(const Scene& s, const Tracer& tracer, const CameraRays& cam, int y0, bool cull,
                 Images im, Band* out) {
  out->fragments.assign(s.materials.size(), 0);
  const int y1 = std::min(s.height, y0 + kBandRows);
  out->terms.reserve(static_cast<std::size_t>(y1 - y0) * s.width * s.lights.size());
  Ray rays[8];
  bool found[8];
  for (int y = y0; y < y1; ++y) {
    for (int x0 = 0; x0 < s.width; x0 += 8) {  // primary rays in packets of 8 along the row
      const int n = std::min(8, s.width - x0);
      for (int i = 0; i < n; ++i) rays[i] = cam.at(x0 + i, y);
      Hit hits[8];
      tracer.nearest8(rays, n, hits, found);
      for (int i = 0; i < n; ++i) {
        const auto p = static_cast<std::uint32_t>(static_cast<std::size_t>(y) * s.width + x0 + i);
        if (found[i]) {
          light_pixel(s, tracer, {hits[i], -rays[i].d}, p, cull, im, out);
        } else {
          put(im.base, p, s.background);
          put(im.ref, p, s.background);
        }
      }
    }
  }
}

// Every band, on `threads` threads taking the next band as they finish one.
std::vector<Band> render_bands(const Scene& s, const Tracer& tracer, bool cull, int threads,
                               Images im) {
  const CameraRays cam(s.camera, s.width, s.height);
  std::vector<Band> bands((s.height + kBandRows - 1) / kBandRows);
  util::parallel_for(bands.size(), static_cast<unsigned>(std::max(0, threads)), [&](std::size_t b) {
    render_band(s, tracer, cam, static_cast<int>(b) * kBandRows, cull, im, &bands[b]);
  });
  return bands;
}

// Distinct (n, cos_code) keys, sorted, so the stream is ordered by n then cos; every term gets
// the index of its key. Without dedup, one input per term.
void dedup(Frame& fr, bool on) {
  if (!on) {
    fr.inputs.reserve(fr.terms.size());
    for (std::size_t k = 0; k < fr.terms.size(); ++k) {
      fr.inputs.push_back({fr.terms[k].cos_code, fr.terms[k].n});
      fr.terms[k].input = static_cast<std::uint32_t>(k);
    }
    return;
  }
  std::vector<std::uint32_t> keys(fr.terms.size());
  for (std::size_t k = 0; k < keys.size(); ++k)
    keys[k] = input_key(fr.terms[k].cos_code, fr.terms[k].n);
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  fr.inputs.reserve(keys.size());
  for (std::uint32_t kk : keys)
    fr.inputs.push_back({static_cast<std::int32_t>(kk & 0xFFFFu) + kCosMinCode, kk >> 16});
  for (SpecTerm& t : fr.terms) {
    t.input = static_cast<std::uint32_t>(
        std::lower_bound(keys.begin(), keys.end(), input_key(t.cos_code, t.n)) - keys.begin());
  }
}

// Per material: fragments sent and the distinct inputs among them.
void material_stats(Frame& fr, const std::vector<std::uint64_t>& fragments) {
  fr.materials.assign(fragments.size(), {});
  std::vector<std::uint64_t> pairs;  // (material, input) keys
  pairs.reserve(fr.terms.size());
  for (const SpecTerm& t : fr.terms) {
    ++fr.materials[t.material].sent;
    pairs.push_back((static_cast<std::uint64_t>(t.material) << 32) | t.input);
  }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  for (std::uint64_t k : pairs) ++fr.materials[k >> 32].distinct;
  for (std::size_t m = 0; m < fragments.size(); ++m) fr.materials[m].fragments = fragments[m];
}

// base + the unit's specular factor (hw) and base + cos^n of the decoded input (ref_q), both
// looked up per distinct input; terms arrive grouped by pixel.
void shade(const Scene& s, const std::vector<float>& base, Frame& fr) {
  std::vector<double> pow_q(fr.inputs.size());
  for (std::size_t k = 0; k < fr.inputs.size(); ++k)
    pow_q[k] = ref_pow(ref_t(fr.inputs[k].cos_code), static_cast<int>(fr.inputs[k].n_code));
  fr.hw = base;
  fr.ref_q = base;
  for (std::size_t k = 0; k < fr.terms.size();) {
    const std::uint32_t p = fr.terms[k].pixel;
    Vec3 spec, spec_q;
    for (; k < fr.terms.size() && fr.terms[k].pixel == p; ++k) {
      const SpecTerm& t = fr.terms[k];
      if (!t.contributes) continue;
      const Vec3 kl = s.materials[t.material].specular * s.lights[t.light].color;
      spec += kl * decode(fr.outputs[t.input].spec, kOut);
      spec_q += kl * pow_q[t.input];
    }
    put(fr.hw, p, get(base, p) + spec);
    put(fr.ref_q, p, get(base, p) + spec_q);
  }
}

void merge(Counts& into, const Counts& c) {
  into.hit_pixels += c.hit_pixels;
  into.fragments += c.fragments;
  into.light_behind += c.light_behind;
  into.shadow += c.shadow;
  into.specular_off += c.specular_off;
  into.cos_nonpositive += c.cos_nonpositive;
}

}  // namespace

Frame render(const Scene& s, const RenderOptions& opts) {
  util::Stopwatch t0;
  const Tracer tracer(s);
  const double bvh = t0.seconds();
  ResultCache cache(opts.engine, *opts.arch);
  Frame fr = render(s, tracer, opts, cache);
  fr.times.bvh = bvh;
  return fr;
}

Frame render(const Scene& s, const Tracer& tracer, const RenderOptions& opts, ResultCache& cache) {
  if (s.materials.size() > 65535 || s.lights.size() > 255)
    throw std::invalid_argument("too many materials or lights");
  Frame fr;
  fr.width = s.width;
  fr.height = s.height;
  const std::size_t npix = static_cast<std::size_t>(s.width) * s.height;
  std::vector<float> base(3 * npix);
  fr.ref.resize(3 * npix);
  Counts& c = fr.counts;
  c.pixels = npix;

  // ---- ray casting and lighting: diffuse, dot products, cull, quantise, the references ----
  util::Stopwatch t0;
  const std::clock_t cpu0 = std::clock();
  std::vector<Band> bands = render_bands(s, tracer, opts.cull, opts.threads, {base, fr.ref});
  fr.times.ray_cast_lighting = t0.seconds();
  fr.times.ray_cast_lighting_cpu = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;

  // ---- gather the bands' fragments in raster order, dedup ----
  t0.restart();
  std::vector<std::uint64_t> fragments(s.materials.size(), 0);
  std::size_t nterms = 0;
  for (const Band& b : bands) nterms += b.terms.size();
  fr.terms.reserve(nterms);
  for (Band& b : bands) {
    merge(c, b.counts);
    for (std::size_t m = 0; m < fragments.size(); ++m) fragments[m] += b.fragments[m];
    fr.terms.insert(fr.terms.end(), b.terms.begin(), b.terms.end());
    std::vector<SpecTerm>().swap(b.terms);
  }
  c.sent = fr.terms.size();
  dedup(fr, opts.dedup);
  c.distinct = fr.inputs.size();
  material_stats(fr, fragments);
  fr.times.dedup = t0.seconds();

  // ---- simulate: each distinct input the cache does not hold yet ----
  t0.restart();
  fr.outputs = cache.lookup(fr.inputs, &fr.unit, &c.new_inputs);
  c.cache_hits = c.distinct - c.new_inputs;
  fr.times.simulate = t0.seconds();

  t0.restart();
  shade(s, base, fr);
  fr.times.shade = t0.seconds();
  return fr;
}

PixelInfo inspect_pixel(const Scene& s, int x, int y) {
  const Tracer tracer(s);
  const CameraRays cam(s.camera, s.width, s.height);
  const Ray r = cam.at(x, y);
  PixelInfo info;
  Sample smp;
  if (!tracer.nearest(r, &smp.hit)) return info;
  smp.v = -r.d;
  info.hit = true;
  info.object = smp.hit.object;
  std::uint32_t lobe[2];
  const int nlobes = lobes(s, smp.hit.material, lobe);
  std::vector<LightPath> paths;
  light_paths(s, tracer, smp, &paths);
  for (int l = 0; l < static_cast<int>(s.lights.size()); ++l) {
    if (s.materials[smp.hit.material].unlit) break;
    const LightPath& lp = paths[l];
    for (int k = 0; k < nlobes; ++k) {
      const Material& lm = s.materials[lobe[k]];
      const Lit lt = classify_lobe(lm, smp, lp);
      info.fragments.push_back({l, lt.fate, lt.nl, lt.t, lt.code, lm.n, lm.lobe});
    }
  }
  return info;
}

}  // namespace brdf::scene
