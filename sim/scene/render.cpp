#include "sim/scene/render.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "model/fixed.hpp"
#include "model/formats.hpp"
#include "model/reference.hpp"
#include "sim/scene/geometry.hpp"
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

constexpr int kBandRows = 32;  // raster and lighting alternate per band of rows: a small G-buffer

// Primary rays of a pinhole camera through pixel centres.
class CameraRays {
 public:
  CameraRays(const Camera& c, int w, int h) : o_(c.position), w_(w), h_(h) {
    fwd_ = normalize(c.look_at - c.position);
    right_ = normalize(cross(c.up, fwd_));
    up_ = cross(fwd_, right_);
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

Lit classify(const Scene& s, const Tracer& tracer, const Sample& f, int l) {
  const Light& light = s.lights[l];
  const Material& m = s.objects[f.hit.object].material;
  const Vec3& n = f.hit.n;
  Vec3 L;
  double dist = std::numeric_limits<double>::infinity();
  if (light.type == LightType::kPoint) {
    const Vec3 d = light.position - f.hit.p;
    dist = length(d);
    L = dist > 0 ? d * (1.0 / dist) : n;
  } else {
    L = -light.direction;
  }
  Lit r{};
  r.nl = dot(n, L);
  if (m.model == SpecModel::kPhong) {
    const Vec3 R = n * (2.0 * r.nl) - L;  // mirror direction of L about N
    r.t = dot(R, f.v);
  } else {
    const Vec3 h = L + f.v;
    const double hl = length(h);
    r.t = hl > 1e-12 ? dot(n, h * (1.0 / hl)) : 0.0;
  }
  r.code = static_cast<std::int32_t>(encode(r.t, kCos));
  if (r.nl <= 0) {
    r.fate = Fate::kLightBehind;
  } else if (s.shadows &&
             tracer.occluded({f.hit.p + f.hit.n_geo * (1e-7 * (1.0 + length(f.hit.p))), L}, 0.0,
                             dist)) {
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

bool lit(Fate f) { return f != Fate::kLightBehind && f != Fate::kShadow; }
bool lit_specular(Fate f) { return f == Fate::kSent || f == Fate::kCosNonpositive; }

void put(std::vector<float>& img, std::size_t p, const Vec3& c) {
  img[3 * p] = static_cast<float>(c.x);
  img[3 * p + 1] = static_cast<float>(c.y);
  img[3 * p + 2] = static_cast<float>(c.z);
}
Vec3 get(const std::vector<float>& img, std::size_t p) {
  return {img[3 * p], img[3 * p + 1], img[3 * p + 2]};
}

}  // namespace

Frame render(const Scene& s, const RenderOptions& opts) {
  if (!is_arch(opts.arch)) throw std::invalid_argument("unknown architecture '" + opts.arch + "'");
  if (s.objects.size() > 65535 || s.lights.size() > 255)
    throw std::invalid_argument("too many objects or lights");
  Frame fr;
  fr.width = s.width;
  fr.height = s.height;
  const std::size_t npix = static_cast<std::size_t>(s.width) * s.height;
  std::vector<float> base(3 * npix);
  fr.ref.resize(3 * npix);
  fr.ref_q.resize(3 * npix);
  Counts& c = fr.counts;
  c.pixels = npix;

  util::Stopwatch t0;
  const Tracer tracer(s);
  const CameraRays cam(s.camera, s.width, s.height);
  fr.times.raster += t0.seconds();

  std::vector<Sample> band;
  std::vector<std::uint32_t> band_pixel;
  for (int y0 = 0; y0 < s.height; y0 += kBandRows) {
    const int y1 = std::min(s.height, y0 + kBandRows);
    // ---- raster: primary rays, nearest hit ----
    t0.restart();
    band.clear();
    band_pixel.clear();
    for (int y = y0; y < y1; ++y) {
      for (int x = 0; x < s.width; ++x) {
        const Ray r = cam.at(x, y);
        const std::size_t p = static_cast<std::size_t>(y) * s.width + x;
        Sample smp;
        if (tracer.nearest(r, &smp.hit)) {
          smp.v = -r.d;
          band.push_back(smp);
          band_pixel.push_back(static_cast<std::uint32_t>(p));
        } else {
          put(base, p, s.background);
          put(fr.ref, p, s.background);
          put(fr.ref_q, p, s.background);
        }
      }
    }
    fr.times.raster += t0.seconds();
    // ---- lighting: diffuse, specular dot products, cull, quantise, the two references ----
    t0.restart();
    for (std::size_t k = 0; k < band.size(); ++k) {
      const Sample& f = band[k];
      const std::uint32_t p = band_pixel[k];
      const Material& m = s.objects[f.hit.object].material;
      Vec3 col = s.ambient * m.diffuse;
      Vec3 spec_ref, spec_q;
      for (int l = 0; l < static_cast<int>(s.lights.size()); ++l) {
        const Lit r = classify(s, tracer, f, l);
        const Vec3& lc = s.lights[l].color;
        ++c.fragments;
        if (lit(r.fate)) col += m.diffuse * lc * r.nl;
        if (lit_specular(r.fate)) {
          spec_ref += m.specular * lc * ref_pow(std::clamp(r.t, 0.0, 1.0), m.n);
          spec_q += m.specular * lc * ref_pow(ref_t(r.code), m.n);
        }
        if (opts.cull) {
          switch (r.fate) {
            case Fate::kSent:
              break;
            case Fate::kLightBehind:
              ++c.light_behind;
              continue;
            case Fate::kShadow:
              ++c.shadow;
              continue;
            case Fate::kSpecularOff:
              ++c.specular_off;
              continue;
            case Fate::kCosNonpositive:
              ++c.cos_nonpositive;
              continue;
          }
        }
        fr.terms.push_back({p, static_cast<std::uint16_t>(f.hit.object),
                            static_cast<std::uint8_t>(l), lit_specular(r.fate), r.code,
                            static_cast<std::uint32_t>(m.n), 0});
      }
      ++c.hit_pixels;
      put(base, p, col);
      // The references add their specular term to the same float base the hardware image uses,
      // so that a pixel whose specular terms agree is identical in both.
      put(fr.ref, p, get(base, p) + spec_ref);
      put(fr.ref_q, p, get(base, p) + spec_q);
    }
    fr.times.lighting += t0.seconds();
  }
  c.sent = fr.terms.size();

  // ---- dedup: distinct (n, cos_code) keys, sorted, so the stream is ordered by n then cos ----
  t0.restart();
  auto key = [](const SpecTerm& t) {
    return (static_cast<std::uint32_t>(t.n) << 16) |
           static_cast<std::uint32_t>(t.cos_code - kCosMinCode);
  };
  if (opts.dedup) {
    std::vector<std::uint32_t> keys(fr.terms.size());
    for (std::size_t k = 0; k < keys.size(); ++k) keys[k] = key(fr.terms[k]);
    std::sort(keys.begin(), keys.end());
    keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
    fr.inputs.reserve(keys.size());
    for (std::uint32_t kk : keys) {
      fr.inputs.push_back({static_cast<std::int32_t>(kk & 0xFFFFu) + kCosMinCode, kk >> 16});
    }
    for (SpecTerm& t : fr.terms) {
      t.input = static_cast<std::uint32_t>(std::lower_bound(keys.begin(), keys.end(), key(t)) -
                                           keys.begin());
    }
  } else {
    fr.inputs.reserve(fr.terms.size());
    for (std::size_t k = 0; k < fr.terms.size(); ++k) {
      fr.inputs.push_back({fr.terms[k].cos_code, fr.terms[k].n});
      fr.terms[k].input = static_cast<std::uint32_t>(k);
    }
  }
  c.distinct = fr.inputs.size();
  fr.times.dedup = t0.seconds();

  // ---- simulate: each distinct input once ----
  t0.restart();
  fr.outputs = run_unit(fr.inputs, opts.engine, opts.arch, &fr.unit);
  fr.times.simulate = t0.seconds();

  // ---- shade: base + the unit's specular factor (terms arrive grouped by pixel) ----
  t0.restart();
  fr.hw = base;
  for (std::size_t k = 0; k < fr.terms.size();) {
    const std::uint32_t p = fr.terms[k].pixel;
    Vec3 spec;
    for (; k < fr.terms.size() && fr.terms[k].pixel == p; ++k) {
      const SpecTerm& t = fr.terms[k];
      if (!t.contributes) continue;
      const double y = decode(fr.outputs[t.input].spec, kOut);
      spec += s.objects[t.object].material.specular * s.lights[t.light].color * y;
    }
    put(fr.hw, p, get(base, p) + spec);
  }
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
  for (int l = 0; l < static_cast<int>(s.lights.size()); ++l) {
    const Lit lt = classify(s, tracer, smp, l);
    info.fragments.push_back(
        {l, lt.fate, lt.nl, lt.t, lt.code, s.objects[smp.hit.object].material.n});
  }
  return info;
}

}  // namespace brdf::scene
