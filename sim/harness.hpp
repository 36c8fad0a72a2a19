// BasicHarness<Top>: owns one Verilated unit, its VerilatedContext and (on request) an FST
// tracer, and moves transactions through the unit's valid/ready ports. One harness per thread.
// Top is any Verilated class with brdf_unit's ports (every architecture of sim/arch has them);
// UnitHarness is the harness of brdf_unit itself. The member definitions are in
// sim/harness_impl.hpp: brdf_unit's are compiled once in sim/harness.cpp, other tops include
// that header and instantiate BasicHarness for their class.
//
// A cycle is: drive inputs with clk low, settle, sample the handshake, rising edge. Ports reach
// C++ unsigned: in_cos_i is written masked and nothing signed is read back.
#pragma once

#include <cstdint>
#include <deque>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "model/golden.hpp"
#include "sim/vector.hpp"

class VerilatedContext;
class VerilatedFstC;
class Vbrdf_unit;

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
  std::uint64_t stall_cycles = 0;   ///< cycles with a result waiting and out_ready_i low
  std::uint64_t accepted = 0;
  std::uint64_t delivered = 0;
  std::uint64_t dropped_by_reset = 0;
  std::uint64_t first_latency = 0;  ///< cycles from the first accept to its result
};

template <class Top>
class BasicHarness {
 public:
  /// cos_width: in_cos_i bits of Top (a knob of some architectures); codes are masked to it.
  explicit BasicHarness(int cos_width = kCos.width);
  ~BasicHarness();
  BasicHarness(const BasicHarness&) = delete;
  BasicHarness& operator=(const BasicHarness&) = delete;

  /// Starts an FST trace of everything that follows (tracing is compiled in, off by default).
  void open_trace(const std::string& path);
  void close_trace();

  /// Asynchronous reset held for `cycles` clocks, then released.
  void reset(int cycles = 2);

  /// One output transfer: the result and the index of the input it answers, assigned in
  /// acceptance order (the scoreboard's queue).
  struct Delivered {
    std::size_t index;
    UnitResult result;
  };

  /// Streams `in` through the unit, returning the results in arrival order. Inputs accepted
  /// before a reset pulse and not delivered by then are dropped (counted in stats).
  std::vector<Delivered> stream(const std::vector<Vector>& in, const StreamOpts& opts = {},
                                StreamStats* stats = nullptr);

  /// Full-rate streaming with out_ready held high, for sweeps: calls sink(index, result) for
  /// each input in order. No allocation per vector.
  template <typename Source, typename Sink>
  void stream_fast(std::uint64_t count, Source&& source, Sink&& sink);

  std::uint64_t cycles() const { return cycles_; }
  Top& top() { return *top_; }

 private:
  void drive(bool valid, const Vector& v, bool out_ready);
  void settle();
  void rising_edge();
  bool in_ready() const;
  bool out_valid() const;
  UnitResult out() const;

  std::unique_ptr<VerilatedContext> ctx_;
  std::unique_ptr<Top> top_;
  std::unique_ptr<VerilatedFstC> trace_;
  int cos_width_;
  std::uint64_t cycles_ = 0;
  std::uint64_t last_dump_ = ~std::uint64_t{0};  // time of the last trace sample
};

using UnitHarness = BasicHarness<Vbrdf_unit>;
extern template class BasicHarness<Vbrdf_unit>;  // compiled in sim/harness.cpp

}  // namespace brdf::sim

#include "sim/harness_inl.hpp"
