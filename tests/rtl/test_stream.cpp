// Every architecture's Verilated brdf_unit (every one this build verilated: all but in the
// sanitizer build) against its golden model under realistic streaming:
// corner and random vectors, random input gaps and output back-pressure, reset in mid-stream,
// long stalls, the exact latency and one result per clock. The seeds are printed.
#include <catch2/catch.hpp>

#include "model/arch.hpp"
#include "sim/harness.hpp"
#include "tests/rtl/rtl_check.hpp"
#include "tests/rtl/test_vectors.hpp"

using namespace brdf;
using sim::Vector;
using testvec::check_delivery;

namespace {

std::vector<Vector> corner_vectors() {
  return testvec::corner_vectors({0, 1, 2, 3, 7, 8, 9, 31, 32, 63, 64, 255, 256, 511, 512, 999,
                                  1000, 1001, 1023});
}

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

std::vector<Vector> stimulus(const arch::ArchInfo& a, std::size_t random, std::uint64_t seed) {
  auto in = corner_vectors();
  const auto rnd = testvec::random_vectors(random, seed);
  in.insert(in.end(), rnd.begin(), rnd.end());
  return in_format(std::move(in), a.cos_width);
}

}  // namespace

TEST_CASE("every architecture at full rate: golden results, exact latency, one per clock", "[rtl]") {
  for (const auto& name : sim::rtl_archs()) {
    const arch::ArchInfo& a = *arch::find(name);
    SECTION(a.name) {
      const std::uint64_t seed = 20261212;
      INFO("arch " << a.name << " seed " << seed);
      const auto in = stimulus(a, 20000, seed);
      sim::StreamStats st;
      check_delivery(a, in, sim::make_rtl_unit(a.name)->stream(in, {}, &st), 0);
      CHECK(st.first_latency == static_cast<std::uint64_t>(a.latency_cycles));
      CHECK(st.cycles == in.size() + a.latency_cycles);
    }
  }
}

TEST_CASE("every architecture under random gaps and back-pressure", "[rtl]") {
  const double stall = GENERATE(0.3, 0.9);
  for (const auto& name : sim::rtl_archs()) {
    const arch::ArchInfo& a = *arch::find(name);
    SECTION(a.name) {
      const std::uint64_t seed = 11 + static_cast<std::uint64_t>(stall * 10);
      INFO("arch " << a.name << " seed " << seed << " stall " << stall);
      const auto in = stimulus(a, 5000, seed);
      sim::StreamOpts opts;
      opts.gap = 0.25;
      opts.stall = stall;
      opts.seed = seed;
      sim::StreamStats st;
      check_delivery(a, in, sim::make_rtl_unit(a.name)->stream(in, opts, &st), 0);
      CHECK(st.stall_cycles > 0);
    }
  }
}

TEST_CASE("every architecture: reset in mid-stream drops what is in flight, the stream resumes",
          "[rtl]") {
  for (const auto& name : sim::rtl_archs()) {
    const arch::ArchInfo& a = *arch::find(name);
    SECTION(a.name) {
      INFO("arch " << a.name << " seed 7");
      const auto in = stimulus(a, 3000, 7);
      sim::StreamOpts opts;
      opts.stall = 0.5;
      opts.reset_at_cycle = 1234;
      opts.seed = 7;
      sim::StreamStats st;
      const auto out = sim::make_rtl_unit(a.name)->stream(in, opts, &st);  // before reading st
      CHECK(st.dropped_by_reset > 0);
      check_delivery(a, in, out, st.dropped_by_reset);
    }
  }
}

TEST_CASE("every architecture: back-pressure held for long stretches, then the pipe drains",
          "[rtl]") {
  for (const auto& name : sim::rtl_archs()) {
    const arch::ArchInfo& a = *arch::find(name);
    SECTION(a.name) {
      INFO("arch " << a.name << " seed 99");
      const auto in = in_format(testvec::random_vectors(300, 99), a.cos_width);
      sim::StreamOpts opts;
      opts.stall = 0.995;  // out_ready_i low for about 200 cycles at a time
      opts.seed = 99;
      sim::StreamStats st;
      check_delivery(a, in, sim::make_rtl_unit(a.name)->stream(in, opts, &st), 0);
      CHECK(st.stall_cycles > 10 * in.size());
    }
  }
}

TEST_CASE("the build has the Verilated unit of every configuration of the manifest", "[rtl]") {
  // The loops above cover what rtl_archs() lists: it must be everything, but in the sanitizer
  // build (BRDF_RTL_CONFIGS), which verilates a chosen few.
  std::vector<std::string> all;
  for (const auto& a : arch::all()) all.push_back(a.name);
  if (BRDF_RTL_SUBSET == 0) CHECK(sim::rtl_archs() == all);
  CHECK_FALSE(sim::rtl_archs().empty());
}

TEST_CASE("unknown architecture names are refused with the known list", "[rtl]") {
  CHECK_THROWS_WITH(sim::make_rtl_unit("nope"), Catch::Contains("pow-exact") && Catch::Contains("nope"));
}
