// Sink: the consumer of the units' results (the framebuffer write side), with random
// back-pressure. Each clock and for each unit it lowers out_ready_i with probability `stall`,
// independently per unit, and reports every output transfer (out_valid_o && out_ready_i at the
// rising edge) to the scoreboard.
#pragma once

#include <cstdint>
#include <random>
#include <systemc>

#include "model/golden.hpp"
#include "sim/systemc/transaction.hpp"

namespace brdf::sc {

class Sink : public sc_core::sc_module {
 public:
  sc_core::sc_in<bool> clk_i{"clk_i"};
  sc_core::sc_vector<sc_core::sc_in<bool>> out_valid_i;
  sc_core::sc_vector<sc_core::sc_out<bool>> out_ready_o;
  sc_core::sc_vector<sc_core::sc_in<std::uint32_t>> out_spec_i;
  sc_core::sc_vector<sc_core::sc_in<std::uint32_t>> out_flags_i;
  sc_core::sc_port<DeliverIf> deliver{"deliver"};

  SC_HAS_PROCESS(Sink);
  Sink(const sc_core::sc_module_name& name, unsigned units, double stall, std::uint64_t seed,
       const sc_core::sc_time& period, Fault fault = Fault::None)
      : sc_module(name),
        out_valid_i("out_valid_i", units),
        out_ready_o("out_ready_o", units),
        out_spec_i("out_spec_i", units),
        out_flags_i("out_flags_i", units),
        stall_(stall),
        period_(period),
        fault_(fault),
        rng_(seed ^ 0xd1b54a32d192ed03ull) {
    SC_METHOD(tick);
    sensitive << clk_i.pos();
    dont_initialize();
  }

  /// Unit-cycles with a result waiting and out_ready_i low (summed over the units).
  std::uint64_t stall_cycles() const { return stall_cycles_; }

 private:
  void tick() {
    const std::uint64_t cycle = cycle_of(sc_core::sc_time_stamp(), period_);
    for (unsigned u = 0; u < out_valid_i.size(); ++u) {
      if (out_valid_i[u].read()) {
        if (out_ready_o[u].read()) {
          UnitResult r{out_spec_i[u].read(), out_flags_i[u].read()};
          // Injected fault: one result's spec LSB flipped on the way to the scoreboard.
          if (fault_ == Fault::Corrupt && u == 0 && ++seen0_ == kFaultAt) r.spec ^= 1u;
          deliver->delivered(u, r, cycle);
        } else {
          ++stall_cycles_;
        }
      }
      out_ready_o[u].write(!(stall_ > 0.0 && coin_(rng_) < stall_));
    }
  }

  double stall_;
  sc_core::sc_time period_;
  Fault fault_;
  std::uint64_t seen0_ = 0;  // unit 0's deliveries, counted only for a fault
  std::mt19937_64 rng_;
  std::uniform_real_distribution<double> coin_{0.0, 1.0};
  std::uint64_t stall_cycles_ = 0;
};

}  // namespace brdf::sc
