// The place-and-route harnesses of `brdfsim tradeoff` (sim/flow/pnr_wrapper.cpp) are generated
// C++-side and only ever read by Yosys inside the trade-off: lint them here, both forms, around
// a 16-bit and an 18-bit configuration of brdf_unit.
#include <catch2/catch.hpp>
#include <cstdlib>
#include <fstream>

#include "model/arch.hpp"
#include "sim/flow/pnr_wrapper.hpp"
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
