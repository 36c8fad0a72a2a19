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
#include "sim/gates/load_gate_unit.hpp"
#include "sim/gates/netlist.hpp"

namespace brdf::sim::gates {

enum class NetlistKind { kGeneric, kOsu018 };

/// "generic" or "osu018"; parse_netlist_kind throws std::invalid_argument naming a bad value.
std::string kind_name(NetlistKind k);
NetlistKind parse_netlist_kind(const std::string& text);

/// One Yosys run's products: the netlist as JSON and (OSU only) as the simple Verilog OpenSTA
/// reads, and `stat` (OSU: with the library's areas).
struct Synthesis {
  std::string json, verilog, stat;
  std::string verilog_path;  ///< the cache file of `verilog`
  bool cached = false;
};

/// The synthesis of `a`, from the cache when the RTL, the script, Yosys and the library are
/// unchanged. Throws std::runtime_error naming Yosys's log when it fails.
Synthesis synthesise(const arch::Config& a, NetlistKind kind, const std::string& cache_dir);

/// synthesise()'s Yosys script (sim/flow/templates/gates_generic.ys, or the ASIC flow's
/// asic_osu018.ys for kOsu018) of `files` (relative to the folder it runs in), writing OUT.stat
/// and OUT.json (and OUT.v for kOsu018), OUT being `out`.
std::string yosys_script(const std::vector<std::string>& files, const arch::Config& a,
                         NetlistKind kind, const std::string& out);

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

/// synthesise() then engine_from_json(), in the trade-off's cache folder.
std::shared_ptr<const GateEngine> gate_engine(
    const arch::Config& a, NetlistKind kind, bool count_toggles,
    const std::function<void(const std::string&)>& progress);

/// The OSU library, read once per process.
const Library& osu018();

}  // namespace brdf::sim::gates
