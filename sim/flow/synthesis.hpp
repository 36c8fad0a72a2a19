// A configuration's brdf_unit as a gate netlist: Yosys's own gates (gates_generic.ys) or the
// OSU 0.18 um standard cells (asic_osu018.ys), one cached Yosys run per configuration and kind
// in CACHE/gates-net/. The trade-off's ASIC step times the OSU netlist with OpenSTA
// (sim/flow/asic.hpp); the gate engine (sim/gates/gate_engine.hpp) sweeps either netlist and
// counts the OSU one's toggles for the energy. All of them read this one run.
#pragma once

#include <string>
#include <vector>

#include "model/arch.hpp"

namespace brdf::sim::tradeoff {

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

/// The synthesis of `a`, from `cache_dir`/gates-net/ when the RTL, the script, Yosys and the
/// library are unchanged. Throws std::runtime_error naming Yosys's log when it fails, or saying
/// it did not finish in kAsicTimeoutS; a failure is kept in the cache too (ARCH-KIND-HASH.failed)
/// so the next run reports it without waiting again.
Synthesis synthesise(const arch::Config& a, NetlistKind kind, const std::string& cache_dir);

/// synthesise()'s Yosys script of `files` (relative to the folder it runs in), writing OUT.stat
/// and OUT.json (and OUT.v for kOsu018), OUT being `out`.
std::string netlist_script(const std::vector<std::string>& files, const arch::Config& a,
                           NetlistKind kind, const std::string& out);

}  // namespace brdf::sim::tradeoff
