// The renderer's promises: culled fragments never reach the unit and culling changes no pixel
// (per material too); each distinct (cos_code, n) input is simulated exactly once, in a frame
// and across a sequence, and dedup changes no pixel; the RTL image equals the golden-model image
// bit for bit.
#include <catch2/catch.hpp>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "model/arch.hpp"
#include "model/formats.hpp"
#include "sim/scene/image.hpp"
#include "sim/scene/render.hpp"
#include "sim/scene/scene_args.hpp"
#include "sim/scene/scene_parse.hpp"
#include "sim/scene/sequence.hpp"

using namespace brdf;
using namespace brdf::scene;

namespace {

Scene bundled(const std::string& name, int w, int h) {
  std::ifstream in(std::string(BRDF_SCENES_DIR) + "/" + name + ".json");
  REQUIRE(in);
  std::stringstream ss;
  ss << in.rdbuf();
  Scene s = parse_scene(ss.str());
  load_meshes(s, BRDF_SCENES_DIR);
  s.width = w;
  s.height = h;
  return s;
}

RenderOptions golden() {
  RenderOptions o;
  o.engine = Engine::kGolden;
  return o;
}

const char* kWall = R"({
  "image": {"width": 24, "height": 16},
  "camera": {"position": [0, 0, -5], "look_at": [0, 0, 0], "fov_y_deg": 30},
  "objects": [{"type": "plane", "point": [0, 0, 0], "normal": [0, 0, -1],
               "material": {"diffuse": [0.5, 0.5, 0.5], "n": 16, "specular_on": SPEC}}],
  "lights": [{"type": "directional", "direction": DIR}]
})";

Scene wall(bool spec_on, const std::string& dir) {
  std::string t = kWall;
  t.replace(t.find("SPEC"), 4, spec_on ? "true" : "false");
  t.replace(t.find("DIR"), 3, dir);
  return parse_scene(t);
}

// Cycles of a full-rate run of `inputs` on `lanes` units in lockstep: one group of lanes a
// clock, the last result LatencyCycles after the last group.
std::uint64_t lane_cycles(std::uint64_t inputs, int lanes) {
  const auto l = static_cast<std::uint64_t>(lanes);
  return (inputs + l - 1) / l + static_cast<std::uint64_t>(kLatencyCycles);
}

void check_count_sum(const Counts& c) {
  CHECK(c.fragments == c.culled() + c.sent);
  CHECK(c.distinct <= c.sent);
}

}  // namespace

TEST_CASE("culling: a light behind the surface sends nothing to the unit", "[scene][cull]") {
  // The plane faces the camera; the light travels towards the camera, so N.L = -1 everywhere.
  const Frame f = render(wall(true, "[0, 0, -1]"), golden());
  CHECK(f.counts.hit_pixels == f.counts.pixels);
  CHECK(f.counts.light_behind == f.counts.pixels);
  CHECK(f.counts.sent == 0);
  CHECK(f.unit.transactions == 0);
  check_count_sum(f.counts);
}

TEST_CASE("culling: specular off sends nothing to the unit but keeps the diffuse term",
          "[scene][cull]") {
  const Frame on = render(wall(true, "[0, 0, 1]"), golden());
  const Frame off = render(wall(false, "[0, 0, 1]"), golden());
  CHECK(on.counts.sent > 0);
  CHECK(off.counts.specular_off == off.counts.pixels);
  CHECK(off.counts.sent == 0);
  CHECK(off.unit.transactions == 0);
  CHECK(off.hw[0] > 0.4f);  // lit: diffuse 0.5 * N.L 1
  check_count_sum(off.counts);
}

TEST_CASE("culling: exactly the lit, specular-on, cos > 0 fragments reach the unit",
          "[scene][cull]") {
  // Every pixel re-traced on its own must agree with what the frame sent. Between them the two
  // scenes have every reason to cull: shadows and a matte sphere (plane_blinn), light behind
  // (both), cos <= 0 (default: Phong's R.V goes negative on lit fragments; Blinn's N.H does not).
  const char* name = GENERATE("plane_blinn", "default");
  INFO(name);
  const Scene s = bundled(name, 64, 36);
  const Frame f = render(s, golden());
  check_count_sum(f.counts);
  CHECK(f.counts.light_behind > 0);
  if (std::string(name) == "plane_blinn") {
    CHECK(f.counts.shadow > 0);
    CHECK(f.counts.specular_off > 0);
  } else {
    CHECK(f.counts.cos_nonpositive > 0);
  }
  std::map<std::pair<std::uint32_t, int>, const SpecTerm*> sent;
  for (const auto& t : f.terms) sent[{t.pixel, t.light}] = &t;
  REQUIRE(sent.size() == f.terms.size());
  std::uint64_t fragments = 0;
  for (int y = 0; y < s.height; ++y) {
    for (int x = 0; x < s.width; ++x) {
      const PixelInfo p = inspect_pixel(s, x, y);
      for (const auto& fr : p.fragments) {
        ++fragments;
        const auto it = sent.find({static_cast<std::uint32_t>(y * s.width + x), fr.light});
        INFO("pixel " << x << "," << y << " light " << fr.light << " fate " << fate_name(fr.fate));
        if (fr.fate == Fate::kSent) {
          REQUIRE(it != sent.end());
          CHECK(it->second->cos_code == fr.cos_code);
          CHECK(fr.cos_code > 0);
          CHECK(fr.n_dot_l > 0);
        } else {
          CHECK(it == sent.end());
        }
      }
    }
  }
  CHECK(fragments == f.counts.fragments);
}

