// The lanes model of every architecture (sim/lanes/brdf_lanes.sv: BRDF_LANES units in one
// Verilated model) against the golden model at every group boundary: fewer inputs than lanes, a
// partial last group, many full groups. The sweep, eval, scene and tradeoff run on it.
#include <catch2/catch.hpp>

#include <random>

#include "model/arch.hpp"
#include "sim/harness.hpp"
#include "tests/rtl/rtl_check.hpp"

using namespace brdf;

namespace {

std::vector<sim::Vector> random_legal(const arch::Config& a, std::size_t count,
                                      std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const std::int32_t hi = (std::int32_t{1} << (a.cos_width - 1)) - 1;
  std::uniform_int_distribution<std::int32_t> cos(-hi - 1, hi);
  std::uniform_int_distribution<std::uint32_t> n(0, kNCodes - 1);  // illegal codes included
  std::vector<sim::Vector> v(count);
  for (auto& x : v) x = {cos(rng), n(rng)};
  return v;
}

}  // namespace

TEST_CASE("every architecture's lanes model equals its golden model at every group boundary",
          "[rtl]") {
  for (const arch::Config* ap : testvec::test_archs()) {
    const arch::Config& a = *ap;
    const int lanes = sim::make_rtl_unit(a, sim::Model::kLanes)->lanes();
    REQUIRE(lanes > 1);  // a one-lane "lanes model" would test nothing here
    const auto l = static_cast<std::size_t>(lanes);
    for (std::size_t count : {std::size_t{1}, l - 1, l, l + 1, 5 * l + 3, std::size_t{4001}}) {
      INFO("arch " << a.name << ", " << count << " inputs, " << lanes << " lanes");
      const auto in = random_legal(a, count, 11 + count);
      sim::StreamStats st;
      const auto got = sim::evaluate(a, in, true, &st);
      const auto want = sim::evaluate(a, in, false);
      REQUIRE(got.size() == count);
      std::size_t diff = 0;
      for (std::size_t k = 0; k < count; ++k) diff += got[k] != want[k];
      CHECK(diff == 0);
      CHECK(st.lanes == lanes);
      CHECK(st.cycles == (count + l - 1) / l + static_cast<std::uint64_t>(a.latency_cycles));
    }
  }
}

TEST_CASE("the lanes model: full rate and no tracing; the single model has both", "[rtl]") {
  const auto lanes = sim::make_rtl_unit(arch::resolve("paper"), sim::Model::kLanes);
  CHECK_THROWS_WITH(lanes->open_trace("x.fst", 10000), Catch::Contains("no tracing"));
  const std::vector<sim::Vector> in(100, sim::Vector{8000, 20});
  sim::StreamOpts stall;
  stall.stall = 0.5;
  CHECK_THROWS_WITH(lanes->stream(in, stall), Catch::Contains("full rate only"));
  CHECK(sim::make_rtl_unit(arch::resolve("paper"))->lanes() == 1);
  CHECK(sim::make_rtl_unit(arch::resolve("paper"))->stream(in, stall).size() == in.size());
}
