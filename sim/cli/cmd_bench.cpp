// brdfsim bench: the figures of sim/bench.hpp, printed and optionally written as JSON.
#include <filesystem>
#include <iostream>

#include "sim/bench.hpp"
#include "sim/cli/command.hpp"
#include "sim/cli/gate_option.hpp"
#include "sim/util/fs.hpp"

namespace brdf::cli {

Runner add_bench(CLI::App& app) {
  auto* sub = app.add_subcommand(
      "bench",
      "Benchmark the exhaustive sweep against its limits, in one run: golden model alone, "
      "Verilated co-simulation, SystemC pipeline (slice), Icarus Verilog (slice, extrapolated); "
      "prints the ratios. Figures, not pass/fail: the machine may be shared.");
  struct Opts {
    sim::BenchOptions bench;
    std::string json, work = "bench-work";
    bool gates = false;
  };
  auto o = std::make_shared<Opts>();
  sub->add_option("--json", o->json, "Write the figures as JSON here");
  sub->add_option("--icarus-vectors", o->bench.icarus_vectors, "Vectors for the Icarus slice")
      ->check(CLI::Range(1000, 10000000))
      ->capture_default_str();
  sub->add_flag("--skip-icarus", o->bench.skip_icarus, "Leave Icarus out");
  sub->add_flag("--per-arch", o->bench.per_arch,
                "Also every built architecture's exhaustive sweep, golden-only and co-simulated "
                "(minutes: the 18- and 20-bit inputs sweep 4x and 16x more vectors)");
  sub->add_option("--systemc", o->bench.systemc,
                  "The SystemC pipeline executable (default: next to brdfsim, if built)");
  sub->add_option("--systemc-vectors", o->bench.systemc_vectors,
                  "Transactions for the SystemC slice")
      ->check(CLI::Range(1000, 100000000))
      ->capture_default_str();
  sub->add_option("--work", o->work, "Scratch directory")->capture_default_str();
  add_arch_option(sub, o->bench.arch, "Configuration of the headline sweeps")
      ->capture_default_str();
  sub->add_flag("--gates", o->gates,
                "Also Verilator against the gate engine (generic netlist) on paper and "
                "exp2log2-w16-l8-e6-f18: "
                "RTL side ns per vector on one thread, full sweep and its ratio to golden-only");
  return [o] {
    if (!o->json.empty()) util::check_writable(o->json);
    util::ensure_dir(o->work);
    arch_option(o->bench.arch);  // a bad --arch exits 2 before any sweep
    sim::BenchOptions b = o->bench;
    b.source_dir = BRDF_SOURCE_DIR;
    b.work = std::filesystem::absolute(o->work).string();
    if (b.systemc.empty()) {
      const auto guess = std::filesystem::path(BRDF_BINARY_DIR) / "sim/systemc/brdf_sc_pipeline";
      if (std::filesystem::exists(guess)) b.systemc = guess.string();
    }
    if (o->gates) {
      b.gates = [](const arch::Config& a) {
        sim::GateSource g;
        g.make = gate_factory({"gates", "generic"}, a, true);
        g.isa = sim::gates::best_isa().name + ", " + std::to_string(sim::gates::best_isa().lanes) +
                " lanes";
        return g;
      };
    }
    const sim::BenchFigures f = sim::run_bench(b);
    std::cout << sim::bench_table(f);
    if (!o->json.empty()) util::write_file_atomic(o->json, sim::bench_json(f).dump(2) + "\n");
    return f.mismatches == 0 ? 0 : 1;
  };
}

}  // namespace brdf::cli
