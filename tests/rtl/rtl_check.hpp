// The one RTL-against-golden check of the tests: every delivered result answers its input, in
// order, equals the architecture's golden model, and nothing is lost or duplicated.
#pragma once

#include <catch2/catch.hpp>
#include <vector>

#include "model/arch.hpp"
#include "sim/harness.hpp"

namespace brdf::testvec {

inline void check_delivery(const arch::ArchInfo& a, const std::vector<sim::Vector>& in,
                           const std::vector<sim::Delivered>& out, std::uint64_t dropped) {
  REQUIRE(out.size() + dropped == in.size());
  for (std::size_t k = 0; k < out.size(); ++k) {
    const sim::Delivered& d = out[k];
    if (k > 0) REQUIRE(d.index > out[k - 1].index);
    const UnitResult want = a.eval(in[d.index].cos_code, in[d.index].n_code);
    if (d.result != want) {
      FAIL(a.name << ": cos " << in[d.index].cos_code << " n " << in[d.index].n_code << ": rtl 0x"
                  << std::hex << d.result.spec << "/" << d.result.flags << " golden 0x" << want.spec
                  << "/" << want.flags);
    }
  }
}

}  // namespace brdf::testvec
