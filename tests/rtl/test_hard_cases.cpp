// The Verilated unit at its hard cases against the golden model: the cos corners and the root
// codes for every n code, every cos code at the clamps and the B(n) borders, and the inputs at
// which each internal intermediate reaches its extreme (a narrowed RTL width wraps there).
#include <catch2/catch.hpp>
#include <sstream>

#include "model/analysis/border_report.hpp"
#include "model/formats.hpp"
#include "model/golden.hpp"
#include "model/analysis/hard_cases.hpp"
#include "sim/harness.hpp"

using namespace brdf;
using sim::Vector;

namespace {

std::string show(const Vector& v, const UnitResult& rtl, const UnitResult& want) {
  std::ostringstream s;
  s << "cos " << v.cos_code << " n " << v.n_code << ": rtl 0x" << std::hex << rtl.spec << "/"
    << rtl.flags << " golden 0x" << want.spec << "/" << want.flags;
  return s.str();
}

// Streams `in` (with back-pressure) and requires every result to equal the golden model's.
void require_golden(const std::vector<Vector>& in, double stall) {
  sim::StreamOpts opts;
  opts.stall = stall;
  opts.gap = stall / 2;
  opts.seed = 4;
  const auto out = sim::make_rtl_unit("paper")->stream(in, opts);
  REQUIRE(out.size() == in.size());
  for (const auto& d : out) {
    const Vector& v = in[d.index];
    const UnitResult want = eval(v.cos_code, v.n_code);
    if (d.result != want) FAIL(show(v, d.result, want));
    REQUIRE(d.result.spec <= kOutOne);
  }
}

}  // namespace

// Why: the cos corners and the codes around the parabola's root, for all 1024 n codes,
// through the RTL (the golden model's own behaviour there is
// tests/model/analysis/test_hard_cases.cpp).
TEST_CASE("cos corners and root codes for every n code match the golden model", "[rtl][hard]") {
  std::vector<Vector> in;
  for (std::uint32_t n = 0; n < kNCodes; ++n) {
    for (std::int32_t c : cos_corner_codes()) in.push_back({c, n});
    const std::int32_t r = root_codes(clamp_n(n)).code;
    for (std::int32_t c : {r - 1, r, r + 1}) in.push_back({c, n});
  }
  require_golden(in, 0.3);
}

// Why: the n clamp and the B(n) interval select act on the n code alone, so every cos code at
// those n codes is checked (1.9 M vectors at full rate).
TEST_CASE("every cos code at the clamped and border n codes matches the golden model",
          "[rtl][hard]") {
  const auto ns = hard_n_codes();
  const std::uint64_t per_n = static_cast<std::uint64_t>(kCosMaxCode) - kCosMinCode + 1;
  std::vector<Vector> in;
  for (std::uint32_t n : ns) {
    for (std::int32_t c = kCosMinCode; c <= kCosMaxCode; ++c) in.push_back({c, n});
  }
  REQUIRE(in.size() == ns.size() * per_n);
  std::vector<UnitResult> out(in.size());
  sim::make_rtl_unit("paper")->run_full_rate(in.data(), in.size(), out.data());
  std::uint64_t bad = 0;
  std::string first;
  for (std::size_t i = 0; i < in.size(); ++i) {
    const UnitResult want = eval(in[i].cos_code, in[i].n_code);
    if (out[i] != want && bad++ == 0) first = show(in[i], out[i], want);
  }
  INFO(first);
  CHECK(bad == 0);
}

// Why: a width narrower than brdf_pkg declares wraps first where the value is largest; these
// are the inputs the width analysis (model/analysis/border_report.hpp) found for each intermediate.
TEST_CASE("inputs at each intermediate's extreme match the golden model", "[rtl][hard][widths]") {
  std::vector<Vector> in;
  for (const WidthUse& w : measure_widths()) {
    in.push_back({w.min_cos, w.min_n});
    in.push_back({w.max_cos, w.max_n});
  }
  require_golden(in, 0.0);
}
