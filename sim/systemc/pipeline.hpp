// Pipeline: the shading pipeline around K Verilated brdf_units, as one SystemC top module.
//
//   FragmentSource -> in_fifo -> Dispatcher -> unit_fifo[k] -> UnitSlot[k] (Vbrdf_unit_sc) -> Sink
//                                                                 | accept          deliver |
//                                                          GoldenReference -> Scoreboard <--+
//
// A supervisor process on the clock holds rst_ni low for the first ResetCycles rising edges,
// stops the run (sc_stop()) at the first rising edge after every transaction has been delivered,
// or once the pipeline has drained with transactions missing (the source is done, the FIFOs are
// empty and nothing is in flight: those are lost), or, as a watchdog, when nothing has moved for
// kWatchdogCycles (a stuck pipeline: the run fails).
#pragma once

#include <cstdint>
#include <memory>
#include <systemc>

#include "sim/systemc/dispatcher.hpp"
#include "sim/systemc/fragment_source.hpp"
#include "sim/systemc/golden_reference.hpp"
#include "sim/systemc/scoreboard.hpp"
#include "sim/systemc/sink.hpp"
#include "sim/systemc/unit_slot.hpp"

namespace brdf::sc {

struct PipelineConfig {
  unsigned units = 1;
  DispatchPolicy policy = DispatchPolicy::FirstFree;
  unsigned in_fifo_depth = 16;
  unsigned unit_fifo_depth = 4;
  double stall = 0.0;
  sc_core::sc_time period{10, sc_core::SC_NS};
  std::uint64_t seed = 1;
  bool keep_results = false;
  Fault fault = Fault::None;  ///< deliberate fault (a test of the scoreboard)
  FragmentSource::Config source;
};

class Pipeline : public sc_core::sc_module {
 public:
  static constexpr std::uint64_t kResetCycles = 2;
  static constexpr std::uint64_t kWatchdogCycles = 10000;
  static constexpr std::uint64_t kDrainCycles = kLatencyCycles + 2;

  SC_HAS_PROCESS(Pipeline);
  Pipeline(const sc_core::sc_module_name& name, const PipelineConfig& cfg)
      : sc_module(name),
        clk("clk", cfg.period),
        source("source", cfg.source),
        in_fifo("in_fifo", static_cast<int>(cfg.in_fifo_depth)),
        dispatcher("dispatcher", cfg.units, cfg.policy),
        unit_fifo("unit_fifo"),
        unit("unit"),
        out_valid("out_valid", cfg.units),
        out_ready("out_ready", cfg.units),
        out_spec("out_spec", cfg.units),
        out_flags("out_flags", cfg.units),
        sink("sink", cfg.units, cfg.stall, cfg.seed, cfg.period, cfg.fault),
        reference("reference"),
        scoreboard("scoreboard", cfg.units, source.total(), cfg.keep_results),
        period_(cfg.period) {
    unit_fifo.init(cfg.units, [&](const char* nm, std::size_t) {
      return new sc_core::sc_fifo<Fragment>(nm, static_cast<int>(cfg.unit_fifo_depth));
    });
    unit.init(cfg.units, [&](const char* nm, std::size_t k) {
      return new UnitSlot(nm, static_cast<unsigned>(k), cfg.period, cfg.fault);
    });
    source.clk_i(clk);
    source.rst_ni(rst_n);
    source.out(in_fifo);
    dispatcher.clk_i(clk);
    dispatcher.in(in_fifo);
    sink.clk_i(clk);
    sink.deliver(scoreboard.deliver_in);
    reference.expect(scoreboard.expect_in);
    for (unsigned k = 0; k < cfg.units; ++k) {
      dispatcher.out[k](unit_fifo[k]);
      UnitSlot& u = unit[k];
      u.clk_i(clk);
      u.rst_ni(rst_n);
      u.in(unit_fifo[k]);
      u.accept(reference.accept);
      u.out_valid_o(out_valid[k]);
      u.out_ready_i(out_ready[k]);
      u.out_spec_o(out_spec[k]);
      u.out_flags_o(out_flags[k]);
      sink.out_valid_i[k](out_valid[k]);
      sink.out_ready_o[k](out_ready[k]);
      sink.out_spec_i[k](out_spec[k]);
      sink.out_flags_i[k](out_flags[k]);
    }
    SC_METHOD(supervise);
    sensitive << clk.posedge_event();
    dont_initialize();
  }

  bool timed_out() const { return timed_out_; }
  /// Rising edges up to and including the one of the last delivery (0 if none).
  std::uint64_t cycles() const {
    return scoreboard.delivered() ? scoreboard.last_delivery_cycle() + 1 : 0;
  }
  /// Rising edges simulated in all (includes the reset and, after a timeout, the watchdog).
  std::uint64_t edges() const { return edges_; }

  sc_core::sc_clock clk;
  sc_core::sc_signal<bool> rst_n{"rst_n", false};
  FragmentSource source;
  sc_core::sc_fifo<Fragment> in_fifo;
  Dispatcher dispatcher;
  sc_core::sc_vector<sc_core::sc_fifo<Fragment>> unit_fifo;
  sc_core::sc_vector<UnitSlot> unit;
  sc_core::sc_vector<sc_core::sc_signal<bool>> out_valid, out_ready;
  sc_core::sc_vector<sc_core::sc_signal<std::uint32_t>> out_spec, out_flags;
  Sink sink;
  GoldenReference reference;
  Scoreboard scoreboard;

 private:
  void supervise() {
    const std::uint64_t cycle = cycle_of(sc_core::sc_time_stamp(), period_);
    edges_ = cycle + 1;
    if (cycle + 1 == kResetCycles) rst_n.write(true);  // released after edge kResetCycles - 1
    if (scoreboard.all_delivered()) {
      sc_core::sc_stop();
      return;
    }
    bool drained = source.done() && scoreboard.outstanding() == 0 && in_fifo.num_available() == 0;
    for (const auto& u : unit) drained = drained && u.idle();
    drained_cycles_ = drained ? drained_cycles_ + 1 : 0;
    if (drained_cycles_ > kDrainCycles) {
      sc_core::sc_stop();  // nothing left anywhere: the missing transactions are lost
      return;
    }
    const std::uint64_t progress = scoreboard.progress() + source.sent();
    if (progress != last_progress_) {
      last_progress_ = progress;
      last_progress_cycle_ = cycle;
    } else if (cycle - last_progress_cycle_ > kWatchdogCycles) {
      timed_out_ = true;
      sc_core::sc_stop();
    }
  }

  sc_core::sc_time period_;
  std::uint64_t edges_ = 0;
  std::uint64_t last_progress_ = 0;
  std::uint64_t last_progress_cycle_ = 0;
  std::uint64_t drained_cycles_ = 0;
  bool timed_out_ = false;
};

}  // namespace brdf::sc
