// The pure parts of `brdfsim design` (sim/flow/design.hpp): the candidate grid, the cost fit,
// the cost-ordered prune, the cost order of measured candidates and the manifest line.
#include <catch2/catch.hpp>
#include <fstream>
#include <set>
#include <sstream>

#include "model/arch.hpp"
#include "sim/flow/design.hpp"

using namespace brdf;
using sim::design::Candidate;

namespace {

std::set<std::string> names(const std::vector<const arch::Config*>& v) {
  std::set<std::string> s;
  for (const auto* a : v) s.insert(a->name);
  return s;
}

}  // namespace

TEST_CASE("design's candidates: every family at its width, manifest knobs among them",
          "[arch][design]") {
  const auto c16 = sim::design::candidates(16);
  const auto n16 = names(c16);
  for (const char* m :
       {"paper", "pow-exact", "schlick", "faithful-w16-l6-e7-f16", "exp2log2-w16-l8-e6-f18"}) {
    INFO(m);
    REQUIRE(n16.count(m) == 1);
  }
  REQUIRE(n16.size() == c16.size());  // no configuration twice
  for (const auto* a : c16) REQUIRE(a->cos_width == 16);
  // At 18 bits the knobless families (16-bit only) drop out; the knob families stay.
  const auto n18 = names(sim::design::candidates(18));
  REQUIRE(n18.count("paper") == 0);
  REQUIRE(n18.count("faithful-w18-l6-e7-f20") == 1);
  REQUIRE(n18.count("exp2log2-w18-l8-e6-f22") == 1);
}

TEST_CASE("design's cost fit recovers a linear cost and drops features with few points",
          "[arch][design]") {
  auto cost = [](const arch::Config& a) {
    return 300.0 + 0.05 * double(a.table_bits) + 40.0 * a.e2l.frac;
  };
  std::vector<sim::design::CostPoint> pts;
  for (const char* s : {"faithful", "faithful-w16-l6-e7-f16", "faithful-w16-l6-e6-f20",
                        "faithful:w=16,l=8,e=7,f=18"}) {
    const auto& a = arch::resolve(s);
    pts.push_back({&a, cost(a)});
  }
  const sim::design::CostFit fit(pts);
  const auto& probe = arch::resolve("faithful:w=16,l=5,e=5,f=22");
  REQUIRE(fit.predict(probe).value() == Approx(cost(probe)).epsilon(1e-9));
  REQUIRE_FALSE(fit.predict(arch::resolve("exp2log2")).has_value());  // no exp2log2 point
  REQUIRE(fit.points("faithful") == 4);
  // One point: a constant.
  const sim::design::CostFit one({{pts[0].arch, 1234.0}});
  REQUIRE(one.predict(probe).value() == Approx(1234.0));
  // Two points differing in table bits: the line through them.
  const sim::design::CostFit two({{pts[1].arch, 100.0}, {pts[0].arch, 200.0}});
  REQUIRE(two.predict(*pts[1].arch).value() == Approx(100.0));
  REQUIRE(two.predict(*pts[0].arch).value() == Approx(200.0));
}

TEST_CASE("design sweeps in cost order until enough pass, and no further", "[arch][design]") {
  const std::vector<std::size_t> order = {4, 2, 7, 1, 3, 0};
  std::vector<std::size_t> asked;
  auto passes = [&](std::size_t i) {
    asked.push_back(i);
    return i % 2 == 1;  // 7, 1, 3 pass
  };
  REQUIRE(sim::design::sweep_in_order(order, 2, 99, passes) == std::vector<std::size_t>{7, 1});
  REQUIRE(asked == std::vector<std::size_t>{4, 2, 7, 1});  // nothing costlier than the second pass
  asked.clear();
  REQUIRE(sim::design::sweep_in_order(order, 3, 2, passes).empty());  // the limit: two sweeps
  REQUIRE(asked.size() == 2);
}

TEST_CASE("design's device cost is logic cells, then DSPs, then block RAM", "[arch][design]") {
  Candidate a, b, c;
  a.lcs = 1000, a.dsps = 8, a.rams = 0;
  b.lcs = 1001, b.dsps = 0, b.rams = 0;
  c.lcs = 1000, c.dsps = 6, c.rams = 4;
  REQUIRE(sim::design::cost_key(a, true) < sim::design::cost_key(b, true));
  REQUIRE(sim::design::cost_key(c, true) < sim::design::cost_key(a, true));
  a.cells = 5000, b.cells = 4000;
  REQUIRE(sim::design::cost_key(b, false) < sim::design::cost_key(a, false));
}

TEST_CASE("design's manifest line is the manifest's own for a manifest configuration",
          "[arch][design]") {
  std::ifstream in(std::string(BRDF_RTL_DIR) + "/../model/arch_manifest.def");
  std::stringstream def;
  def << in.rdbuf();
  REQUIRE(!def.str().empty());
  for (const char* m :
       {"faithful-w16-l6-e7-f16", "exp2log2-w18-l8-e6-f22", "pow-exact", "faithful", "correct"}) {
    INFO(m);
    REQUIRE(def.str().find(sim::design::manifest_line(arch::resolve(m))) != std::string::npos);
  }
  const auto& off = arch::resolve("exp2log2:w=17,l=9,e=6,f=19");
  REQUIRE(sim::design::manifest_line(off) ==
          "BRDF_CONFIG(\"exp2log2-w17-l9-e6-f19\", E2l, 17, 9, 6, 19)");
  REQUIRE(sim::design::manifest_line(arch::resolve("correct:w=18")) ==
          "BRDF_CONFIG(\"correct-w18-l8-e8-f36\", Correct, 18, 8, 8, 36)");
}

TEST_CASE("design's faithful target is strict, the others inclusive", "[arch][design]") {
  sim::design::Target t;
  t.max_abs = 1.0 / 32768;
  REQUIRE(t.met({1.0 / 32768, 0}));
  t.strict = true;
  REQUIRE_FALSE(t.met({1.0 / 32768, 0}));
  REQUIRE(t.met({0.99 / 32768, 0}));
}

TEST_CASE("design's correct target refuses any output that is not the nearest code",
          "[arch][design]") {
  sim::design::Target t;
  t.max_abs = 1.0 / 32768, t.strict = true;
  REQUIRE(t.met({0.6 / 32768, 3}));
  t.nearest = true;
  REQUIRE_FALSE(t.met({0.6 / 32768, 3}));
  REQUIRE(t.met({0.5 / 32768, 0}));
}
