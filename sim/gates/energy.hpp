// Energy per fragment of a configuration's OSU 0.18 um netlist: toggles per cell output counted
// by the gate engine over an input stream (zero delay: no glitches, so a lower bound), each
// weighed by its cell's Liberty internal energy at its load and by the load's 1/2 C V^2, plus
// every flop's clock pin each clock and the leakage over a clock period.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sim/gates/gate_engine.hpp"
#include "sim/vector.hpp"

namespace brdf::sim::gates {

struct EnergyOptions {
  double clock_mhz = 100;            ///< for the leakage share and the power figure
  double input_transition_ns = 0.1;  ///< where the internal-energy tables are read
  double output_load_pf = 0.01;      ///< on every top-level output (as ABC and OpenSTA were told)
};

struct EnergyResult {
  std::string arch, stream;
  std::uint64_t fragments = 0, lane_clocks = 0, toggles = 0;
  std::size_t cell_outputs = 0;
  double voltage = 0;   ///< the library's nominal supply
  double activity = 0;  ///< toggles per cell output per clock (OpenSTA's -activity)
  /// pJ per fragment, by kind.
  double internal_pj = 0, switching_pj = 0, clock_pj = 0, leakage_pj = 0;
  double total_pj() const { return internal_pj + switching_pj + clock_pj + leakage_pj; }
  double power_mw(double mhz) const { return total_pj() * mhz * 1e-3; }
};

/// `count` uniform random fragments: cos codes of `cos_width` bits, n codes 0..1023.
std::vector<Vector> random_fragments(int cos_width, std::uint64_t count, std::uint64_t seed);

/// `engine` must be the OSU netlist's, generated with toggle counting.
EnergyResult estimate_energy(const GateEngine& engine, const arch::Config& arch,
                             const std::string& stream_name, const std::vector<Vector>& stream,
                             const EnergyOptions& o);

nlohmann::ordered_json energy_json(const EnergyResult& r, const EnergyOptions& o);
std::string energy_table(const std::vector<EnergyResult>& rs, const EnergyOptions& o);

}  // namespace brdf::sim::gates
