// The ASIC figures of `brdfsim tradeoff`: brdf_unit mapped by Yosys to the OSU 0.18 um standard
// cells (qflow-tech-osu018: an academic library, typical corner, 1.8 V) and timed by OpenSTA,
// with no wires and no placement: for ranking configurations, not for sign-off. The one
// Yosys script of that mapping lives here; its one cached run is sim/flow/synthesis.hpp's,
// which the gate engine reads too.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "model/arch.hpp"
#include "sim/flow/tradeoff_tools.hpp"

namespace brdf::sim::tradeoff {

/// OSU 0.18 um from qflow-tech-osu018.
const char* const kOsu018Lib = "/usr/share/qflow/tech/osu018/osu018_stdcells.lib";

/// The clock OpenSTA times against (ns): a path's delay is this minus the worst slack.
constexpr double kAsicPeriodNs = 10.0;

/// The Yosys script (sim/flow/templates/asic_osu018.ys) that maps `a` (its RTL `files`) to the
/// library, reading OUT.constr's constraints (the caller writes kAsicConstraints there): `stat
/// -liberty` into OUT.stat, the netlist as OUT.json and as OUT.v (the simple Verilog OpenSTA
/// reads), OUT being `out` (a path without extension).
std::string osu_script(const std::vector<std::string>& files, const arch::Config& a,
                       const std::string& out);

/// OpenSTA's script (sta.tcl): the library and `netlist`, clk_i at `period_ns`, every input but
/// the clock driven by a BUFX2 and every output loaded with 0.01 pF, as ABC was told; ideal
/// clock; then the `report` command lines.
std::string sta_script(const std::string& netlist, double period_ns, const std::string& report);

/// ABC's constraints: without a driving cell and a load, ABC leaves fan-out unbuffered (a 47.8 ns
/// path instead of 6.47 on paper).
const char* const kAsicConstraints = "set_driving_cell BUFX2\nset_load 0.01\n";

/// The longest the OSU mapping may run (s). ABC did not finish correct's 23,418 generic cells
/// in 45 min; such a row gets a note, and the cached failure keeps the next run from waiting
/// again.
constexpr int kAsicTimeoutS = 600;
/// timeout(1)'s exit code when the command ran out of time: the ASIC step's "did not finish".
constexpr int kTimedOut = 124;

/// The OSU netlist of `a` (synthesise(), sim/flow/synthesis.hpp, in the trade-off's cache) timed
/// by OpenSTA (a cached tool run). A failed step gives a note instead of figures.
AsicResult run_asic(const ToolContext& ctx, const arch::Config& a);

/// The figures of one run's log: Yosys's `stat -liberty` and OpenSTA's `report_checks`.
AsicResult read_asic_log(const std::string& log);

/// The trade-off's ASIC table (empty when no row has figures), with its label.
std::string asic_markdown(const std::vector<Row>& rows);

/// OpenSTA's report_power (mW, total) of an OSU netlist (`netlist_v`) with every net but the
/// clock at `activity` toggles a clock and duty 0.5, clocked at `clock_mhz`: the vectorless
/// figure to set beside the toggle-counted energy. Throws std::runtime_error when sta fails.
double sta_power_mw(const std::string& netlist_v, double activity, double clock_mhz);

}  // namespace brdf::sim::tradeoff
