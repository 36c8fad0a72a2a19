// The gate engine: its netlist reader on a hand-written netlist, and the engine on paper's
// synthesised netlist: 0 mismatches on a slice, and a deliberately altered netlist caught.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "model/arch.hpp"
#include "sim/flow/tradeoff_cache.hpp"
#include "sim/gates/gate_engine.hpp"
#include "sim/gates/liberty.hpp"
#include "sim/sweep.hpp"
#include "sim/util/fs.hpp"

namespace {

using namespace brdf::sim;

SweepResult slice_sweep(const gates::GateEngine& e, const brdf::arch::Config& a) {
  SweepConfig cfg = sweep_config(a);
  cfg.n_codes = {0, 1, 2, 7, 100, 999, 1000, 1023};
  cfg.progress = false;
  cfg.make_unit = e.factory();
  return run_sweep(cfg);
}

// The netlist with an inverter planted after the cell that drives out_spec_o[5].
std::string invert_spec_bit(const std::string& text) {
  nlohmann::json j = nlohmann::json::parse(text);
  auto& m = j["modules"]["brdf_unit"];
  const auto out = m["ports"]["out_spec_o"]["bits"][5];
  const int fresh = 99999999;  // a net id Yosys did not use
  for (auto& [name, c] : m["cells"].items()) {
    for (const char* pin : {"Y", "Q"}) {
      if (!c["connections"].contains(pin) || c["connections"][pin][0] != out) continue;
      c["connections"][pin][0] = fresh;
      m["cells"]["planted_not"] = {{"type", "$_NOT_"},
                                   {"port_directions", {{"A", "input"}, {"Y", "output"}}},
                                   {"connections", {{"A", {fresh}}, {"Y", {out}}}}};
      return j.dump();
    }
  }
  FAIL("no cell drives out_spec_o[5]");
  return "";
}

}  // namespace

TEST_CASE("liberty functions and flops of the OSU library are read", "[gates]") {
  const gates::Library& lib = gates::osu018();
  CHECK(lib.voltage == Approx(1.8));
  CHECK(lib.cell("NAND2X1").pins.at("Y").function == "(!(A B))");
  CHECK(lib.cell("DFFSR").has_ff);
  CHECK(lib.cell("DFFSR").ff.clear == "(!R)");
  CHECK(lib.cell("INVX1").area > 0);
  CHECK_FALSE(lib.cell("XOR2X1").pins.at("Y").rise_energy.empty());
}

TEST_CASE("the gate engine matches the golden model and catches an altered netlist", "[gates]") {
  const brdf::arch::Config& a = *brdf::arch::find("paper");
  const auto s = gates::synthesise(a, gates::NetlistKind::kGeneric, brdf::util::cache_root());
  const auto good =
      gates::engine_from_json(s.json, a, gates::NetlistKind::kGeneric, false, nullptr);
  const SweepResult r = slice_sweep(*good, a);
  CHECK(r.vectors == 8u * 65536u);
  CHECK(r.mismatches == 0);
  const auto bad = gates::engine_from_json(invert_spec_bit(s.json), a, gates::NetlistKind::kGeneric,
                                           false, nullptr);
  CHECK(slice_sweep(*bad, a).mismatches > 0);
}
