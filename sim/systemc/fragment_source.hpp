// FragmentSource: offers the fragment stream to the input FIFO, up to `rate` fragments per clock.
//
// The stream is either a list (a scene's fragment file) or RandomFragments(seed). Each cycle,
// with probability `gap`, the source offers nothing (an input gap); otherwise it writes as many
// fragments as the rate and the FIFO's free space allow. Nothing is offered while rst_ni is low.
// Fragments are tagged 0, 1, 2, ... in stream order.
#pragma once

#include <cstdint>
#include <random>
#include <systemc>
#include <vector>

#include "sim/vector.hpp"
#include "sim/systemc/random_fragments.hpp"
#include "sim/systemc/transaction.hpp"

namespace brdf::sc {

class FragmentSource : public sc_core::sc_module {
 public:
  sc_core::sc_in<bool> clk_i{"clk_i"};
  sc_core::sc_in<bool> rst_ni{"rst_ni"};
  sc_core::sc_fifo_out<Fragment> out{"out"};

  struct Config {
    const std::vector<sim::Vector>* list = nullptr;  ///< a fragment file; null: random
    std::uint64_t count = 0;                         ///< random fragments to send
    std::uint64_t seed = 1;
    unsigned rate = 1;    ///< fragments offered per clock at most
    double gap = 0.0;     ///< probability of offering nothing in a cycle
    bool record = false;  ///< keep every sent fragment (for --dump-fragments)
  };

  SC_HAS_PROCESS(FragmentSource);
  FragmentSource(const sc_core::sc_module_name& name, const Config& cfg)
      : sc_module(name),
        cfg_(cfg),
        total_(cfg.list ? cfg.list->size() : cfg.count),
        random_(cfg.seed),
        coin_rng_(cfg.seed ^ 0x9e3779b97f4a7c15ull) {
    SC_METHOD(tick);
    sensitive << clk_i.pos();
    dont_initialize();
  }

  std::uint64_t total() const { return total_; }
  std::uint64_t sent() const { return sent_; }
  bool done() const { return sent_ == total_; }
  std::uint64_t gap_cycles() const { return gap_cycles_; }
  /// Cycles in which the source had a fragment to offer but the input FIFO was full.
  std::uint64_t blocked_cycles() const { return blocked_cycles_; }
  const std::vector<sim::Vector>& recorded() const { return recorded_; }

 private:
  void tick() {
    if (!rst_ni.read() || done()) return;
    if (cfg_.gap > 0.0 && coin_(coin_rng_) < cfg_.gap) {
      ++gap_cycles_;
      return;
    }
    for (unsigned i = 0; i < cfg_.rate && !done(); ++i) {
      if (out->num_free() == 0) {
        ++blocked_cycles_;
        break;
      }
      Fragment f;
      f.tag = sent_;
      if (cfg_.list) {
        f.cos_code = (*cfg_.list)[sent_].cos_code;
        f.n_code = (*cfg_.list)[sent_].n_code;
      } else {
        random_.next(f.cos_code, f.n_code);
      }
      if (cfg_.record) recorded_.push_back({f.cos_code, f.n_code});
      out->nb_write(f);
      ++sent_;
    }
  }

  Config cfg_;
  std::uint64_t total_;
  RandomFragments random_;
  std::mt19937_64 coin_rng_;
  std::uniform_real_distribution<double> coin_{0.0, 1.0};
  std::uint64_t sent_ = 0;
  std::uint64_t gap_cycles_ = 0;
  std::uint64_t blocked_cycles_ = 0;
  std::vector<sim::Vector> recorded_;
};

}  // namespace brdf::sc
