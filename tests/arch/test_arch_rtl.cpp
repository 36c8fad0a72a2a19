// Each alternative architecture's RTL against its golden model under streaming: corner and
// random vectors, input gaps, output back-pressure, a reset in mid-stream, the latency.
#include <catch2/catch.hpp>
#include <cstdlib>
#include <fstream>

#include "model/arch.hpp"
#include "sim/arch/arch_units.hpp"
#include "sim/arch/pnr_wrapper.hpp"
#include "tests/rtl/test_vectors.hpp"

using namespace brdf;
using sim::Vector;

namespace {

std::vector<Vector> corner_vectors() {
  return testvec::corner_vectors({0, 1, 2, 3, 7, 8, 9, 31, 32, 255, 256, 511, 512, 999, 1000, 1001,
                                  1023});
}

using testvec::random_vectors;

// The shared stimulus is in Q1.14; an architecture with another input width (an exp2log2 knob)
// gets it rescaled to its Q1.(w-2), plus the corners of its own format.
std::vector<Vector> in_format(std::vector<Vector> v, int cos_width) {
  if (cos_width == kCos.width) return v;
  const int k = cos_width - kCos.width;
  for (Vector& x : v) x.cos_code = k < 0 ? x.cos_code >> -k : x.cos_code * (1 << k) + (x.cos_code & ((1 << k) - 1));
  const auto one = static_cast<std::int32_t>(pow2(cos_width - 2));
  for (std::int32_t c : {-2 * one, -1, 0, 1, 2, one - 1, one, one + 1, 2 * one - 1}) {
    for (std::uint32_t n : {0u, 1u, 2u, 255u, 1000u, 1023u}) v.push_back({c, n});
  }
  return v;
}

void check(const arch::ArchInfo& a, const std::vector<Vector>& in,
           const std::vector<sim::arch_rtl::Delivered>& out, std::uint64_t dropped) {
  REQUIRE(out.size() + dropped == in.size());
  for (std::size_t k = 0; k < out.size(); ++k) {
    const auto& d = out[k];
    if (k > 0) REQUIRE(d.index > out[k - 1].index);
    const UnitResult want = a.eval(in[d.index].cos_code, in[d.index].n_code);
    if (d.result != want) {
      FAIL(a.name << ": cos " << in[d.index].cos_code << " n " << in[d.index].n_code << ": rtl 0x"
                  << std::hex << d.result.spec << "/" << d.result.flags << " golden 0x" << want.spec
                  << "/" << want.flags);
    }
  }
}

}  // namespace

TEST_CASE("every architecture's RTL matches its golden model on corners and random vectors",
          "[arch]") {
  for (const auto& a : arch::all()) {
    if (a.name == "paper") continue;  // tests/rtl covers brdf_unit
    SECTION(a.name) {
      const std::uint64_t seed = 20261212;
      INFO("arch " << a.name << " seed " << seed);
      auto in = corner_vectors();
      const auto rnd = random_vectors(20000, seed);
      in.insert(in.end(), rnd.begin(), rnd.end());
      in = in_format(std::move(in), a.cos_width);
      sim::StreamStats st;
      check(a, in, sim::arch_rtl::stream(a.name, in, {}, &st), 0);
      CHECK(st.first_latency == static_cast<std::uint64_t>(a.latency_cycles));
      CHECK(st.cycles <= in.size() + a.latency_cycles + 2);  // one result per clock

      sim::StreamOpts bp;
      bp.gap = 0.3;
      bp.stall = 0.4;
      bp.seed = seed;
      check(a, in, sim::arch_rtl::stream(a.name, in, bp), 0);

      sim::StreamOpts rs = bp;
      rs.reset_at_cycle = 5000;
      sim::StreamStats rst;
      const auto out = sim::arch_rtl::stream(a.name, in, rs, &rst);  // before reading rst
      CHECK(rst.dropped_by_reset > 0);
      check(a, in, out, rst.dropped_by_reset);
    }
  }
}

TEST_CASE("unknown architecture names are refused with the known list", "[arch]") {
  CHECK_THROWS_WITH(sim::arch_rtl::make_block_unit("nope"),
                    Catch::Contains("pow-exact") && Catch::Contains("nope"));
}

TEST_CASE("the place-and-route harnesses pass Verilator lint and Icarus around their units",
          "[arch][tools]") {
  // The harness is generated C++-side (sim/arch/pnr_wrapper.cpp) and only ever read by Yosys
  // inside `brdfsim tradeoff`: lint it here, both forms, a 16-bit and an 18-bit unit.
  const std::string dir = "pnr_wrapper_lint";
  REQUIRE(std::system(("mkdir -p " + dir).c_str()) == 0);
  for (const std::string name : {"exp2log2", "exp2log2-w18-l8-e6-f22"}) {
    const arch::ArchInfo& a = *arch::find(name);
    std::string files;
    for (const auto& f : sim::arch_rtl::rtl_files(name)) files += f + " ";
    for (const auto h : {sim::pnr::Harness::kRegistered, sim::pnr::Harness::kShift}) {
      const sim::pnr::Wrapper w = sim::pnr::make_wrapper(a.top, a.cos_width, h);
      const std::string sv = dir + "/" + w.module + ".sv";
      std::ofstream(sv) << w.text;
      INFO(sv);
      CHECK(std::system(("verilator --lint-only -Wall " + std::string(BRDF_RTL_DIR) + "/lint/waivers.vlt " +
                         files + sv + " --top-module " + w.module + " > " + sv + ".lint 2>&1").c_str()) == 0);
      CHECK(std::system(("iverilog -g2012 -o " + sv + ".vvp -s " + w.module + " " + files + sv + " > " + sv +
                         ".icarus 2>&1").c_str()) == 0);
    }
  }
}
