// The gate engine's unit as brdfsim sees it: an RtlUnit (sim/harness.hpp) of W lanes that runs at
// full rate only, plus the toggle count the energy estimate needs. Implemented by the generated
// plug-in (sim/gates/gate_runtime.hpp), which includes this header.
#pragma once

#include <cstdint>

#include "sim/harness.hpp"

namespace brdf::sim::gates {

class GateUnit : public RtlUnit {
 public:
  /// Streams in[0..count) with lane j taking the j-th contiguous 1/W of them, one fragment a
  /// clock, and adds to toggles[k] the lanes where entry k of Netlist::cell_outputs changed, per
  /// clock (zero delay: no glitches), from the first input's clock until the last result is out.
  /// Returns the lane clocks run (every lane counts, idle ones too). Throws std::logic_error when
  /// the plug-in was generated without toggle counting.
  virtual std::uint64_t count_toggles(const Vector* in, std::uint64_t count,
                                      std::uint64_t* toggles) = 0;
};

}  // namespace brdf::sim::gates
