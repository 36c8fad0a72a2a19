// Dispatcher: moves fragments from the input FIFO into K per-unit FIFOs, at most one per unit per
// clock (a K-wide crossbar), in stream order.
//
// Policies:
//   RoundRobin: fragment i goes to unit i mod K; a full unit FIFO blocks the head of the stream
//               (head-of-line blocking) until it drains.
//   FirstFree:  each fragment goes to the first unit, counting on from the one after the last
//               served, whose FIFO has room; a stalled unit is skipped.
// Either way every unit sees its fragments in stream order, so the scoreboard checks each unit
// in order and the reorder step (by tag) rebuilds the stream order.
#pragma once

#include <cstdint>
#include <systemc>

#include "sim/systemc/transaction.hpp"

namespace brdf::sc {

enum class DispatchPolicy { RoundRobin, FirstFree };

class Dispatcher : public sc_core::sc_module {
 public:
  sc_core::sc_in<bool> clk_i{"clk_i"};
  sc_core::sc_fifo_in<Fragment> in{"in"};
  sc_core::sc_vector<sc_core::sc_fifo_out<Fragment>> out;

  SC_HAS_PROCESS(Dispatcher);
  Dispatcher(const sc_core::sc_module_name& name, unsigned units, DispatchPolicy policy)
      : sc_module(name), out("out", units), policy_(policy) {
    SC_METHOD(tick);
    sensitive << clk_i.pos();
    dont_initialize();
  }

  /// Cycles in which a fragment waited in the input FIFO but could not be dispatched at all.
  std::uint64_t blocked_cycles() const { return blocked_cycles_; }

 private:
  void tick() {
    const unsigned k = static_cast<unsigned>(out.size());
    unsigned moved = 0;
    if (policy_ == DispatchPolicy::RoundRobin) {
      for (unsigned i = 0; i < k && in->num_available() > 0; ++i) {
        if (out[next_]->num_free() == 0) break;  // in order: wait for this unit
        move(next_);
        next_ = next_ + 1 == k ? 0 : next_ + 1;
        ++moved;
      }
    } else {
      const unsigned start = next_;
      for (unsigned i = 0; i < k && in->num_available() > 0; ++i) {
        const unsigned u = (start + i) % k;
        if (out[u]->num_free() == 0) continue;
        move(u);
        next_ = u + 1 == k ? 0 : u + 1;
        ++moved;
      }
    }
    if (moved == 0 && in->num_available() > 0) ++blocked_cycles_;
  }

  void move(unsigned u) {
    Fragment f;
    in->nb_read(f);
    out[u]->nb_write(f);
  }

  DispatchPolicy policy_;
  unsigned next_ = 0;
  std::uint64_t blocked_cycles_ = 0;
};

}  // namespace brdf::sc
