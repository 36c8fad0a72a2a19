// GoldenReference: the transaction-level reference model. When a unit accepts a fragment it
// computes brdf::eval() for it at once (no timing) and hands the expected result to the
// scoreboard.
#pragma once

#include <cstdint>
#include <systemc>

#include "model/golden.hpp"
#include "sim/systemc/transaction.hpp"

namespace brdf::sc {

class GoldenReference : public sc_core::sc_module, public AcceptIf {
 public:
  sc_core::sc_export<AcceptIf> accept{"accept"};
  sc_core::sc_port<ExpectIf> expect{"expect"};

  explicit GoldenReference(const sc_core::sc_module_name& name) : sc_module(name) {
    accept.bind(*this);
  }

  void accepted(unsigned unit, const Fragment& f, std::uint64_t cycle) override {
    expect->expect(unit, f, eval(f.cos_code, f.n_code), cycle);
  }
};

}  // namespace brdf::sc
