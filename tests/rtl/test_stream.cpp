// The Verilated brdf_unit of every family and input width (testvec::handshake_archs()) against
// its golden model: every set of the regression (sim/regression.hpp:
// corners and seeded random vectors at full rate and under gaps and back-pressure, long stalls,
// the hard cases, the intermediates' extremes), the exact latency and one result per clock,
// reset in mid-stream. `brdfsim mutate` grades these same sets.
#include <catch2/catch.hpp>

#include "model/arch.hpp"
#include "sim/harness.hpp"
#include "sim/regression.hpp"
#include "tests/rtl/rtl_check.hpp"

using namespace brdf;
using testvec::check_delivery;

TEST_CASE("every architecture passes every regression set", "[rtl]") {
  for (const arch::Config* ap : testvec::handshake_archs()) {
    const arch::Config& a = *ap;
    const auto unit = sim::make_rtl_unit(a);
    for (const sim::StimulusSet& s : sim::regression_sets(a)) {
      INFO("arch " << a.name << ", set '" << s.name << "', seed " << s.opts.seed << ", stall "
                   << s.opts.stall);
      CHECK(sim::first_failure(*unit, a, s).empty());
    }
  }
}

TEST_CASE("every architecture at full rate: exact latency, one result per clock", "[rtl]") {
  for (const arch::Config* ap : testvec::handshake_archs()) {
    const arch::Config& a = *ap;
    SECTION(a.name) {
      const sim::StimulusSet s = sim::regression_sets(a).front();
      REQUIRE(s.opts.stall == 0.0);
      sim::StreamStats st;
      check_delivery(a, s.in, sim::make_rtl_unit(a)->stream(s.in, {}, &st), 0);
      CHECK(st.first_latency == static_cast<std::uint64_t>(a.latency_cycles));
      CHECK(st.cycles == s.in.size() + a.latency_cycles);
    }
  }
}

TEST_CASE("the back-pressure sets really stall every architecture", "[rtl]") {
  for (const arch::Config* ap : testvec::handshake_archs()) {
    const arch::Config& a = *ap;
    for (const sim::StimulusSet& s : sim::regression_sets(a)) {
      if (s.opts.stall < 0.9) continue;
      INFO("arch " << a.name << ", set '" << s.name << "'");
      sim::StreamStats st;
      sim::make_rtl_unit(a)->stream(s.in, s.opts, &st);
      CHECK(st.stall_cycles > 5 * s.in.size());
    }
  }
}

TEST_CASE("every architecture: reset in mid-stream drops what is in flight, the stream resumes",
          "[rtl]") {
  for (const arch::Config* ap : testvec::handshake_archs()) {
    const arch::Config& a = *ap;
    SECTION(a.name) {
      INFO("arch " << a.name << " seed 7");
      auto in = sim::regression_sets(a).front().in;
      in.resize(3000);
      sim::StreamOpts opts;
      opts.stall = 0.5;
      opts.reset_at_cycle = 1234;
      opts.seed = 7;
      sim::StreamStats st;
      const auto out = sim::make_rtl_unit(a)->stream(in, opts, &st);  // before reading st
      CHECK(st.dropped_by_reset > 0);
      check_delivery(a, in, out, st.dropped_by_reset);
    }
  }
}

TEST_CASE("a regression set that differs from the golden model is reported, naming the input",
          "[rtl]") {
  // The check itself can fail: the paper's RTL against exp2log2's golden model differs.
  const arch::Config& paper = *arch::find("paper");
  const arch::Config& other = *arch::find("exp2log2");
  const auto unit = sim::make_rtl_unit(paper);
  const std::string why = sim::first_failure(*unit, other, sim::regression_sets(paper).front());
  CHECK_THAT(why, Catch::Contains("cos ") && Catch::Contains("golden 0x"));
}

TEST_CASE("a configuration off the manifest is built on first use and equals its golden model",
          "[rtl]") {
  // Knobs no manifest line has: its tables, RTL and models are made for it alone.
  const arch::Config& a = arch::resolve("exp2log2:w=13,l=5,e=5,f=18");
  REQUIRE(!a.in_manifest);
  const auto unit = sim::make_rtl_unit(a);
  for (const sim::StimulusSet& s : sim::regression_sets(a)) {
    INFO("set '" << s.name << "'");
    CHECK(sim::first_failure(*unit, a, s).empty());
  }
}
