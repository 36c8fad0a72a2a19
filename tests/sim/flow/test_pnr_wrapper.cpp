// The place-and-route harnesses of `brdfsim tradeoff` (sim/flow/pnr_wrapper.cpp) are generated
// C++-side and only ever read by Yosys inside the trade-off: lint them here, both forms, around
// a 16-bit and an 18-bit configuration of brdf_unit.
#include <catch2/catch.hpp>
#include <cstdlib>
#include <fstream>

#include "model/arch.hpp"
#include "sim/flow/pnr_wrapper.hpp"
#include "sim/flow/tradeoff_tools.hpp"
#include "sim/harness.hpp"

using namespace brdf;

TEST_CASE("the place-and-route harnesses pass Verilator lint and Icarus around their units",
          "[arch][tools]") {
  const std::string dir = "pnr_wrapper_lint";
  REQUIRE(std::system(("mkdir -p " + dir).c_str()) == 0);
  std::string files;
  for (const auto& f : sim::rtl_sources()) files += f + " ";
  for (const std::string name : {"exp2log2", "exp2log2-w18-l8-e6-f22"}) {
    const arch::Config& a = *arch::find(name);
    for (const auto h : {sim::pnr::Harness::kRegistered, sim::pnr::Harness::kShift}) {
      const sim::pnr::Wrapper w =
          sim::pnr::make_wrapper({a.rtl_name, a.top, a.params, a.cos_width}, h);
      const std::string sv = dir + "/" + w.module + ".sv";
      std::ofstream(sv) << w.text;
      INFO(sv);
      CHECK(std::system(("verilator --lint-only -Wall " + std::string(BRDF_RTL_DIR) +
                         "/lint/waivers.vlt " + files + sv + " --top-module " + w.module + " > " +
                         sv + ".lint 2>&1")
                            .c_str()) == 0);
      CHECK(std::system(("iverilog -g2012 -o " + sv + ".vvp -s " + w.module + " " + files + sv +
                         " > " + sv + ".icarus 2>&1")
                            .c_str()) == 0);
    }
  }
}

// The device flow does not run for a LUT mapping that cannot fit: over 5 generic cells per LC,
// or an earlier device's LUT mapping over 1.1 times the LCs (segmented's 7,900 HX8K LCs rule the
// UP5K's 5,280 out; paper's 4,183 do not). A -dsp plan is never judged.
TEST_CASE("a LUT mapping that cannot fit is not synthesised", "[flow][pnr]") {
  using brdf::sim::tradeoff::PnrResult;
  using brdf::sim::tradeoff::unplaceable;
  const auto& hx8k = *brdf::sim::pnr::find_device("hx8k");
  const auto& up5k = *brdf::sim::pnr::find_device("up5k");
  CHECK(unplaceable(hx8k, false, 46029, nullptr) ==
        "46,029 Yosys cells, over 5 per LC of the HX8K's 7,680");
  CHECK(unplaceable(hx8k, false, 38400, nullptr).empty());
  CHECK(unplaceable(up5k, true, 46029, nullptr).empty());
  PnrResult seg;
  seg.device = "hx8k";
  seg.lcs = 7900;
  CHECK(unplaceable(up5k, false, 16936, &seg) ==
        "its LUT mapping took 7,900 LCs on the HX8K, over the UP5K's 5,280");
  CHECK(unplaceable(up5k, true, 16936, &seg).empty());
  PnrResult paper = seg;
  paper.lcs = 4183;
  CHECK(unplaceable(up5k, false, 11569, &paper).empty());
  paper.lcs = 5808;  // exactly 1.1 x 5,280
  CHECK(unplaceable(up5k, false, 11569, &paper).empty());
  paper.lcs = 5809;
  CHECK_FALSE(unplaceable(up5k, false, 11569, &paper).empty());
}
