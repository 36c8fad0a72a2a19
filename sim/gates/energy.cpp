#include "sim/gates/energy.hpp"

#include "model/formats.hpp"

#include <cstdio>
#include <random>
#include <stdexcept>

namespace brdf::sim::gates {
namespace {

// Mean of the tables at (load, transition): rise and fall alternate on a toggling output.
double mean_energy(const std::vector<Table>& rise, const std::vector<Table>& fall, double load,
                   double tr) {
  double sum = 0;
  std::size_t n = 0;
  for (const auto* ts : {&rise, &fall}) {
    for (const Table& t : *ts) {
      sum += t.at(load, tr);
      ++n;
    }
  }
  return n ? sum / static_cast<double>(n) : 0.0;
}

double load_pf(const Library& lib, const CellOutput& c, bool top_output, const EnergyOptions& o) {
  double pf = top_output ? o.output_load_pf : 0.0;
  for (const std::string& fp : c.fanout_pins) {
    const auto slash = fp.rfind('/');
    pf += lib.cell(fp.substr(0, slash)).pins.at(fp.substr(slash + 1)).capacitance;
  }
  return pf;
}

}  // namespace

std::vector<Vector> random_fragments(int cos_width, std::uint64_t count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const auto lo = -static_cast<std::int32_t>(1u << (cos_width - 1));
  std::vector<Vector> v;
  v.reserve(count);
  for (std::uint64_t i = 0; i < count; ++i) {
    v.push_back({lo + static_cast<std::int32_t>(rng() % (1u << cos_width)),
                 static_cast<std::uint32_t>(rng() % kNCodes)});
  }
  return v;
}

EnergyResult estimate_energy(const GateEngine& e, const arch::Config& arch,
                             const std::string& stream_name, const std::vector<Vector>& stream,
                             const EnergyOptions& o) {
  if (e.kind != NetlistKind::kOsu018) throw std::logic_error("energy needs the OSU netlist");
  const Library& lib = osu018();
  const Netlist& n = e.netlist;
  const auto unit = e.plugin->make();
  std::vector<std::uint64_t> toggles(n.cell_outputs.size(), 0);
  EnergyResult r;
  r.arch = arch.name;
  r.stream = stream_name;
  r.fragments = stream.size();
  r.voltage = lib.voltage;
  r.cell_outputs = n.cell_outputs.size();
  r.lane_clocks = unit->count_toggles(stream.data(), stream.size(), toggles.data());
  std::vector<bool> is_top(n.nodes.size(), false);
  for (const PortBit& p : n.outputs) is_top[static_cast<std::size_t>(p.node)] = true;
  const double v2 = lib.voltage * lib.voltage;
  double internal = 0, switching = 0;
  for (std::size_t k = 0; k < n.cell_outputs.size(); ++k) {
    r.toggles += toggles[k];
    if (toggles[k] == 0) continue;
    const CellOutput& c = n.cell_outputs[k];
    const Pin& pin = lib.cell(c.type).pins.at(c.pin);
    const double load = load_pf(lib, c, is_top[static_cast<std::size_t>(c.node)], o);
    internal += static_cast<double>(toggles[k]) *
                mean_energy(pin.rise_energy, pin.fall_energy, load, o.input_transition_ns);
    switching += static_cast<double>(toggles[k]) * 0.5 * load * v2;
  }
  // Per lane clock: every flop's clock pin rises and falls; every cell leaks for one period.
  double clock = 0, leak_nw = 0;
  for (const auto& [type, count] : n.cell_counts) {
    const Cell& c = lib.cell(type);
    leak_nw += c.leakage * static_cast<double>(count);
    if (!c.has_ff) continue;
    const Pin& clk = c.pins.at(c.ff.clocked_on);
    clock += static_cast<double>(count) *
             (2 * mean_energy(clk.rise_energy, clk.fall_energy, 0, o.input_transition_ns) +
              clk.capacitance * v2);
  }
  const double frag = static_cast<double>(r.fragments), clocks = static_cast<double>(r.lane_clocks);
  r.internal_pj = internal / frag;
  r.switching_pj = switching / frag;
  // At full rate a fragment takes one clock: the clock and the leakage of one period each.
  r.clock_pj = clock;
  r.leakage_pj = leak_nw * 1e-9 * (1e-6 / o.clock_mhz) * 1e12;
  r.activity = static_cast<double>(r.toggles) / (static_cast<double>(r.cell_outputs) * clocks);
  return r;
}

nlohmann::ordered_json energy_json(const EnergyResult& r, const EnergyOptions& o) {
  return {{"arch", r.arch},
          {"stream", r.stream},
          {"fragments", r.fragments},
          {"lane_clocks", r.lane_clocks},
          {"toggles", r.toggles},
          {"cell_outputs", r.cell_outputs},
          {"activity", r.activity},
          {"voltage", r.voltage},
          {"clock_mhz", o.clock_mhz},
          {"input_transition_ns", o.input_transition_ns},
          {"pj_per_fragment", r.total_pj()},
          {"internal_pj", r.internal_pj},
          {"switching_pj", r.switching_pj},
          {"clock_pj", r.clock_pj},
          {"leakage_pj", r.leakage_pj},
          {"power_mw", r.power_mw(o.clock_mhz)},
          {"bound", "lower: zero-delay toggles, no glitches, no wires, ideal clock tree"}};
}

std::string energy_table(const std::vector<EnergyResult>& rs, const EnergyOptions& o) {
  std::string t;
  char line[256];
  std::snprintf(line, sizeof line, "%-26s %-12s %10s %8s %9s %9s %9s %9s %9s\n", "arch", "stream",
                "fragments", "activity", "pJ/frag", "internal", "switching", "clock", "leakage");
  t += line;
  for (const EnergyResult& r : rs) {
    std::snprintf(line, sizeof line, "%-26s %-12s %10llu %8.4f %9.2f %9.2f %9.2f %9.2f %9.4f\n",
                  r.arch.c_str(), r.stream.c_str(), static_cast<unsigned long long>(r.fragments),
                  r.activity, r.total_pj(), r.internal_pj, r.switching_pj, r.clock_pj,
                  r.leakage_pj);
    t += line;
  }
  std::snprintf(line, sizeof line,
                "\nOSU 0.18 um (academic library, typical corner, %.1f V), %.0f MHz, one fragment "
                "a clock. Lower "
                "bounds: zero-delay toggles (no glitches), no wires, ideal clock tree; for "
                "ranking, not sign-off.\n",
                rs.empty() ? 0.0 : rs.front().voltage, o.clock_mhz);
  return t + line;
}

}  // namespace brdf::sim::gates
