// UnitSlot: one Verilated brdf_unit (SystemC model Vbrdf_unit_sc) with the driver of its input
// stream. It takes fragments from its own FIFO, holds each on in_valid_i/in_cos_i/in_n_i until
// the unit accepts it (in_valid_i && in_ready_o at a rising edge) and reports every accept to
// the golden reference. The output stream (out_*) is passed through to the sink.
//
// Timing: the driver runs on the rising edge and reads the values the signals had just before
// it (SystemC updates signals after the evaluation phase), so a transfer is exactly the RTL's
// valid && ready at that edge. in_ready_o depends combinationally on out_ready_i; the sink writes
// out_ready_i at the edge and the model settles in later delta cycles of the same time step.
// Ports reach C++ unsigned: in_cos_i is written masked to 16 bits (no signed value is read back).
#pragma once

#include <cstdint>
#include <memory>
#include <systemc>

#include "Vbrdf_unit_sc.h"
#include "model/fixed.hpp"
#include "model/formats.hpp"
#include "sim/systemc/transaction.hpp"

namespace brdf::sc {

class UnitSlot : public sc_core::sc_module {
 public:
  sc_core::sc_in<bool> clk_i{"clk_i"};
  sc_core::sc_in<bool> rst_ni{"rst_ni"};
  sc_core::sc_fifo_in<Fragment> in{"in"};
  sc_core::sc_port<AcceptIf> accept{"accept"};
  sc_core::sc_out<bool> out_valid_o{"out_valid_o"};
  sc_core::sc_in<bool> out_ready_i{"out_ready_i"};
  sc_core::sc_out<std::uint32_t> out_spec_o{"out_spec_o"};
  sc_core::sc_out<std::uint32_t> out_flags_o{"out_flags_o"};

  SC_HAS_PROCESS(UnitSlot);
  UnitSlot(const sc_core::sc_module_name& name, unsigned id, const sc_core::sc_time& period,
           Fault fault = Fault::None)
      : sc_module(name),
        id_(id),
        period_(period),
        fault_(id == 0 ? fault : Fault::None),
        rtl_(std::make_unique<Vbrdf_unit_sc>("u_rtl")) {
    rtl_->clk_i(clk_i);
    rtl_->rst_ni(rst_ni);
    rtl_->in_valid_i(in_valid_);
    rtl_->in_ready_o(in_ready_);
    rtl_->in_cos_i(in_cos_);
    rtl_->in_n_i(in_n_);
    rtl_->out_valid_o(out_valid_o);
    rtl_->out_ready_i(out_ready_i);
    rtl_->out_spec_o(out_spec_o);
    rtl_->out_flags_o(out_flags_o);
    SC_METHOD(drive);
    sensitive << clk_i.pos();
    dont_initialize();
  }
  ~UnitSlot() override { rtl_->final(); }

  Vbrdf_unit_sc& rtl() { return *rtl_; }
  std::uint64_t accepted() const { return accepted_; }
  /// Nothing held for the unit and nothing in its FIFO.
  bool idle() const { return !have_ && in->num_available() == 0; }
  /// Cycles out of reset in which the unit had no fragment to take (its FIFO was empty).
  std::uint64_t starved_cycles() const { return starved_cycles_; }

 private:
  void drive() {
    if (in_valid_.read() && in_ready_.read()) {
      accept->accepted(id_, hold_, cycle_of(sc_core::sc_time_stamp(), period_));
      ++accepted_;
      have_ = false;
      if (fault_ == Fault::Duplicate && accepted_ == kFaultAt) {
        fault_ = Fault::None;  // injected fault: send the same fragment a second time
        have_ = true;
      }
    }
    if (!rst_ni.read()) return;
    if (!have_ && in->nb_read(hold_)) {
      have_ = true;
      if (fault_ == Fault::Drop && ++taken_ == kFaultAt) {
        fault_ = Fault::None;  // injected fault: taken from the FIFO and never sent (lost)
        have_ = in->nb_read(hold_);
      }
    }
    if (!have_) ++starved_cycles_;
    in_valid_.write(have_);
    if (have_) {
      in_cos_.write(static_cast<std::uint32_t>(to_raw(hold_.cos_code, kCos.width)));
      in_n_.write(hold_.n_code & (kNCodes - 1));
    }
  }

  unsigned id_;
  sc_core::sc_time period_;
  Fault fault_;
  std::uint64_t taken_ = 0;  // fragments taken from the FIFO, counted only for a fault
  std::unique_ptr<Vbrdf_unit_sc> rtl_;
  sc_core::sc_signal<bool> in_valid_{"in_valid"};
  sc_core::sc_signal<bool> in_ready_{"in_ready"};
  sc_core::sc_signal<std::uint32_t> in_cos_{"in_cos"};
  sc_core::sc_signal<std::uint32_t> in_n_{"in_n", 1};
  Fragment hold_;
  bool have_ = false;
  std::uint64_t accepted_ = 0;
  std::uint64_t starved_cycles_ = 0;
};

}  // namespace brdf::sc
