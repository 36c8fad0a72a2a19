#include "sim/scene/scene_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "model/arch.hpp"
#include "model/fixed.hpp"
#include "model/formats.hpp"
#include "model/reference.hpp"
#include "sim/util/fs.hpp"
#include "sim/util/provenance.hpp"

namespace brdf::scene {

SceneImages make_images(const Frame& fr) {
  SceneImages im;
  im.ref = tone_map(fr.ref, fr.width, fr.height);
  im.ref_q = tone_map(fr.ref_q, fr.width, fr.height);
  im.hw = tone_map(fr.hw, fr.width, fr.height);
  im.hw_vs_ref = diff_stats(im.hw, im.ref);
  im.hw_vs_ref_q = diff_stats(im.hw, im.ref_q);
  im.ref_q_vs_ref = diff_stats(im.ref_q, im.ref);
  im.scale = heat_scale(std::max(im.hw_vs_ref.max, im.hw_vs_ref_q.max));
  return im;
}

namespace {

const char* kLegendTitle =
    "8-bit difference (largest channel of a pixel; black: identical), square-root colour scale";

}  // namespace

Image heat_map_figure(const SceneImages& im) {
  const Image heat = heat_map(im.hw, im.ref, im.scale);
  return grid(
      {captioned(heat, "heat map: hardware vs reference cos^n(t), t the exact dot product")}, 1,
      heat_legend(heat.width, im.scale, kLegendTitle), 0);
}

Image side_by_side_figure(const SceneImages& im, const std::string& hw_label, int width) {
  std::vector<Image> panels = {
      captioned(im.ref, "reference: cos^n(t), t = exact dot product (double)"),
      captioned(im.hw, "hardware: " + hw_label + ", t quantised to Q1.14"),
      captioned(heat_map(im.hw, im.ref, im.scale), "heat map: hardware vs reference"),
      captioned(heat_map(im.hw, im.ref_q, im.scale),
                "heat map: hardware vs cos^n(quantised t): the unit alone"),
  };
  const int w = 2 * panels[0].width + 4;
  Image out = grid(panels, 2, heat_legend(w, im.scale, kLegendTitle));
  return resize_to_width(out, width);
}

nlohmann::ordered_json diff_json(const DiffStats& d) {
  nlohmann::ordered_json j;
  j["max_8bit"] = d.max;
  // Where it occurs: a pixel to hand to --trace-pixel.
  j["max_at"] =
      d.max > 0 ? nlohmann::ordered_json::array({d.max_x, d.max_y}) : nlohmann::ordered_json();
  j["mean_8bit"] = d.mean;
  // JSON has no infinity: identical images report psnr_db null and identical true.
  j["psnr_db"] =
      std::isinf(d.psnr_db) ? nlohmann::ordered_json() : nlohmann::ordered_json(d.psnr_db);
  j["identical"] = d.pixels_differing == 0;
  j["pixels_differing"] = d.pixels_differing;
  j["share_pixels_differing"] = d.share_differing;
  return j;
}

namespace {

// The unit inputs of `info`'s sent fragments, checked against those the frame sent for pixel
// `pix`, in the same order: the trace must show the frame's own transactions.
std::vector<sim::Vector> sent_inputs(const PixelInfo& info, const Frame& fr, std::uint32_t pix,
                                     std::vector<const SpecTerm*>& sent) {
  for (const auto& t : fr.terms) {
    if (t.pixel == pix) sent.push_back(&t);
  }
  std::vector<sim::Vector> vec;
  for (const auto& f : info.fragments) {
    if (f.fate == Fate::kSent) vec.push_back({f.cos_code, static_cast<std::uint32_t>(f.n)});
  }
  bool same = vec.size() == sent.size();
  for (std::size_t k = 0; same && k < vec.size(); ++k) {
    same = vec[k].cos_code == sent[k]->cos_code && vec[k].n_code == sent[k]->n;
  }
  if (!same) throw std::runtime_error("trace: pixel re-trace disagrees with the frame");
  return vec;
}

}  // namespace

PixelTrace trace_pixel(const Scene& scene, const Frame& fr, int x, int y, const arch::Config& arch,
                       const std::string& fst_path) {
  const PixelInfo info = inspect_pixel(scene, x, y);
  const std::uint32_t pix = static_cast<std::uint32_t>(y) * scene.width + x;
  std::vector<const SpecTerm*> sent;
  const std::vector<sim::Vector> vec = sent_inputs(info, fr, pix, sent);
  PixelTrace pt;
  pt.hit = info.hit;
  pt.transactions = vec.size();
  pt.json = {{"x", x}, {"y", y}, {"hit", info.hit}, {"object", info.object}};
  std::vector<UnitResult> res;
  if (vec.empty()) {
    pt.json["fst"] = nullptr;
  } else {
    UnitRunStats st;
    // Traced into a temporary name and renamed: a failed run leaves no partial FST.
    const std::string tmp = fst_path + ".tmp";
    try {
      res = trace_unit(vec, arch, tmp, &st);
    } catch (...) {
      std::remove(tmp.c_str());
      throw;
    }
    util::replace_file(tmp, fst_path);
    pt.json["fst"] = fst_path;
    pt.json["cycles"] = st.cycles;
  }
  nlohmann::ordered_json frags = nlohmann::ordered_json::array();
  std::size_t k = 0;
  for (const auto& f : info.fragments) {
    nlohmann::ordered_json jf = {{"light", f.light},       {"fate", fate_name(f.fate)},
                                 {"n_dot_l", f.n_dot_l},   {"t", f.t},
                                 {"cos_code", f.cos_code}, {"n", f.n},
                                 {"lobe", f.lobe}};
    if (f.fate == Fate::kSent) {
      if (res[k] != fr.outputs[sent[k]->input])
        throw std::runtime_error("trace: RTL result differs from the frame's");
      jf["spec_code"] = res[k].spec;
      jf["spec"] = decode(res[k].spec, kOut);
      jf["reference_t_pow_n"] = ref_pow(std::clamp(f.t, 0.0, 1.0), f.n);
      ++k;
    }
    frags.push_back(jf);
  }
  pt.json["fragments"] = frags;
  return pt;
}

nlohmann::ordered_json camera_json(const Camera& c, const std::string& source) {
  return {{"source", source},
          {"position", {c.position.x, c.position.y, c.position.z}},
          {"look_at", {c.look_at.x, c.look_at.y, c.look_at.z}},
          {"up", {c.up.x, c.up.y, c.up.z}},
          {"fov_y_deg", c.fov_y_deg}};
}

nlohmann::ordered_json materials_json(const Scene& s, const Frame& fr) {
  nlohmann::ordered_json all = nlohmann::ordered_json::array();
  for (std::size_t k = 0; k < s.materials.size(); ++k) {
    const Material& m = s.materials[k];
    const MaterialStats st = k < fr.materials.size() ? fr.materials[k] : MaterialStats{};
    nlohmann::ordered_json j;
    j["name"] = m.name;
    j["lobe"] = m.lobe;
    j["ns"] = m.ns;
    j["n"] = m.n;
    j["illum"] = m.illum >= 0 ? nlohmann::ordered_json(m.illum) : nlohmann::ordered_json();
    j["ks"] = {m.specular.x, m.specular.y, m.specular.z};
    j["specular_on"] = m.specular_on;
    if (!m.specular_on) j["reason_off"] = m.reason_off;
    if (m.ns_clamp != 0) j["ns_clamped"] = m.ns_clamp < 0 ? "below 1" : "above 1000";
    if (!m.mapping.empty()) j["n_from"] = m.mapping;
    if (std::max({m.emission.x, m.emission.y, m.emission.z}) > 0)
      j[m.unlit ? "unlit_color" : "emission"] = {m.emission.x, m.emission.y, m.emission.z};
    j["fragments"] = st.fragments;
    j["fragments_sent"] = st.sent;
    j["distinct_inputs"] = st.distinct;
    all.push_back(j);
  }
  return all;
}

std::vector<std::uint32_t> n_values(const Frame& fr) {
  std::vector<std::uint32_t> n;
  for (const auto& v : fr.inputs) {
    if (n.empty() || n.back() != v.n_code) n.push_back(v.n_code);
  }
  std::sort(n.begin(), n.end());  // inputs are sorted by n already, unless dedup was off
  n.erase(std::unique(n.begin(), n.end()), n.end());
  return n;
}

nlohmann::ordered_json metrics_json(const Scene& s, const Frame& fr, const SceneImages& im,
                                    const RunInfo& run) {
  const Counts& c = fr.counts;
  nlohmann::ordered_json j;
  j["provenance"] = util::provenance();
  j["scene"] = run.scene_file;
  j["engine"] = run.engine;
  j["arch"] = run.arch->name;
  j["image"] = {{"width", fr.width}, {"height", fr.height}};
  j["camera"] = camera_json(s.camera, s.camera_source);
  j["lights"] = {{"source", s.light_source}, {"count", s.lights.size()}};
  nlohmann::ordered_json f;
  f["pixels"] = c.pixels;
  f["hit_pixels"] = c.hit_pixels;
  f["total"] = c.fragments;
  f["culled"] = c.culled();
  f["culled_by"] = {{"light_behind", c.light_behind},
                    {"shadow", c.shadow},
                    {"specular_off", c.specular_off},
                    {"cos_nonpositive", c.cos_nonpositive}};
  f["sent"] = c.sent;
  f["distinct_inputs"] = c.distinct;
  f["distinct_inputs_simulated"] = c.new_inputs;
  f["cache_hits"] = c.cache_hits;
  f["reuse_factor"] =
      c.distinct ? static_cast<double>(c.sent) / static_cast<double>(c.distinct) : 0.0;
  j["fragments"] = f;
  j["materials"] = materials_json(s, fr);
  std::uint64_t below = 0, above = 0;
  for (const Material& m : s.materials) (m.ns_clamp < 0 ? below : above) += m.ns_clamp != 0;
  j["ns_clamped"] = {{"below_1", below}, {"above_1000", above}};
  j["n_values_seen"] = n_values(fr);
  j["ignored"] = s.notes;
  j["unit"] = {{"transactions", fr.unit.transactions},
               {"cycles", run.engine == "rtl" ? nlohmann::ordered_json(fr.unit.cycles)
                                              : nlohmann::ordered_json()},
               {"lanes", fr.unit.lanes},
               {"latency_cycles", run.arch->latency_cycles}};  // its latency, not the paper's
  nlohmann::ordered_json d;
  d["hardware_vs_reference"] = diff_json(im.hw_vs_ref);
  d["hardware_vs_reference"]["reference"] = "cos^n(t), t the exact double dot product";
  d["input_quantisation"] = diff_json(im.ref_q_vs_ref);
  d["input_quantisation"]["compares"] = "cos^n(decoded Q1.14 code) against cos^n(t)";
  d["unit_alone"] = diff_json(im.hw_vs_ref_q);
  d["unit_alone"]["compares"] = "hardware against cos^n(decoded Q1.14 code)";
  d["heat_map_scale_8bit"] = im.scale;
  j["difference"] = d;
  nlohmann::ordered_json t;
  for (const auto& [name, s] : run.extra_times) {
    if (name == "parse") t[name] = s;
  }
  t["bvh_build"] = fr.times.bvh;
  t["ray_cast_lighting"] = fr.times.ray_cast_lighting;
  t["dedup"] = fr.times.dedup;
  t["simulate"] = fr.times.simulate;
  t["shade"] = fr.times.shade;
  double total = fr.times.total();
  for (const auto& [name, s] : run.extra_times) {
    if (name != "parse") t[name] = s;
    total += s;
  }
  t["total"] = total;
  j["wall_time_s"] = t;
  j["cpu_time_s"] = {{"ray_cast_lighting", fr.times.ray_cast_lighting_cpu}};
  j["trace_pixel"] = run.trace;
  j["outputs"] = run.outputs;
  return j;
}

namespace {

std::string grouped(std::uint64_t v) {
  std::string s = std::to_string(v);
  for (int i = static_cast<int>(s.size()) - 3; i > 0; i -= 3)
    s.insert(static_cast<std::size_t>(i), ",");
  return s;
}

std::string pct(std::uint64_t part, std::uint64_t whole) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f %%", whole ? 100.0 * part / whole : 0.0);
  return b;
}

std::string diff_line(const DiffStats& d) {
  char b[160];
  if (d.pixels_differing == 0) return "identical";
  std::snprintf(b, sizeof b, "max %3d at %d,%d  mean %.4f  PSNR %.2f dB  pixels differing %.3f %%",
                d.max, d.max_x, d.max_y, d.mean, d.psnr_db, 100.0 * d.share_differing);
  return b;
}

}  // namespace