TEST_CASE("culling is exact: sending every fragment changes no pixel", "[scene][cull]") {
  const Scene s = bundled("plane_blinn", 64, 36);
  RenderOptions all = golden();
  all.cull = false;
  const Frame culled = render(s, golden());
  const Frame full = render(s, all);
  CHECK(full.counts.sent == full.counts.fragments);
  CHECK(full.counts.sent > culled.counts.sent);
  CHECK(full.hw == culled.hw);
  CHECK(full.ref == culled.ref);
}

TEST_CASE("dedup: each distinct (cos_code, n) is simulated once and reused", "[scene][dedup]") {
  const Scene s = bundled("default", 96, 54);
  const Frame f = render(s, golden());
  std::set<std::pair<std::int32_t, std::uint32_t>> keys;
  for (const auto& t : f.terms) keys.insert({t.cos_code, t.n});
  CHECK(f.counts.distinct == keys.size());
  CHECK(f.inputs.size() == keys.size());
  CHECK(f.unit.transactions == keys.size());
  CHECK(f.counts.sent > f.counts.distinct);  // real reuse on this scene
  std::set<std::pair<std::int32_t, std::uint32_t>> inputs;
  for (const auto& v : f.inputs) inputs.insert({v.cos_code, v.n_code});
  CHECK(inputs == keys);  // no input twice, none missing
  for (const auto& t : f.terms) {
    REQUIRE(t.input < f.inputs.size());
    CHECK(f.inputs[t.input].cos_code == t.cos_code);
    CHECK(f.inputs[t.input].n_code == t.n);
  }
  RenderOptions nodedup = golden();
  nodedup.dedup = false;
  const Frame g = render(s, nodedup);
  CHECK(g.unit.transactions == g.counts.sent);
  CHECK(g.hw == f.hw);
}

TEST_CASE("the RTL image equals the golden image bit for bit", "[scene][rtl]") {
  for (const char* name : {"default", "meshes"}) {
    INFO(name);
    const Scene s = bundled(name, 160, 90);
    RenderOptions rtl;
    rtl.engine = Engine::kRtl;
    const Frame r = render(s, rtl);
    const Frame g = render(s, golden());
    REQUIRE(r.inputs.size() == g.inputs.size());
    CHECK(r.unit.transactions == r.counts.distinct);
    // `lanes` results per clock after the pipeline fills: the RTL simulated nothing else.
    REQUIRE(r.unit.lanes >= 1);
    CHECK(r.unit.cycles == lane_cycles(r.counts.distinct, r.unit.lanes));
    std::size_t diff = 0;
    for (std::size_t k = 0; k < r.outputs.size(); ++k) diff += r.outputs[k] != g.outputs[k];
    CHECK(diff == 0);
    CHECK(r.hw == g.hw);
    CHECK(tone_map(r.hw, s.width, s.height) == tone_map(g.hw, s.width, s.height));
  }
}

TEST_CASE("every architecture renders the same image through its RTL and its golden model",
          "[scene][rtl][arch]") {
  const Scene s = bundled("default", 96, 54);
  for (const arch::Config* arch : available_archs()) {
    INFO(arch->name);
    RenderOptions rtl, gold = golden();
    rtl.engine = Engine::kRtl;
    rtl.arch = gold.arch = arch;
    const Frame r = render(s, rtl);
    const Frame g = render(s, gold);
    CHECK(r.unit.transactions == r.counts.distinct);
    CHECK(r.outputs == g.outputs);
    CHECK(r.hw == g.hw);
  }
  // The loop above covers every architecture eval takes: all with brdf_unit's 16-bit input.
  for (const auto& a : arch::all()) {
    INFO(a.name);
    CHECK(renders(a) == (a.cos_width == kCos.width));
  }
}

