// The one RTL-against-golden check of the tests: every delivered result answers its input, in
// order, equals the architecture's golden model, and nothing is lost or duplicated.
#pragma once

#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "model/arch.hpp"
#include "sim/harness.hpp"

#if !defined(BRDF_RTL_CONFIGS) || !defined(BRDF_HANDSHAKE_CONFIGS)
#error \
    "BRDF_RTL_CONFIGS (the configurations the RTL tests run, comma-separated, empty: all) and BRDF_HANDSHAKE_CONFIGS"
#endif

namespace brdf::testvec {

/// The configurations whose lanes models the RTL tests run: BRDF_RTL_CONFIGS (the sanitizer
/// build's few), or every one of the manifest.
inline std::vector<const arch::Config*> test_archs() {
  std::vector<const arch::Config*> v;
  const std::string chosen = "," + std::string(BRDF_RTL_CONFIGS) + ",";
  for (const arch::Config& a : arch::all()) {
    if (chosen == ",," || chosen.find("," + a.name + ",") != std::string::npos) v.push_back(&a);
  }
  return v;
}

/// Of those, the ones whose single-unit models the handshake tests run: the first configuration
/// of each family and input width (BRDF_HANDSHAKE_CONFIGS, from sim/verilate.cmake). The shell is
/// one RTL for all; what differs between configurations of one family and width is the
/// arithmetic, which the lanes tests and the exhaustive sweeps cover.
inline std::vector<const arch::Config*> handshake_archs() {
  std::vector<const arch::Config*> v;
  const std::string chosen = "," + std::string(BRDF_HANDSHAKE_CONFIGS) + ",";
  for (const arch::Config* a : test_archs()) {
    if (chosen.find("," + a->name + ",") != std::string::npos) v.push_back(a);
  }
  return v;
}

inline void check_delivery(const arch::Config& a, const std::vector<sim::Vector>& in,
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