std::string materials_table(const Scene& s, const Frame& fr) {
  std::ostringstream o;
  char b[256];
  std::snprintf(b, sizeof b, "  %-24s %-9s %8s %5s %5s %-16s %-28s %10s %10s %9s\n", "material",
                "lobe", "Ns", "n", "illum", "Ks", "specular", "fragments", "sent", "distinct");
  o << b;
  const auto j = materials_json(s, fr);
  for (const auto& m : j) {
    char ks[48], ns[16];
    std::snprintf(ks, sizeof ks, "%.2f,%.2f,%.2f", m["ks"][0].get<double>(),
                  m["ks"][1].get<double>(), m["ks"][2].get<double>());
    std::snprintf(ns, sizeof ns, "%g", m["ns"].get<double>());
    const std::string on =
        m["specular_on"].get<bool>() ? "on" : "off: " + m["reason_off"].get<std::string>();
    const std::string illum = m["illum"].is_null() ? "-" : std::to_string(m["illum"].get<int>());
    std::string name = m["name"].get<std::string>();
    if (name.size() > 24) name = name.substr(0, 21) + "...";
    std::snprintf(b, sizeof b, "  %-24s %-9s %8s %5d %5s %-16s %-28s %10s %10s %9s\n", name.c_str(),
                  m["lobe"].get<std::string>().c_str(), ns, m["n"].get<int>(), illum.c_str(), ks,
                  on.c_str(), grouped(m["fragments"].get<std::uint64_t>()).c_str(),
                  grouped(m["fragments_sent"].get<std::uint64_t>()).c_str(),
                  grouped(m["distinct_inputs"].get<std::uint64_t>()).c_str());
    o << b;
  }
  return o.str();
}