TEST_CASE("image helpers: sRGB codes, difference statistics", "[scene][image]") {
  CHECK(srgb8(0.0) == 0);
  CHECK(srgb8(1.0) == 255);
  CHECK(srgb8(2.0) == 255);
  CHECK(srgb8(-1.0) == 0);
  CHECK(srgb8(0.5) == 188);  // 255 * (1.055 * 0.5^(1/2.4) - 0.055) = 187.5 -> 188
  Image a(4, 1), b(4, 1);
  b.at(1, 0)[2] = 10;
  const DiffStats d = diff_stats(a, b);
  CHECK(d.max == 10);
  CHECK(d.max_x == 1);
  CHECK(d.pixels_differing == 1);
  CHECK(d.share_differing == 0.25);
  CHECK(d.mean == Approx(10.0 / 12));
  CHECK(std::isinf(diff_stats(a, a).psnr_db));
}

namespace {

Scene showcase(int w, int h) {
  Scene s = model_scene(std::string(BRDF_SCENES_DIR) + "/obj/showcase.obj");
  s.width = w;
  s.height = h;
  s.camera = frame_camera(scene_bounds(s), static_cast<double>(w) / h, true);
  s.lights = default_lights(s.camera, scene_bounds(s));
  return s;
}

}  // namespace

TEST_CASE("OBJ scene: a material whose highlight is off sends nothing to the unit",
          "[scene][cull][obj]") {
  const Scene s = showcase(160, 90);
  const Frame f = render(s, golden());
  REQUIRE(f.materials.size() == s.materials.size());
  std::uint64_t sent = 0, fragments = 0;
  std::set<std::uint32_t> n_on;
  for (std::size_t k = 0; k < s.materials.size(); ++k) {
    const Material& m = s.materials[k];
    const MaterialStats& st = f.materials[k];
    INFO(m.name);
    CHECK(st.fragments > 0);  // every material is in view
    CHECK(st.distinct <= st.sent);
    if (m.specular_on) {
      CHECK(st.sent > 0);
      n_on.insert(static_cast<std::uint32_t>(m.n));
    } else {
      CHECK(st.sent == 0);
      CHECK(st.distinct == 0);
    }
    sent += st.sent;
    fragments += st.fragments;
  }
  CHECK(sent == f.counts.sent);
  CHECK(fragments == f.counts.fragments);
  // One off by illum, one by Ks: the bundled scene has both.
  std::set<std::string> reasons;
  for (const auto& m : s.materials) reasons.insert(m.reason_off);
  CHECK(reasons.count("illum 1 has no highlight") == 1);
  CHECK(reasons.count("Ks = 0") == 1);
  // The unit saw exactly the n of the materials that are on.
  std::set<std::uint32_t> seen;
  for (const auto& v : f.inputs) seen.insert(v.n_code);
  CHECK(seen == n_on);
}

TEST_CASE("OBJ scenes: the RTL image equals the golden image bit for bit", "[scene][rtl][obj]") {
  for (const char* name : {"showcase.obj", "obj_in_json.json"}) {
    INFO(name);
    const Scene s =
        std::string(name) == "showcase.obj" ? showcase(160, 90) : bundled("obj_in_json", 160, 90);
    RenderOptions rtl;
    rtl.engine = Engine::kRtl;
    const Frame r = render(s, rtl);
    const Frame g = render(s, golden());
    CHECK(r.counts.sent > 0);
    CHECK(r.unit.cycles == lane_cycles(r.counts.distinct, r.unit.lanes));
    CHECK(r.outputs == g.outputs);
    CHECK(r.hw == g.hw);
  }
}

TEST_CASE("sequence: one result cache, each distinct input simulated once", "[scene][sequence]") {
  const Scene s = showcase(96, 54);
  std::set<std::uint32_t> all;
  std::uint64_t simulated = 0, distinct_sum = 0;
  std::vector<Frame> frames;
  const std::size_t total =
      render_sequence(s, golden(), 3, 8.0, [&](int k, const Scene& fs, const Frame& fr) {
        INFO("frame " << k);
        CHECK(fr.counts.new_inputs + fr.counts.cache_hits == fr.counts.distinct);
        CHECK(fr.unit.transactions == fr.counts.new_inputs);
        std::uint64_t fresh = 0;
        for (const auto& v : fr.inputs) fresh += all.insert(input_key(v.cos_code, v.n_code)).second;
        CHECK(fresh == fr.counts.new_inputs);  // new = not in any earlier frame
        if (k == 0) CHECK(fr.counts.cache_hits == 0);
        if (k > 0) CHECK(fr.counts.cache_hits > 0);
        simulated += fr.counts.new_inputs;
        distinct_sum += fr.counts.distinct;
        // The cache changes no pixel: the frame alone, with its own fresh cache, is the same image.
        const Frame alone = render(fs, golden());
        CHECK(alone.hw == fr.hw);
        frames.push_back(fr);
      });
  CHECK(total == all.size());
  CHECK(simulated == all.size());
  CHECK(simulated < distinct_sum);
  CHECK(frames[1].hw != frames[0].hw);  // the camera moved
}
