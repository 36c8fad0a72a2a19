// `--engine gates`: a configuration's brdf_unit synthesised by Yosys, as Yosys's own gates
// (`synth -flatten; abc -g AND,NAND,OR,NOR,XOR,XNOR,ANDNOT,ORNOT,MUX`) or mapped to the OSU
// 0.18 um standard cells (`dfflibmap; abc -liberty -constr`), turned into a bit-sliced plug-in
// (sim/gates/codegen.hpp) and loaded. Netlists and plug-ins are cached (the trade-off's cache
// folder), so a second run only loads them.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "model/arch.hpp"
#include "sim/flow/synthesis.hpp"
#include "sim/gates/load_gate_unit.hpp"
#include "sim/gates/netlist.hpp"

namespace brdf::sim::gates {

// The netlist kinds and their cached Yosys run live with the other tool flows.
using tradeoff::kind_name;
using tradeoff::NetlistKind;
using tradeoff::parse_netlist_kind;
using tradeoff::Synthesis;
using tradeoff::synthesise;

struct GateEngine {
  Isa isa;
  NetlistKind kind = NetlistKind::kGeneric;
  Netlist netlist;
  std::shared_ptr<const GatePlugin> plugin;
  /// A new unit of the plug-in (holds the plug-in alive): SweepConfig::make_unit's shape.
  std::function<std::unique_ptr<RtlUnit>()> factory() const;
};

/// The engine of a netlist given as Yosys JSON (the library is read for the OSU kind).
std::shared_ptr<const GateEngine> engine_from_json(
    const std::string& json, const arch::Config& a, NetlistKind kind, bool count_toggles,
    const std::function<void(const std::string&)>& progress);

/// synthesise() in `cache_dir` (a trade-off cache: util::cache_root() or its --cache), then
/// engine_from_json().
std::shared_ptr<const GateEngine> gate_engine(
    const arch::Config& a, NetlistKind kind, bool count_toggles, const std::string& cache_dir,
    const std::function<void(const std::string&)>& progress);

/// The OSU library, read once per process.
const Library& osu018();

}  // namespace brdf::sim::gates
