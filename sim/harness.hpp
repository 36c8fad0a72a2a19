// The one RTL harness: any architecture's Verilated brdf_unit (model/arch_manifest.def) behind
// one interface, RtlUnit, made by name. It owns the unit's VerilatedContext, the model and (on
// request) an FST tracer, and moves transactions through the valid/ready ports. One unit per
// thread. The implementation (BasicHarness<Top>, sim/harness_impl.hpp) is instantiated once per
// Verilated class in sim/rtl_units.cpp.
//
// A cycle is: drive inputs with clk low, settle, sample the handshake, rising edge. Ports reach
// C++ unsigned: in_cos_i is written masked to the unit's width and nothing signed is read back.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "model/golden.hpp"
#include "sim/vector.hpp"

namespace brdf::arch {
struct Config;  // model/arch.hpp
}

namespace brdf::sim {

/// Back-pressure and gap pattern for stream(): each cycle the source withholds valid with
/// probability `gap` and the sink withholds ready with probability `stall`.
struct StreamOpts {
  double gap = 0.0;
  double stall = 0.0;
  std::uint64_t seed = 1;
  /// Pulse rst_ni low for one cycle at this cycle (0: never); in-flight transactions are lost by
  /// design and dropped from the results, and the stream resumes after it.
  std::uint64_t reset_at_cycle = 0;
};

struct StreamStats {
  std::uint64_t cycles = 0;
  std::uint64_t stall_cycles = 0;  ///< cycles with a result waiting and out_ready_i low
  std::uint64_t accepted = 0;
  std::uint64_t delivered = 0;
  std::uint64_t dropped_by_reset = 0;
  std::uint64_t first_latency = 0;  ///< cycles from the first accept to its result
  int lanes = 1;                    ///< units in lockstep behind these cycles (RtlUnit::lanes)
};

/// One output transfer: the result and the index of the input it answers, assigned in
/// acceptance order (the scoreboard's queue).
struct Delivered {
  std::size_t index;
  UnitResult result;
};

class RtlUnit {
 public:
  virtual ~RtlUnit() = default;

  /// Starts an FST trace of everything that follows (tracing is compiled in, off by default), in
  /// the unit's own time: from now on a clock lasts `period_ps` (even) at the models' 1 ps
  /// timeprecision, so GTKWave shows 10 ns per clock at 100 MHz (util/clock.hpp).
  virtual void open_trace(const std::string& path, std::uint64_t period_ps) = 0;
  virtual void close_trace() = 0;

  /// Asynchronous reset held for `cycles` clocks, then released.
  virtual void reset(int cycles = 2) = 0;

  /// Streams `in` through the unit, returning the results in arrival order. Inputs accepted
  /// before a reset pulse and not delivered by then are dropped (counted in stats).
  virtual std::vector<Delivered> stream(const std::vector<Vector>& in, const StreamOpts& opts = {},
                                        StreamStats* stats = nullptr) = 0;

  /// Outputs for in[0..count), streamed at full rate with out_ready_i high, into out[0..count)
  /// (the sweep's loop: no allocation or virtual call per vector).
  virtual void run_full_rate(const Vector* in, std::uint64_t count, UnitResult* out) = 0;

  virtual std::uint64_t cycles() const = 0;

  /// Units advancing in lockstep: run_full_rate() takes this many vectors a cycle, stream()
  /// uses the first.
  virtual int lanes() const = 0;
};

/// Which Verilated model of an architecture: the unit itself (tracing, every test of the
/// handshake), or BRDF_LANES copies of it in one model (sim/lanes/brdf_lanes.sv, no tracing), for
/// full-rate bulk runs.
enum class Model { kSingle, kLanes };

/// The Verilated unit of configuration `arch` (arch::resolve()), reset; its model is built on
/// first use into the model cache. Throws InputError when the toolchain is missing.
std::unique_ptr<RtlUnit> make_rtl_unit(const arch::Config& arch, Model model = Model::kSingle);

/// The shared object of that model in the cache, built first when missing (`jobs` compiles at
/// once, 0: one per core).
std::string rtl_model_library(const arch::Config& arch, Model model, unsigned jobs = 0);

/// The unit's results for `in`, in input order (reset first, full rate, no back-pressure).
/// Throws std::runtime_error if the RTL loses or reorders a transaction.
std::vector<UnitResult> run_in_order(RtlUnit& unit, const std::vector<Vector>& in,
                                     StreamStats* stats = nullptr);

/// Results for `in`, in input order, from architecture `arch`'s RTL (a fresh lanes model, full
/// rate) or, with rtl = false, its golden model; stats gets the lanes model's cycles (0 for the
/// golden model).
std::vector<UnitResult> evaluate(const arch::Config& arch, const std::vector<Vector>& in, bool rtl,
                                 StreamStats* stats = nullptr);

/// rtl/brdf.f: every RTL source, absolute paths, compile order.
std::vector<std::string> rtl_sources();

}  // namespace brdf::sim
