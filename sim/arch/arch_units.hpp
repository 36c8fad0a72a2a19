// The Verilated alternative architectures behind one interface: a BlockUnit for the sweep (one
// virtual call per n block; BasicHarness<Vtop>::stream_fast inlined inside it) and stream() for
// `brdfsim eval --arch` and the tests. Every name of brdf::arch::all() has RTL here.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "model/arch.hpp"
#include "sim/harness.hpp"
#include "sim/sweep.hpp"

namespace brdf::sim::arch_rtl {

struct Delivered {
  std::size_t index;
  UnitResult result;
};

/// Throws std::invalid_argument naming the known architectures for an unknown name.
std::unique_ptr<BlockUnit> make_block_unit(const std::string& name);

/// BasicHarness<Vtop>::stream() of the architecture's RTL (reset first, then the stream).
std::vector<Delivered> stream(const std::string& name, const std::vector<Vector>& in,
                              const StreamOpts& opts = {}, StreamStats* stats = nullptr);

/// The RTL file list of an architecture's top, absolute paths, compile order.
std::vector<std::string> rtl_files(const std::string& name);

/// Sweep configuration pieces for an architecture (golden block evaluator and RTL factory);
/// "paper" leaves cfg unchanged (the sweep's own brdf_unit path).
void configure_sweep(const std::string& name, SweepConfig& cfg);

}  // namespace brdf::sim::arch_rtl
