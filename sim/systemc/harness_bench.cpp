// brdf_harness_bench: the plain C++ Verilator harness (sim/harness.hpp) on the random fragments
// of brdf_sc_pipeline (same RandomFragments, same seed), at full rate with no back-pressure and
// each result checked against the golden model, for the SystemC-versus-C++ speed ratio
// (scripts/bench_systemc.sh). A benchmark: it prints its figures and asserts no time.
//
// Usage: brdf_harness_bench N [SEED]. Prints one JSON object.
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "model/arch.hpp"
#include "model/golden.hpp"
#include "sim/harness.hpp"
#include "sim/systemc/random_fragments.hpp"
#include "sim/util/timer.hpp"

int main(int argc, char** argv) {
  if (argc < 2 || argc > 3) {
    std::cerr << "usage: brdf_harness_bench N [SEED]\n";
    return 2;
  }
  char* end = nullptr;
  const unsigned long long n = std::strtoull(argv[1], &end, 10);
  if (*argv[1] == '\0' || *end != '\0' || n == 0) {
    std::cerr << "brdf_harness_bench: bad N '" << argv[1] << "'\n";
    return 2;
  }
  const unsigned long long seed = argc == 3 ? std::strtoull(argv[2], nullptr, 10) : 1;

  std::vector<brdf::sim::Vector> in(n);
  brdf::sc::RandomFragments gen(seed);
  for (auto& v : in) gen.next(v.cos_code, v.n_code);

  nlohmann::json j;
  j["vectors"] = n;
  j["seed"] = seed;
  std::uint64_t mismatches = 0;

  {  // RtlUnit::stream(): the path of `brdfsim eval --engine rtl`, plus the golden check
    const auto unit = brdf::sim::make_rtl_unit(brdf::arch::resolve("paper"));
    const brdf::util::Stopwatch clock;
    brdf::sim::StreamStats st;
    const auto out = unit->stream(in, {}, &st);
    for (const auto& d : out) {
      if (d.result != brdf::eval(in[d.index].cos_code, in[d.index].n_code)) ++mismatches;
    }
    const double s = clock.seconds();
    j["stream"] = {{"wall_s", s}, {"cycles", st.cycles}, {"results_per_s", n / s}};
  }
  {  // RtlUnit::run_full_rate(): the sweep's loop, no allocation per vector.
    const auto unit = brdf::sim::make_rtl_unit(brdf::arch::resolve("paper"));
    std::vector<brdf::UnitResult> out(n);
    const brdf::util::Stopwatch clock;
    unit->run_full_rate(in.data(), n, out.data());
    for (std::uint64_t i = 0; i < n; ++i) {
      if (out[i] != brdf::eval(in[i].cos_code, in[i].n_code)) ++mismatches;
    }
    const double s = clock.seconds();
    j["run_full_rate"] = {{"wall_s", s}, {"cycles", unit->cycles()}, {"results_per_s", n / s}};
  }
  j["mismatches"] = mismatches;
  std::cout << j.dump() << "\n";
  return mismatches == 0 ? 0 : 1;
}
