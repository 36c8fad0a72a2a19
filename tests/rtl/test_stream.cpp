// The Verilated unit against the golden model under realistic streaming: random and corner
// vectors, random input gaps and output back-pressure, reset in mid-stream, exact latency.
#include <catch2/catch.hpp>

#include "model/formats.hpp"
#include "model/golden.hpp"
#include "sim/harness.hpp"
#include "tests/rtl/test_vectors.hpp"

using namespace brdf;
using sim::UnitHarness;
using sim::Vector;

namespace {

std::vector<Vector> corner_vectors() {
  return testvec::corner_vectors({0, 1, 2, 31, 32, 63, 64, 255, 256, 999, 1000, 1001, 1023});
}

using testvec::random_vectors;

// Every delivered result answers its input, in order, and nothing is lost or duplicated.
void check_delivery(const std::vector<Vector>& in, const std::vector<UnitHarness::Delivered>& out,
                    std::uint64_t dropped) {
  REQUIRE(out.size() + dropped == in.size());
  std::size_t prev = 0;
  for (std::size_t k = 0; k < out.size(); ++k) {
    const auto& d = out[k];
    if (k > 0) REQUIRE(d.index > prev);
    prev = d.index;
    const UnitResult want = eval(in[d.index].cos_code, in[d.index].n_code);
    if (d.result != want) {
      FAIL("cos " << in[d.index].cos_code << " n " << in[d.index].n_code << ": rtl 0x" << std::hex
                  << d.result.spec << "/" << d.result.flags << " golden 0x" << want.spec << "/"
                  << want.flags);
    }
  }
}

}  // namespace

TEST_CASE("corner vectors at full rate match the golden model", "[rtl]") {
  UnitHarness unit;
  const auto in = corner_vectors();
  sim::StreamStats st;
  const auto out = unit.stream(in, {}, &st);
  check_delivery(in, out, 0);
  CHECK(st.first_latency == static_cast<std::uint64_t>(kLatencyCycles));
  // One result per clock: the stream takes its length plus the pipeline fill.
  CHECK(st.cycles == in.size() + kLatencyCycles);
}

TEST_CASE("random vectors under random gaps and back-pressure", "[rtl]") {
  const std::uint64_t seed = GENERATE(11u, 12u, 13u);
  const double stall = GENERATE(0.0, 0.3, 0.9);
  INFO("seed " << seed << " stall " << stall);
  UnitHarness unit;
  const auto in = random_vectors(20000, seed);
  sim::StreamOpts opts;
  opts.gap = 0.25;
  opts.stall = stall;
  opts.seed = seed;
  sim::StreamStats st;
  const auto out = unit.stream(in, opts, &st);
  check_delivery(in, out, 0);
  if (stall > 0) CHECK(st.stall_cycles > 0);
}

TEST_CASE("reset in mid-stream drops what is in flight and the stream resumes", "[rtl]") {
  UnitHarness unit;
  const auto in = random_vectors(3000, 7);
  sim::StreamOpts opts;
  opts.stall = 0.5;
  opts.reset_at_cycle = 1234;
  opts.seed = 7;
  sim::StreamStats st;
  const auto out = unit.stream(in, opts, &st);
  CHECK(st.dropped_by_reset > 0);
  check_delivery(in, out, st.dropped_by_reset);
}

TEST_CASE("back-pressure held for long stretches, then a full pipeline drains", "[rtl]") {
  UnitHarness unit;
  const auto in = random_vectors(500, 99);
  sim::StreamOpts opts;
  opts.stall = 0.995;  // out_ready_i low for about 200 cycles at a time
  opts.seed = 99;
  sim::StreamStats st;
  const auto out = unit.stream(in, opts, &st);
  check_delivery(in, out, 0);
  CHECK(st.stall_cycles > 10 * in.size());
}
