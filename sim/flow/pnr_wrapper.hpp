// Place-and-route harnesses for `brdfsim tradeoff`: a generated top per architecture
// that puts one flop stage on every port of the unit, so that nextpnr-ice40's Fmax of clk_i is a
// register-to-register figure of the unit itself (its combinational input conditioning and
// in_ready_o, combinational from out_ready_i, included) and not a pin-to-register one.
//
// Two forms, chosen by the package's pin count:
//   registered  every unit port on a pin behind a register (cos_width + 34 pins; iCE40 HX8K ct256)
//   shift       5 pins: a serial-in shift register drives the unit's inputs in parallel, and a
//               load/shift register captures its outputs and shifts them out (UP5K sg48, 39
//               user IOs, cannot hold the 50 pins of a 16-bit unit)
// Either way every input bit of the unit comes from a flop and every output bit goes into one.
// Neither is a working stream (the registered ready is a cycle late): only timing and area
// count. Not guaranteed: that nextpnr keeps the wrapper's flops out of the unit's logic cells
// (it packs a flop with the LUT that feeds it; the wrapper's flops are fed by pins or by the
// unit's own output registers, so each costs about one LC).
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace brdf::sim::pnr {

enum class Harness { kRegistered, kShift };
const char* harness_name(Harness h);  ///< "registered", "shift"

/// An iCE40 part and package of the trade-off.
struct Device {
  std::string id;       ///< --devices name: "hx8k", "up5k"
  std::string label;    ///< "HX8K" (table headings)
  std::string nextpnr;  ///< device and package arguments of nextpnr-ice40
  int io_pins;          ///< user IOs of the package
  int lcs;              ///< logic cells (LUT4 + flop)
  int dsps;             ///< SB_MAC16 blocks; > 0: synth_ice40 -dsp
};

/// Every device, in the default order (the first is the default primary).
const std::vector<Device>& devices();
/// nullptr when unknown.
const Device* find_device(const std::string& id);
/// "hx8k, up5k" for messages.
std::string device_names();

/// Pins of the registered form for a unit with a cos_width-bit cos port (clock, reset, every
/// stream port).
int registered_pins(int cos_width);
/// kRegistered when the registered form fits the package's pins, else kShift.
Harness harness_for(const Device& d, int cos_width);

struct Wrapper {
  std::string module;  ///< <top>_pnr_reg or <top>_pnr_shift
  std::string text;    ///< SystemVerilog, one module (reads no package: the widths are literals)
  Harness harness;
};

/// The unit a wrapper holds: RTL top `top` with parameters `params`, whose in_cos_i is
/// cos_width bits (n 10, spec 16, flags 2); `tag` names the wrapper (<tag>_pnr_reg).
struct Unit {
  std::string tag;
  std::string top;
  std::vector<std::pair<std::string, int>> params;
  int cos_width;
};

/// Throws std::invalid_argument for a cos_width outside 2..32 or an empty top or tag.
Wrapper make_wrapper(const Unit& u, Harness h);

}  // namespace brdf::sim::pnr
