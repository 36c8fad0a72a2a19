// The trade-off's ASIC figures are read from Yosys's and OpenSTA's log: the reset's recovery
// check must not pass for the critical path.
#include <catch2/catch.hpp>

#include "sim/flow/asic.hpp"

TEST_CASE("asic log: area, cells and the worst data path, the reset's recovery check left out",
          "[asic]") {
  const std::string log =
      "   Number of cells:               4989\n   Chip area for module '\\brdf_unit': "
      "170606.000000\n"
      "Startpoint: rst_ni (input port clocked by clk)\nEndpoint: _9776_ (recovery check against "
      "rising-edge clock clk)\n"
      "            7.350   slack (MET)\n"
      "Startpoint: in_cos_i[5] (input port clocked by clk)\nEndpoint: _9851_ (rising "
      "edge-triggered flip-flop)\n"
      "            1.871   slack (MET)\n";
  const auto r = brdf::sim::tradeoff::read_asic_log(log);
  REQUIRE(r.area_um2);
  CHECK(*r.area_um2 == Approx(170606.0));
  CHECK(r.cells == 4989L);
  REQUIRE(r.critical_ns);
  CHECK(*r.critical_ns == Approx(brdf::sim::tradeoff::kAsicPeriodNs - 1.871));
  CHECK(r.note.empty());
  CHECK_FALSE(brdf::sim::tradeoff::read_asic_log("no figures").area_um2);
}