std::string summary_table(const Scene& s, const Frame& fr, const SceneImages& im,
                          const RunInfo& run) {
  const Counts& c = fr.counts;
  std::ostringstream o;
  char b[200];
  o << "scene " << run.scene_file << "  " << fr.width << "x" << fr.height << "  engine "
    << run.engine << "  arch " << run.arch->name << "\n"
    << "camera: " << s.camera_source << "; lights: " << s.light_source << " (" << s.lights.size()
    << ")\n\n";
  auto row = [&](const std::string& name, const std::string& value, const std::string& note = "") {
    std::snprintf(b, sizeof b, "  %-34s %15s  %s\n", name.c_str(), value.c_str(), note.c_str());
    o << b;
  };
  o << "work\n";
  row("pixels (hit)", grouped(c.pixels), grouped(c.hit_pixels) + " hit");
  row("fragments (hit pixel x light x lobe)", grouped(c.fragments));
  row("culled", grouped(c.culled()), pct(c.culled(), c.fragments));
  row("  light behind (N.L <= 0)", grouped(c.light_behind));
  row("  in shadow", grouped(c.shadow));
  row("  specular off", grouped(c.specular_off));
  row("  cos code <= 0", grouped(c.cos_nonpositive));
  row("sent (needed the unit)", grouped(c.sent), pct(c.sent, c.fragments));
  std::snprintf(b, sizeof b, "each reused %.1f times",
                c.distinct ? double(c.sent) / c.distinct : 0.0);
  row("distinct (cos_code, n)", grouped(c.distinct), b);
  row("distinct (cos_code, n) simulated", grouped(c.new_inputs),
      grouped(c.cache_hits) + " from the result cache");
  row("unit transactions", grouped(fr.unit.transactions));
  row("unit cycles", run.engine == "rtl" ? grouped(fr.unit.cycles) : "-",
      run.engine == "rtl" ? std::to_string(fr.unit.lanes) + " units in lockstep"
                          : "(golden engine)");
  o << "\nmaterials\n" << materials_table(s, fr);
  std::string ns;
  for (std::uint32_t n : n_values(fr)) ns += (ns.empty() ? "" : " ") + std::to_string(n);
  o << "  n values the unit saw: " << (ns.empty() ? "none" : ns) << "\n";
  for (const auto& note : s.notes) o << "  note: " << note << "\n";
  o << "\ndifference (8-bit sRGB)\n";
  o << "  hardware vs reference cos^n(t)      " << diff_line(im.hw_vs_ref) << "\n";
  o << "    of which input quantisation       " << diff_line(im.ref_q_vs_ref) << "\n";
  o << "    of which the unit alone           " << diff_line(im.hw_vs_ref_q) << "\n";
  o << "\nwall time (s)\n";
  const auto j = metrics_json(s, fr, im, run);
  for (const auto& [name, s] : j["wall_time_s"].items()) {
    std::snprintf(b, sizeof b, "  %-24s %8.3f\n", name.c_str(), s.get<double>());
    o << b;
  }
  std::snprintf(b, sizeof b, "  (ray_cast_lighting: %.3f CPU s over every thread)\n",
                fr.times.ray_cast_lighting_cpu);
  o << b;
  return o.str();
}

}  // namespace brdf::scene
